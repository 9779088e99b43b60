// The femoral component's flexion axis: given, or fitted to the posterior
// condyles; and the femoral frame F built on it.
//
// A knee station turns the femoral component about one fixed axis; on a
// single-radius design its choice is obvious (the sagittal arc's centre), on
// a J-curve (several sagittal radii) it is not, and wear depends on it
// (moving it from the distal to the posterior arc's centre changed one
// CR design's 5 Mc wear by 0.70x). The common choice for a J-curve is the
// cylindrical axis: the line through the centres of circles fitted to each
// posterior condyle over a flexion range (Eckhoff et al., J Bone Joint Surg
// 2005; Kessler et al., J Orthop Res 2007).
//
// Fit: in the component frame C (x anterior, y to the left, z superior) the
// contact at flexion theta sits where the outward normal points distal
// rotated posteriorly by theta, n = (-sin theta, 0, -cos theta). Triangles
// whose normal's sagittal angle atan2(-n_x, -n_z) lies in the range and whose
// |n_y| < 0.1 (the sagittal profile) are candidates. They are separated into
// the two condyles by their own geometry: two clusters in y (2-means from
// the extremes, area-free), not one gap, so faces between the condyles (the
// intercondylar notch, a patellar groove's flanks, a posterior-stabilized
// box) join the nearer condyle instead of splitting it. Each condyle's
// centroids then get a least-squares circle in the sagittal (x, z) plane
// (geometric distances, Gauss-Newton from the algebraic fit of Kasa 1976)
// that rejects outliers: least trimmed squares (the best 75 % of points,
// concentration steps until the subset is stable; Rousseeuw & Van Driessen
// 2006), then every point within max(3 sigma, 0.02 mm) of it, sigma the
// subset's robust spread (1.4826 x the median absolute residual). The axis
// joins the two centres (at each condyle's mean y), one common axis with a
// radius per condyle. Residual: the RMS distance of a condyle's kept points
// from its circle.
//
// What can be silently wrong is reported (FlexionAxisFit::warnings): a
// condyle whose kept points sit more than 0.1 mm RMS off its circle, or
// more than 10 % of whose faces were rejected (a contaminated profile, or
// one that is not one circle over the range: a J-curve), and an axis tilted
// more than 1 deg from the component's y.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "mesh/surface_mesh.h"

namespace kneewear {

struct FlexionAxis {
    SimTK::Vec3 point;          ///< a point on the axis (m)
    SimTK::UnitVec3 direction;  ///< along the axis, towards +y of its frame
};

struct CondyleCircleFit {
    SimTK::Vec3 centre;         ///< circle centre, at the condyle's mean y (m)
    double radius = 0;          ///< m
    double rmsResidual = 0;     ///< RMS |distance - radius| of its kept points (m)
    int numPoints = 0;          ///< faces kept (used in the fit)
    int numRejected = 0;        ///< faces of the condyle rejected as off its circle
};

struct FlexionAxisFit {
    FlexionAxis axis;                          ///< through the two centres, point at their midpoint
    std::array<CondyleCircleFit, 2> condyles;  ///< -y condyle first
    double rmsResidual = 0;                    ///< over both condyles' kept points (m)
    /// The axis's tilt from the component's y (rad): in all, in the frontal
    /// plane (about x, atan2(d_z, d_y)) and in the transverse plane (about
    /// z, atan2(-d_x, d_y)).
    double tilt = 0, frontalTilt = 0, transverseTilt = 0;
    /// What looks implausible, one sentence each, naming the mesh and range.
    std::vector<std::string> warnings;
};

/// A fitted condyle whose kept points sit further than this RMS off their
/// circle, or more of whose faces than this fraction were rejected, or an
/// axis tilted more than this from the component's y, is warned of.
constexpr double kMaxCondyleResidual = 1e-4;          // m
constexpr double kMaxRejectedFraction = 0.1;
constexpr double kMaxAxisTilt = 3.14159265358979323846 / 180;  // 1 deg

/// Fits the cylindrical axis to the posterior condyles of `femoralInC` over
/// sagittal flexion angles [minFlexion, maxFlexion] (rad). Throws
/// InputError naming the mesh when fewer than 12 triangles per condyle fall
/// in the range, or the fitted surface does not split into two condyles.
FlexionAxisFit fitFlexionAxis(const SurfaceMesh& femoralInC, double minFlexion, double maxFlexion);

/// X_CF: the femoral frame F on `axis` seen from C. F's origin is the axis
/// point, its y the axis direction, its x C's x made perpendicular to it,
/// z = x cross y. Throws std::invalid_argument when the axis is within 45 deg
/// of C's x (no flexion axis points anterior).
SimTK::Transform calcX_CF(const FlexionAxis& axis);

}  // namespace kneewear
