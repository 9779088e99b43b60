// The 6-node linear wedge of isotropic linear elasticity: stiffness and
// stress, with full 6-point integration or the mean-dilatation B-bar
// (Hughes 1980, Int J Numer Meth Eng 15:1413): the volumetric strain
// replaced by its element mean, so a nearly incompressible layer (UHMWPE,
// nu = 0.46) does not lock; or the two points on the centroid line that
// CalculiX's C3D6 uses (for cross-checking against it). Voigt order xx, yy,
// zz, yz, xz, xy (engineering shear strains).
#pragma once

#include <Eigen/Dense>
#include <array>

#include "common/simbody.h"

namespace kneewear {

enum class WedgeIntegration { Full, MeanDilatation, CentroidLine };

using WedgeNodes = std::array<SimTK::Vec3, 6>;  ///< top triangle, then the one below it (m)
using WedgeStiffness = Eigen::Matrix<double, 18, 18>;
using WedgeDisplacements = Eigen::Matrix<double, 18, 1>;
using Voigt = Eigen::Matrix<double, 6, 1>;

/// The isotropic elasticity matrix (Pa) of Young's modulus E (Pa) and
/// Poisson's ratio nu (0 <= nu < 0.5).
Eigen::Matrix<double, 6, 6> calcIsotropicElasticity(double E, double nu);

/// K_e (N/m), 3 dof per node in node order.
WedgeStiffness calcWedgeStiffness(const WedgeNodes& x, const Eigen::Matrix<double, 6, 6>& D, WedgeIntegration integration);

/// The stress (Pa) at the wedge's centre for nodal displacements u (m).
Voigt calcWedgeStress(const WedgeNodes& x, const Eigen::Matrix<double, 6, 6>& D, WedgeIntegration integration,
                      const WedgeDisplacements& u);

/// The wedge's volume (m^3).
double calcWedgeVolume(const WedgeNodes& x);

}  // namespace kneewear
