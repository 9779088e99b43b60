#include "machine/restraint_spring.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace kneewear {
namespace {

void validate(const RestraintSpec& r) {
    if (!(r.stiffness >= 0) || !(r.freeZone >= 0))
        throw std::invalid_argument("RestraintSpec: stiffness " + std::to_string(r.stiffness) + " and free zone " +
                                    std::to_string(r.freeZone) + "; expected both finite and >= 0");
}

class RestraintSpringImpl : public SimTK::Force::Custom::Implementation {
public:
    RestraintSpringImpl(const SimTK::MobilizedBody& mobod, RestraintSpec spec) : m_mobod(mobod), m_spec(spec) {
        validate(spec);
    }
    void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>&, SimTK::Vector_<SimTK::Vec3>&,
                   SimTK::Vector& mobilityForces) const override {
        m_mobod.applyOneMobilityForce(s, 0, calcRestraintForce(m_mobod.getOneQ(s, 0), m_spec), mobilityForces);
    }
    SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override {
        return calcRestraintEnergy(m_mobod.getOneQ(s, 0), m_spec);
    }

private:
    SimTK::MobilizedBody m_mobod;
    RestraintSpec m_spec;
};

}  // namespace

double calcRestraintForce(double q, const RestraintSpec& spec) {
    validate(spec);
    const double beyond = std::abs(q) - spec.freeZone;
    return beyond > 0 ? -spec.stiffness * std::copysign(beyond, q) : 0.0;
}

double calcRestraintEnergy(double q, const RestraintSpec& spec) {
    validate(spec);
    const double beyond = std::abs(q) - spec.freeZone;
    return beyond > 0 ? 0.5 * spec.stiffness * beyond * beyond : 0.0;
}

RestraintSpring::RestraintSpring(SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& mobod,
                                 RestraintSpec spec)
    : SimTK::Force::Custom(forces, new RestraintSpringImpl(mobod, spec)) {}

}  // namespace kneewear
