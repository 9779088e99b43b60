// The tibial chain (tibial_axes.h): each axis moves the insert along or
// about the ground axis its name says, from the insert's zero pose X_GI0.
#include "machine/tibial_axes.h"

#include <gtest/gtest.h>

#include <array>

namespace kneewear {

TEST(TibialAxes, EachAxisMovesTheInsertAlongOrAboutItsGroundAxis) {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    const SimTK::Body::Rigid body(SimTK::MassProperties(1, SimTK::Vec3(0), SimTK::UnitInertia(1)));
    const SimTK::Transform X_GI0(SimTK::Vec3(0.01, -0.02, 0.03));
    std::array<SimTK::MobilizedBody, kNumTibialAxes> axes;
    SimTK::MobilizedBody parent = matter.updGround();
    for (int k = 0; k < kNumTibialAxes; ++k) parent = axes[k] = addTibialAxis(parent, TibialAxis(k), X_GI0, body);
    system.realizeTopology();

    const SimTK::Vec3 ground[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, 1}, {1, 0, 0}};  // ap ml si ie vv
    for (int k = 0; k < kNumTibialAxes; ++k) {
        SimTK::State s = system.getDefaultState();
        axes[k].setOneQ(s, 0, 0.1);
        system.realize(s, SimTK::Stage::Position);
        const SimTK::Transform& X_GI = axes.back().getBodyTransform(s);
        if (isRotational(TibialAxis(k))) {
            // A 0.1 rad turn about the axis, the insert origin fixed (every pin sits at it).
            const SimTK::Vec4 angleAxis = (~X_GI0.R() * X_GI.R()).convertRotationToAngleAxis();
            EXPECT_NEAR(angleAxis[0], 0.1, 1e-12) << getName(TibialAxis(k));
            EXPECT_NEAR((SimTK::Vec3(angleAxis[1], angleAxis[2], angleAxis[3]) - ground[k]).norm(), 0, 1e-12);
            EXPECT_NEAR((X_GI.p() - X_GI0.p()).norm(), 0, 1e-15);
        } else {
            EXPECT_NEAR((X_GI.p() - X_GI0.p() - 0.1 * ground[k]).norm(), 0, 1e-15) << getName(TibialAxis(k));
            EXPECT_NEAR((X_GI.R().asMat33() - X_GI0.R().asMat33()).norm(), 0, 1e-15);
        }
    }
    EXPECT_STREQ(getName(TibialAxis::Si), "si");
}

}  // namespace kneewear
