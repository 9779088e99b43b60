#include "machine/knee_kinematics.h"

namespace kneewear {

KneeKinematics calcKneeKinematics(const SimTK::Transform& X_GF, const SimTK::Transform& X_GI,
                                  const SimTK::Transform& X_FI0) {
    // Femoral frame in the insert frame, relative to the zero pose; the tibia
    // moves by the opposite of that, expressed along the insert's axes.
    const SimTK::Transform X_IF = ~X_GI * X_GF;
    const SimTK::Transform X_IF0 = ~X_FI0;
    const SimTK::Vec3 a = (~X_IF0.R() * X_IF.R())
                              .convertThreeAxesRotationToThreeAngles(SimTK::BodyRotationSequence, SimTK::ZAxis,
                                                                     SimTK::XAxis, SimTK::YAxis);
    const SimTK::Vec3 d = X_IF0.p() - X_IF.p();
    return {-a[2], -a[1], -a[0], d[0], d[1], d[2]};
}

SimTK::Transform calcX_IF(const KneeKinematics& k, const SimTK::Transform& X_FI0) {
    const SimTK::Transform X_IF0 = ~X_FI0;
    const SimTK::Rotation turned(SimTK::BodyRotationSequence, -k.internalExternal, SimTK::ZAxis, -k.varusValgus,
                                 SimTK::XAxis, -k.flexion, SimTK::YAxis);
    return {X_IF0.R() * turned, X_IF0.p() - SimTK::Vec3(k.anteriorPosterior, k.medialLateral, k.superiorInferior)};
}

std::vector<FrameOutput> getFrameOutputs(const KneeKinematics& k, double anatomicalSign) {
    const double deg = 180 / SimTK::Pi, s = anatomicalSign;
    return {{"flexion_deg", k.flexion * deg}, {"ap_mm", k.anteriorPosterior * 1e3},
            {"ie_deg", s * k.internalExternal * deg}, {"vv_deg", s * k.varusValgus * deg},
            {"ml_mm", s * k.medialLateral * 1e3}, {"si_mm", k.superiorInferior * 1e3}};
}

}  // namespace kneewear
