// The six-degree-of-freedom measurement joint of a knee-simulator station:
// relative kinematics of the tibial insert with respect to the femoral
// component, from the zero pose.
//
// Translations: of the insert relative to the femoral origin, along the
// insert's axes (x anterior, y, z superior). Rotations: of the insert
// relative to the femur, body-fixed Z-X-Y angles of the femur in the insert
// frame, negated: internal-external about the tibial z axis first, then
// varus-valgus about x, then flexion (knee flexion positive) - a
// Grood-Suntay-like sequence.
#pragma once

#include <vector>

#include "common/simbody.h"
#include "driver/cycle_poses.h"

namespace kneewear {

struct KneeKinematics {
    double flexion = 0, varusValgus = 0, internalExternal = 0;              ///< rad
    double anteriorPosterior = 0, medialLateral = 0, superiorInferior = 0;  ///< m
};

/// Kinematics from the poses of the femoral frame F and insert frame I in
/// ground, and of I in F at the zero pose (X_FI0).
KneeKinematics calcKneeKinematics(const SimTK::Transform& X_GF, const SimTK::Transform& X_GI,
                                  const SimTK::Transform& X_FI0);

/// The pose of F in I at kinematics `k` (the inverse of calcKneeKinematics).
SimTK::Transform calcX_IF(const KneeKinematics& k, const SimTK::Transform& X_FI0);

/// The kinematics as frame outputs, in the units of their names and
/// anatomical signs: flexion_deg (flexion), ap_mm (tibia anterior), ie_deg
/// (tibial internal rotation), vv_deg (varus), ml_mm (tibia medial), si_mm
/// (superior). `anatomicalSign` (+1 right knee, -1 left; getAnatomicalSign)
/// turns the machine's +z, +x rotations and +y translation into them.
std::vector<FrameOutput> getFrameOutputs(const KneeKinematics& k, double anatomicalSign);

}  // namespace kneewear
