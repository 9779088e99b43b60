// Relative kinematics (relative_kinematics.h): the two pose sequences are
// invertible and mean what their definitions say; the station's closed-form
// forward kinematics is the Simbody chain's (addFlexionAxis, addTibialAxis),
// and the inverse kinematics recovers every axis position from X_IC.
#include "machine/relative_kinematics.h"

#include <gtest/gtest.h>

#include <random>

namespace kneewear {
namespace {

const double kDeg = SimTK::Pi / 180;

double calcDistance(const SimTK::Transform& a, const SimTK::Transform& b) {
    return (a.R().asMat33() - b.R().asMat33()).norm() + (a.p() - b.p()).norm();
}

// An implant whose fixtures turn and offset both components and whose
// femoral frame F is off the component frame C (a fitted axis).
KneeImplant makeTiltedImplant() {
    KneeImplant implant;
    implant.X_GF0 = {SimTK::Rotation(SimTK::BodyRotationSequence, 3 * kDeg, SimTK::XAxis, -2 * kDeg, SimTK::YAxis,
                                     4 * kDeg, SimTK::ZAxis),
                     SimTK::Vec3(0.002, -0.001, 0.045)};
    implant.X_GI0 = {SimTK::Rotation(-5 * kDeg, SimTK::YAxis), SimTK::Vec3(-0.003, 0.004, 0.001)};
    implant.X_FC = {SimTK::Rotation(2 * kDeg, SimTK::ZAxis), SimTK::Vec3(0.001, 0.002, -0.024)};
    return implant;
}

TEST(RelativeKinematics, EachSequenceIsInvertible) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> angle(-80 * kDeg, 80 * kDeg), length(-0.05, 0.05);
    for (RelativePoseSequence sequence : {RelativePoseSequence::GroodSuntay, RelativePoseSequence::BodyXyz})
        for (int i = 0; i < 200; ++i) {
            const RelativePose pose{{angle(rng), angle(rng), angle(rng)}, {length(rng), length(rng), length(rng)}};
            const RelativePose back = calcRelativePose(sequence, calcX_IC(sequence, pose));
            EXPECT_NEAR((back.angles - pose.angles).norm(), 0, 1e-12);
            EXPECT_NEAR((back.translation - pose.translation).norm(), 0, 1e-15);
        }
}

TEST(RelativeKinematics, GroodSuntayAxesAreTheTibialAxisTheFemoralAxisAndTheFloatingAxis) {
    // Tibial rotation 90 deg and ab-adduction 20 deg: the floating axis is I's
    // y, the femoral y is R_z(90) R_x(20) y = (-cos 20, 0, sin 20).
    const double rx = 20 * kDeg;
    const RelativePose pose{{rx, -35 * kDeg, 90 * kDeg}, {0.001, 0.002, 0.003}};
    const SimTK::Transform X_IC = calcX_IC(RelativePoseSequence::GroodSuntay, pose);
    const SimTK::Vec3 e2(0, 1, 0), e1(-std::cos(rx), 0, std::sin(rx)), e3(0, 0, 1);
    EXPECT_NEAR((X_IC.R() * SimTK::Vec3(0, 1, 0) - e1).norm(), 0, 1e-15);
    EXPECT_NEAR((X_IC.p() - (0.001 * e2 + 0.002 * e1 + 0.003 * e3)).norm(), 0, 1e-15);
    // Flexion alone turns about the femoral y; the translation is then in I's axes.
    const SimTK::Transform flexed = calcX_IC(RelativePoseSequence::GroodSuntay, {{0, -60 * kDeg, 0}, {0.01, 0, 0.04}});
    EXPECT_NEAR((flexed.R().asMat33() - SimTK::Rotation(-60 * kDeg, SimTK::YAxis).asMat33()).norm(), 0, 1e-15);
    EXPECT_NEAR((flexed.p() - SimTK::Vec3(0.01, 0, 0.04)).norm(), 0, 1e-15);
    // Body-fixed XYZ: the translation is in I's axes whatever the rotation.
    EXPECT_NEAR((calcX_IC(RelativePoseSequence::BodyXyz, pose).p() - pose.translation).norm(), 0, 1e-18);
    EXPECT_THROW(parseRelativePoseSequence("zxy"), std::invalid_argument);
}

TEST(RelativeKinematics, StationForwardKinematicsIsTheSimbodyChainsAndInverts) {
    const KneeImplant implant = makeTiltedImplant();
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    const SimTK::Body::Rigid body(SimTK::MassProperties(1, SimTK::Vec3(0), SimTK::UnitInertia(1)));
    SimTK::MobilizedBody femur = addFlexionAxis(matter.updGround(), implant.X_GF0, body);
    std::array<SimTK::MobilizedBody, kNumTibialAxes> axes;
    SimTK::MobilizedBody parent = matter.updGround();
    for (int k = 0; k < kNumTibialAxes; ++k) parent = axes[k] = addTibialAxis(parent, TibialAxis(k), implant.X_GI0, body);
    system.realizeTopology();

    std::mt19937 rng(5);
    std::uniform_real_distribution<double> flexion(-20 * kDeg, 140 * kDeg), turn(-30 * kDeg, 30 * kDeg),
        slide(-0.02, 0.02);
    for (int i = 0; i < 100; ++i) {
        StationCoordinates q;
        q.flexion = flexion(rng);
        for (int k = 0; k < kNumTibialAxes; ++k) q.tibial[k] = isRotational(TibialAxis(k)) ? turn(rng) : slide(rng);
        SimTK::State s = system.getDefaultState();
        femur.setOneQ(s, 0, q.flexion);
        for (int k = 0; k < kNumTibialAxes; ++k) axes[k].setOneQ(s, 0, q.tibial[k]);
        system.realize(s, SimTK::Stage::Position);
        const SimTK::Transform X_IC_simbody =
            ~axes.back().getBodyTransform(s) * femur.getBodyTransform(s) * implant.X_FC;
        const SimTK::Transform X_IC = calcX_IC(implant, q);
        EXPECT_NEAR(calcDistance(X_IC, X_IC_simbody), 0, 1e-14);

        const StationCoordinates back = calcStationCoordinates(implant, X_IC);
        EXPECT_NEAR(back.flexion, q.flexion, 1e-12);
        for (int k = 0; k < kNumTibialAxes; ++k) EXPECT_NEAR(back.tibial[k], q.tibial[k], 1e-12) << getName(TibialAxis(k));
    }
}

TEST(RelativeKinematics, MeasuredOutputsAreTheMeasurementJointsOfThePose) {
    // A measured motion sampled from known kinematics reads them back at the
    // samples, under the run's names with "measured_" in front.
    std::vector<double> times;
    std::vector<KneeKinematics> samples;
    for (int i = 0; i < 20; ++i) {
        const double t = 0.05 * i, w = 2 * SimTK::Pi * t;
        times.push_back(t);
        samples.push_back({0.5 + 0.4 * std::sin(w), 0.01 * std::cos(w), 0.05 * std::sin(w), 0.004 * std::sin(w),
                           0.001 * std::cos(w), -0.0005});
    }
    const MeasuredKinematics measured(times, samples, 1.0);
    std::vector<FrameOutput> out = {{"flexion_deg", 0}};
    appendMeasuredOutputs(measured, times[7], -1, out);
    const std::vector<FrameOutput> expected = getFrameOutputs(samples[7], -1);
    ASSERT_EQ(out.size(), 1 + expected.size());
    for (size_t c = 0; c < expected.size(); ++c) {
        EXPECT_EQ(out[1 + c].name, "measured_" + expected[c].name);
        EXPECT_NEAR(out[1 + c].value, expected[c].value, 1e-12);
    }
}

}  // namespace
}  // namespace kneewear
