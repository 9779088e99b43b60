// The response of one elastic-foundation element (contact/README.md,
// "Equations"), given where its ray met the rigid surface: a pure function
// of the element's geometry, the law and the relative velocity at the hit,
// so a test drives it without a Simbody system. Inline: the contact calls it
// for every element in reach at every evaluation.
//   s = (d - delta) / (h - delta)           layer strain (E2; 0 where d <= delta)
//   p = law(s) (E1, E3), x (1 - c_d v_n)    damped by the approach rate
//   F_B = -p A n + mu p A tanh(|v_t| / v_s) v_t / |v_t|
//   k = A dp/dd = A E_t(p) / (c (h - delta)), damped alike
#pragma once

#include <algorithm>
#include <cmath>

#include "contact/contact_report.h"
#include "material/foundation_material.h"

namespace kneewear {

/// The law's constants an element needs (SI; contact/README.md, "Parameters").
struct ElementLaw {
    const FoundationMaterial& material;
    double dampingCoefficient = 0;          ///< c_d (s/m)
    double frictionCoefficient = 0;         ///< mu (-)
    double frictionTransitionSpeed = 1e-3;  ///< v_s (m/s)
};

/// Completes `c` (its deflection d, layerNormalInG n and rigidNormalInG set)
/// with pressure, normal stiffness, slip, force and strain energy, for an
/// element of area A (m^2), thickness h and damage depth delta (m), whose
/// rigid surface point moves at v_rel relative to the element (G, m/s). `R_BG`
/// expresses the slip in B. Leaves them zero where d <= delta or the damped
/// pressure is not positive.
inline void calcElementResponse(const ElementLaw& law, double area, double h, double delta, const SimTK::Vec3& v_rel,
                                const SimTK::Rotation& R_BG, ElementContact& c) {
    const double d = c.deflection;
    if (d <= delta) return;
    const SimTK::Vec3& n_G = c.layerNormalInG;
    const SimTK::Vec3& nRigid_G = c.rigidNormalInG;
    const FoundationMaterial& mat = law.material;
    const double pElastic = calcPressureFromLayerStrain(mat, calcLayerStrain(d, delta, h));
    double p = pElastic;
    const double v_n = SimTK::dot(v_rel, n_G);
    // Slip is tangent to the rigid surface: in contact the layer is pressed
    // into the rigid shape, so the interface is the rigid surface.
    const SimTK::Vec3 v_t = v_rel - SimTK::dot(v_rel, nRigid_G) * nRigid_G;
    // dp/dd = (dp/ds) / (h - delta), dp/ds = E_t(p) / c (the confined law);
    // damping scales it as it scales p.
    double slope = calcTangentModulus(mat, p) / (calcConfinementFactor(mat.poissonsRatio) * (h - delta));
    if (law.dampingCoefficient > 0) {
        const double scale = 1 - law.dampingCoefficient * v_n;
        p = std::max(0.0, p * scale);
        slope *= scale;
    }
    if (p <= 0) return;
    c.normalStiffness = slope * area;
    SimTK::Vec3 F = -p * area * n_G;
    const double speed = v_t.norm();
    if (law.frictionCoefficient > 0 && speed > 0)
        F += (law.frictionCoefficient * p * area * std::tanh(speed / law.frictionTransitionSpeed) / speed) * v_t;
    c.pressure = p;
    c.slipVelocityInB = R_BG * v_t;
    c.forceOnLayerInG = F;
    c.strainEnergy = calcStrainEnergyDensityAtPressure(mat, pElastic) * area * (h - delta);
}

}  // namespace kneewear
