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
// |n_y| < 0.1 (the sagittal profile) belong to the fitted surface; they are
// split into the two condyles at the largest gap in y, and each condyle's
// centroids get a least-squares circle in the sagittal (x, z) plane
// (geometric distances, Gauss-Newton from the algebraic fit of Kasa 1976).
// The axis joins the two centres (at each condyle's mean y). Residual: the
// RMS distance of the points from their circle.
#pragma once

#include <array>

#include "mesh/surface_mesh.h"

namespace kneewear {

struct FlexionAxis {
    SimTK::Vec3 point;          ///< a point on the axis (m)
    SimTK::UnitVec3 direction;  ///< along the axis, towards +y of its frame
};

struct CondyleCircleFit {
    SimTK::Vec3 centre;         ///< circle centre, at the condyle's mean y (m)
    double radius = 0;          ///< m
    double rmsResidual = 0;     ///< RMS |distance - radius| of its points (m)
    int numPoints = 0;
};

struct FlexionAxisFit {
    FlexionAxis axis;                          ///< through the two centres, point at their midpoint
    std::array<CondyleCircleFit, 2> condyles;  ///< -y condyle first
    double rmsResidual = 0;                    ///< over both condyles' points (m)
};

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
