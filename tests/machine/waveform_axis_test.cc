// Motion building blocks: a ramp keeps going one way (a disc turning at
// constant speed), unlike a periodic waveform.
#include "machine/waveform_axis.h"

#include <gtest/gtest.h>

namespace kneewear {

TEST(RampMotion, PrescribesPositionSpeedAndZeroAcceleration) {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    SimTK::GeneralForceSubsystem forces(system);
    const SimTK::Body::Rigid body(SimTK::MassProperties(1.0, SimTK::Vec3(0), SimTK::UnitInertia(1)));
    SimTK::MobilizedBody::Pin disc(matter.updGround(), SimTK::Transform(), body, SimTK::Transform());
    const double q0 = 0.3, rate = 2 * SimTK::Pi;  // rad, rad/s: one turn per second
    RampMotion(disc, q0, rate);
    system.realizeTopology();
    for (double t : {0.0, 0.25, 2.5, 10.0}) {  // past one turn: no wrap, no return
        SimTK::State s = system.getDefaultState();
        s.updTime() = t;
        system.prescribe(s);
        system.realize(s, SimTK::Stage::Acceleration);
        EXPECT_NEAR(disc.getOneQ(s, 0), q0 + rate * t, 1e-12) << "t = " << t;
        EXPECT_NEAR(disc.getOneU(s, 0), rate, 1e-12);
        EXPECT_NEAR(disc.getOneUDot(s, 0), 0, 1e-12);
    }
}

}  // namespace kneewear
