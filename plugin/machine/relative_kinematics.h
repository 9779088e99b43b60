// Relative (in-vivo) kinematics: the femoral component's pose in the insert,
// as fluoroscopy measures it, and its conversion to a knee station's axes.
//
// Frames (docs/conventions.md): I is the insert's component frame (the
// insert file placed by insert_frame), C the femoral component's (the
// femoral file placed by femoral_frame), F the femoral frame on the flexion
// axis (C itself unless a flexion axis is given or fitted). All have x
// anterior, y to the patient's left, z superior. A relative pose is X_IC:
// where C sits in I.
//
// Two ways to write X_IC as six numbers (angles right-handed about the
// named axes, rad; translations m):
//  - Grood-Suntay (Grood & Suntay 1983, J Biomech Eng 105:136): the joint
//    coordinate system's three axes, e3 = I's z (the tibial axis), e1 = C's
//    y (the femoral flexion axis) and the floating axis e2 = e1 x e3
//    (anterior at the neutral pose). R_IC = R_z(rz) R_x(rx) R_y(ry) body-
//    fixed: rz about e3 (tibial rotation), rx about e2 (ab-adduction), ry
//    about e1 (flexion; knee flexion is ry < 0 with y to the left). The
//    translation p_IC = tx e2 + ty e1 + tz e3 (the JCS's non-orthogonal
//    components).
//  - Body-fixed XYZ: R_IC = R_x(rx) R_y(ry) R_z(rz), p_IC = (tx, ty, tz) in I.
//
// The stations' chain (machine/tibial_axes.h): F turns by the flexion q_f
// about ground's -y through X_GF0's origin; I sits at X_GI0 moved by the
// tibial axes, X_GI = (R_z(q_ie) R_x(q_vv) R_I0, p_I0 + (q_ap, q_ml, q_si)).
// So X_IC = ~X_GI X_GF X_FC, and given X_IC the six axis positions follow in
// closed form: the rotation R_F0 R_FC ~R_IC ~R_I0 = R_y(q_f) R_z(q_ie)
// R_x(q_vv) (body-fixed Y-Z-X angles), then the translation.
#pragma once

#include <array>
#include <string>

#include "common/simbody.h"
#include "machine/knee_implant.h"
#include "machine/knee_kinematics.h"
#include "machine/tibial_axes.h"
#include "numerics/periodic_spline.h"

namespace kneewear {

enum class RelativePoseSequence { GroodSuntay, BodyXyz };

/// "grood_suntay" or "xyz"; throws std::invalid_argument for any other.
RelativePoseSequence parseRelativePoseSequence(const std::string& name);

/// Six numbers of a relative pose in one of the sequences above.
struct RelativePose {
    SimTK::Vec3 angles{0};       ///< rad: rx, ry, rz
    SimTK::Vec3 translation{0};  ///< m: tx, ty, tz
};

/// X_IC from its six numbers.
SimTK::Transform calcX_IC(RelativePoseSequence sequence, const RelativePose& pose);
/// The six numbers of X_IC (angles of the body-fixed sequence in its
/// principal range: the middle one within +-90 deg).
RelativePose calcRelativePose(RelativePoseSequence sequence, const SimTK::Transform& X_IC);

/// A knee station's six axis positions, in the machine's signs (flexion
/// positive; tibial axes along and about ground's axes).
struct StationCoordinates {
    double flexion = 0;                             ///< rad
    std::array<double, kNumTibialAxes> tibial{};    ///< m (ap, ml, si) and rad (ie, vv), TibialAxis order
};

/// X_IC at the station's axis positions (forward kinematics).
SimTK::Transform calcX_IC(const KneeImplant& implant, const StationCoordinates& q);
/// The axis positions that put C at X_IC in I (inverse kinematics, closed
/// form); flexion in (-180, 180] deg, ie within +-90 deg.
StationCoordinates calcStationCoordinates(const KneeImplant& implant, const SimTK::Transform& X_IC);

/// A measured relative motion over one cycle, in the measurement joint's
/// terms (knee_kinematics.h), so it compares with the run's own kinematics.
class MeasuredKinematics {
public:
    /// Splines through kinematics sampled at `times` (s) over `period` (s).
    MeasuredKinematics(const std::vector<double>& times, const std::vector<KneeKinematics>& samples, double period);
    KneeKinematics calcValue(double t) const;

private:
    std::array<PeriodicSpline, 6> m_splines;  // flexion, vv, ie, ap, ml, si
};

/// The run's frame outputs of `measured` at time t (s): getFrameOutputs'
/// names prefixed "measured_" (measured_flexion_deg, ...), appended to `out`.
void appendMeasuredOutputs(const MeasuredKinematics& measured, double t, double anatomicalSign,
                           std::vector<FrameOutput>& out);

}  // namespace kneewear
