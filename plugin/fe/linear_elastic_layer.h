// The insert layer's linear elastic finite-element model: the extruded wedge
// mesh (layer_mesh.h) assembled into a sparse stiffness (Eigen), some
// degrees of freedom prescribed (the backing bonded to the tray, or held only
// normal to it; the surface under a rigid indenter), the rest factored once
// by CHOLMOD's supernodal Cholesky (SuiteSparse, on OpenBLAS) and solved for
// as many prescribed displacements as wanted.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "fe/layer_mesh.h"
#include "fe/wedge_element.h"

namespace kneewear {

class LinearElasticLayer {
public:
    /// `prescribed` marks the dofs whose displacement is given (3 per node:
    /// x, y, z). E in Pa. Factors the free block; throws std::runtime_error
    /// when it is not positive definite (a mechanism: too few dofs held).
    LinearElasticLayer(LayerMesh mesh, double E, double nu, WedgeIntegration integration, std::vector<char> prescribed);
    ~LinearElasticLayer();

    /// All displacements (m, 3 per node) for the prescribed dofs' values in
    /// `given` (its free entries are ignored), no loads on the free ones.
    Eigen::VectorXd solve(const Eigen::VectorXd& given) const;
    /// The displacements of free dofs `dofs` under a unit load on each of
    /// them in turn, the others held as prescribed at zero (m/N): the
    /// compliance C(i, j) = [K_ff^-1](dofs_i, dofs_j), by one solve with m
    /// right-hand sides, taken in blocks of at most `blockBytes` (bytes) of
    /// right-hand side. Throws std::invalid_argument for a prescribed dof.
    Eigen::MatrixXd calcCompliance(const std::vector<int>& dofs, double blockBytes = 256e6) const;
    /// solve(given) with forces `loads` (N, 3 per node) on the free dofs too.
    Eigen::VectorXd solve(const Eigen::VectorXd& given, const Eigen::VectorXd& loads) const;
    /// K u (N, 3 per node): the reactions at prescribed dofs, ~0 at free ones.
    Eigen::VectorXd calcNodalForces(const Eigen::VectorXd& u) const;
    /// The stress (Pa) at wedge w's centre.
    Voigt calcStress(int wedge, const Eigen::VectorXd& u) const;

    const LayerMesh& getMesh() const;
    int getNumFreeDofs() const;
    double getFactorSeconds() const;  ///< CHOLMOD's symbolic and numeric factorization (s)
    double getFactorNonzeros() const; ///< nonzeros of the Cholesky factor L (its memory: 8 bytes each)

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

}  // namespace kneewear
