// Soft-tissue restraint of a load-controlled simulator axis (ISO 14243-1):
// a linear spring on one mobility with an optional free zone around the
// neutral position q = 0,
//
//     f(q) = -k (q - c)   for q >  c
//     f(q) = 0            for |q| <= c
//     f(q) = -k (q + c)   for q < -c
//     V(q) = k/2 (|q| - c)^2 beyond the free zone, 0 inside
//
// | symbol | meaning                         | unit (slider / pin) |
// | k      | stiffness, >= 0                 | N/m / N m/rad       |
// | c      | free-zone half-width, >= 0      | m / rad             |
// | f      | generalized force on the axis   | N / N m             |
//
// Pitfall: the standard states k in N/mm and N m/deg; convert at the edge
// (the study reader), never here.
#pragma once

#include "common/simbody.h"

namespace kneewear {

struct RestraintSpec {
    double stiffness = 0;  ///< k: N/m (slider) or N m/rad (pin), >= 0
    double freeZone = 0;   ///< c: half-width of the free zone (m or rad), >= 0
};

/// f(q) of the header (N or N m). Throws std::invalid_argument for k < 0 or c < 0.
double calcRestraintForce(double q, const RestraintSpec& spec);

/// V(q) of the header (J); -dV/dq = f.
double calcRestraintEnergy(double q, const RestraintSpec& spec);

/// The restraint on the single mobility of a 1-dof mobilizer, as a Simbody
/// force element (conservative: reports V as its potential energy).
class RestraintSpring : public SimTK::Force::Custom {
public:
    RestraintSpring(SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& mobod, RestraintSpec spec);
};

}  // namespace kneewear
