// The measurement joint (knee_kinematics.h): known relative poses come back
// as the named kinematics, in the stated sequence and signs.
#include "machine/knee_kinematics.h"

#include <gtest/gtest.h>

namespace kneewear {

TEST(KneeKinematics, ZeroPoseIsZero) {
    const SimTK::Transform X_GF0(SimTK::Vec3(0, 0, 0.045));
    const KneeKinematics k = calcKneeKinematics(X_GF0, SimTK::Transform(), X_GF0.invert());
    EXPECT_NEAR(k.flexion, 0, 1e-15);
    EXPECT_NEAR(k.anteriorPosterior, 0, 1e-15);
    EXPECT_NEAR(k.superiorInferior, 0, 1e-15);
}

TEST(KneeKinematics, TibialTranslationsAndRotationsComeBackNamed) {
    const SimTK::Transform X_GF0(SimTK::Vec3(0, 0, 0.045));
    const SimTK::Transform X_FI0 = ~X_GF0;
    // Tibia 3 mm anterior, 1 mm medial-lateral, 0.5 mm down.
    const KneeKinematics t = calcKneeKinematics(X_GF0, SimTK::Transform(SimTK::Vec3(3e-3, 1e-3, -0.5e-3)), X_FI0);
    EXPECT_NEAR(t.anteriorPosterior, 3e-3, 1e-15);
    EXPECT_NEAR(t.medialLateral, 1e-3, 1e-15);
    EXPECT_NEAR(t.superiorInferior, -0.5e-3, 1e-15);
    // Tibia turned 5 deg about +z (IE), femur flexed 30 deg (about -y).
    const double ie = 5 * SimTK::Pi / 180, flexion = 30 * SimTK::Pi / 180;
    const SimTK::Transform X_GF(SimTK::Rotation(flexion, SimTK::UnitVec3(0, -1, 0)), X_GF0.p());
    const SimTK::Transform X_GI(SimTK::Rotation(ie, SimTK::ZAxis), SimTK::Vec3(0));
    const KneeKinematics r = calcKneeKinematics(X_GF, X_GI, X_FI0);
    EXPECT_NEAR(r.internalExternal, ie, 1e-12);
    EXPECT_NEAR(r.flexion, flexion, 1e-12);
    EXPECT_NEAR(r.varusValgus, 0, 1e-12);
}

TEST(KneeKinematics, PoseFromKinematicsInvertsThem) {
    const SimTK::Transform X_FI0(SimTK::Rotation(0.05, SimTK::XAxis), SimTK::Vec3(0.001, -0.002, -0.045));
    const SimTK::Transform X_GF(SimTK::Rotation(SimTK::BodyRotationSequence, 0.1, SimTK::XAxis, -0.9, SimTK::YAxis,
                                                0.2, SimTK::ZAxis),
                                SimTK::Vec3(0.003, 0.001, 0.04));
    const SimTK::Transform X_GI(SimTK::Rotation(-0.15, SimTK::ZAxis), SimTK::Vec3(0.004, -0.002, 0.001));
    const SimTK::Transform X_IF = calcX_IF(calcKneeKinematics(X_GF, X_GI, X_FI0), X_FI0);
    EXPECT_NEAR((X_IF.R().asMat33() - (~X_GI * X_GF).R().asMat33()).norm(), 0, 1e-14);
    EXPECT_NEAR((X_IF.p() - (~X_GI * X_GF).p()).norm(), 0, 1e-15);
}

TEST(KneeKinematics, FrameOutputsCarryTheirUnits) {
    KneeKinematics k;
    k.flexion = SimTK::Pi / 2;
    k.anteriorPosterior = 2e-3;
    k.internalExternal = 0.1;
    k.varusValgus = -0.02;
    k.medialLateral = 1e-3;
    const std::vector<FrameOutput> o = getFrameOutputs(k, 1);
    ASSERT_EQ(o.size(), 6u);
    EXPECT_EQ(o[0].name, "flexion_deg");
    EXPECT_NEAR(o[0].value, 90, 1e-12);
    EXPECT_EQ(o[1].name, "ap_mm");
    EXPECT_NEAR(o[1].value, 2, 1e-12);
    // A left knee (sign -1): +z, +x rotations and +y translation of the tibia
    // are external rotation, valgus and lateral; flexion, AP and SI do not turn.
    const std::vector<FrameOutput> left = getFrameOutputs(k, -1);
    for (size_t i = 0; i < o.size(); ++i) {
        const bool sided = o[i].name == "ie_deg" || o[i].name == "vv_deg" || o[i].name == "ml_mm";
        EXPECT_EQ(left[i].value, sided ? -o[i].value : o[i].value) << o[i].name;
    }
    EXPECT_NEAR(o[2].value, 0.1 * 180 / SimTK::Pi, 1e-12);  // ie_deg: internal on a right knee
}

}  // namespace kneewear
