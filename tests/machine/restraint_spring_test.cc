// Soft-tissue restraint: the piecewise-linear law of restraint_spring.h, and
// the Simbody element applying it.
#include "machine/restraint_spring.h"

#include <gtest/gtest.h>

namespace kneewear {

TEST(RestraintSpring, ZeroInsideTheFreeZoneLinearBeyondIt) {
    const RestraintSpec r{9300, 2.5e-3};  // 9.3 N/mm, +-2.5 mm
    EXPECT_EQ(calcRestraintForce(0, r), 0);
    EXPECT_EQ(calcRestraintForce(2.5e-3, r), 0);
    EXPECT_EQ(calcRestraintForce(-2.0e-3, r), 0);
    // f = -k (q - c): 1 mm beyond the zone pushes back with 9.3 N.
    EXPECT_NEAR(calcRestraintForce(3.5e-3, r), -9.3, 1e-12);
    EXPECT_NEAR(calcRestraintForce(-3.5e-3, r), 9.3, 1e-12);
    EXPECT_NEAR(calcRestraintEnergy(3.5e-3, r), 0.5 * 9300 * 1e-6, 1e-15);
    // No free zone: a plain linear spring.
    EXPECT_NEAR(calcRestraintForce(0.1, {7.45, 0}), -0.745, 1e-15);
}

TEST(RestraintSpring, ForceIsMinusTheEnergyGradient) {
    const RestraintSpec r{0.13 * 180 / SimTK::Pi, 6 * SimTK::Pi / 180};
    for (double q = -0.3; q <= 0.3; q += 0.0137) {
        const double h = 1e-7;
        const double dV = (calcRestraintEnergy(q + h, r) - calcRestraintEnergy(q - h, r)) / (2 * h);
        EXPECT_NEAR(calcRestraintForce(q, r), -dV, 1e-6) << "q = " << q;
    }
}

TEST(RestraintSpring, NegativeParametersAreRejected) {
    EXPECT_THROW(calcRestraintForce(0, {-1, 0}), std::invalid_argument);
    EXPECT_THROW(calcRestraintForce(0, {1, -1e-3}), std::invalid_argument);
}

TEST(RestraintSpring, SimbodyElementAppliesTheLawAndReportsItsEnergy) {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    SimTK::GeneralForceSubsystem forces(system);
    SimTK::MobilizedBody::Slider slider(matter.updGround(), SimTK::Transform(),
                                        SimTK::Body::Rigid(SimTK::MassProperties(1, SimTK::Vec3(0), SimTK::UnitInertia(1))),
                                        SimTK::Transform());
    const RestraintSpec r{30e3, 1e-3};
    RestraintSpring(forces, slider, r);
    system.realizeTopology();
    SimTK::State s = system.getDefaultState();
    slider.setOneQ(s, 0, -4e-3);
    system.realize(s, SimTK::Stage::Dynamics);
    const double f = system.getMobilityForces(s, SimTK::Stage::Dynamics)[slider.getFirstUIndex(s)];
    EXPECT_NEAR(f, 30e3 * 3e-3, 1e-9);  // 90 N pushing back towards neutral
    EXPECT_NEAR(system.calcPotentialEnergy(s), calcRestraintEnergy(-4e-3, r), 1e-12);
}

}  // namespace kneewear
