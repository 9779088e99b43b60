// Debian's Simbody is built without NDEBUG; a translation unit compiled with
// it builds a State of a different layout and crashes in realizeTopology().
// This test is compiled with the project's flags in every build type, so if
// NDEBUG ever leaks back in (e.g. RelWithDebInfo's -DNDEBUG), it either fails
// to compile (common/simbody.h's #error) or crashes here.
#include <gtest/gtest.h>

#include "common/simbody.h"

TEST(NdebugGuard, BuildsAndRealizesASmallSystem) {
#ifdef NDEBUG
    FAIL() << "NDEBUG is defined in a translation unit that includes Simbody";
#endif
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    SimTK::GeneralForceSubsystem forces(system);
    SimTK::Force::Gravity gravity(forces, matter, -SimTK::ZAxis, 9.81);
    SimTK::Body::Rigid body(SimTK::MassProperties(2.0, SimTK::Vec3(0), SimTK::UnitInertia(1)));
    SimTK::MobilizedBody::Slider slider(matter.updGround(),
                                        SimTK::Transform(SimTK::Rotation(-SimTK::Pi / 2, SimTK::YAxis)),
                                        body, SimTK::Transform(SimTK::Rotation(-SimTK::Pi / 2, SimTK::YAxis)));
    SimTK::State s = system.realizeTopology();
    system.realize(s, SimTK::Stage::Acceleration);
    // Free fall along the slider (ground z): a = -g.
    EXPECT_NEAR(slider.getOneUDot(s, SimTK::MobilizerUIndex(0)), -9.81, 1e-12);
}
