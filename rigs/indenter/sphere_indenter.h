// Sphere indenter: a benchtop rig for the contact element. A rigid sphere on
// a vertical slider presses into an elastic-foundation layer fixed to ground.
// Used by the contact demo, the contact benchmark and the contact tests, where
// the elastic-foundation force has a closed form.
#pragma once

#include <memory>

#include "contact/elastic_foundation_contact.h"

namespace kneewear {

/// Geometry and material of the indenter. Lengths m.
struct SphereIndenterSpec {
    double sphereRadius = 0.02;     ///< R (m)
    int sphereLevels = 6;           ///< icosphere subdivisions (20 * 4^levels triangles)
    double layerSize = 0.03;        ///< side of the square layer (m)
    int layerCells = 40;            ///< cells per side (2 triangles per cell)
    double layerThickness = 0.006;  ///< h (m)
    FoundationMaterial material = FoundationMaterial::linearUhmwpe();
};

class SphereIndenter {
public:
    explicit SphereIndenter(const SphereIndenterSpec& spec);
    SphereIndenter(const SphereIndenter&) = delete;
    SphereIndenter& operator=(const SphereIndenter&) = delete;

    const SimTK::MultibodySystem& getSystem() const { return m_system; }
    const ElasticFoundationContact& getContact() const { return *m_contact; }
    const SimTK::MobilizedBody::Slider& getSlider() const { return m_slider; }
    const SphereIndenterSpec& getSpec() const { return m_spec; }

    /// A state realized to Dynamics with the sphere's lowest point at
    /// z = -indentation (m) and sliding down at `speed` (m/s).
    SimTK::State makeState(double indentation, double speed = 0) const;

    /// Indentation (m) at which the contact's vertical force equals `load` (N),
    /// by TOMS 748 (findRoot) on the slider position (static equilibrium of the sphere).
    double findIndentationForLoad(double load) const;

private:
    SphereIndenterSpec m_spec;
    SimTK::MultibodySystem m_system;
    SimTK::SimbodyMatterSubsystem m_matter;
    SimTK::GeneralForceSubsystem m_forces;
    SimTK::MobilizedBody::Slider m_slider;
    std::unique_ptr<ElasticFoundationContact> m_contact;
};


/// Closed-form elastic-foundation force (N) of a rigid sphere of radius R (m)
/// pressed a depth delta (m) into a linear layer of confined modulus K (Pa)
/// and thickness h (m), springs along the layer normal:
///     F = (K / h) * integral_0^a (delta - R + sqrt(R^2 - r^2)) 2 pi r dr
///       = (K / h) * pi * delta^2 * (R - delta / 3),    a^2 = delta (2 R - delta).
double calcSphereOnLayerForce(double confinedModulus, double thickness, double radius,
                              double indentation);

}  // namespace kneewear
