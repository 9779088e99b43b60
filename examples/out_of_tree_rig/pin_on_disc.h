// A pin-on-disc wear tester, built outside kneewear against its installed
// package: a flat UHMWPE pin (the elastic-foundation layer) pressed with a
// constant load F onto a rigid disc that turns at one revolution per cycle.
//
// Bodies: Ground -> Slider (the pin, vertical, load-controlled by a
// MobilityConstantForce) and Ground -> Pin (the disc, about ground z, its
// speed prescribed by Motion::Steady). Static and forward analysis are
// quasi-static: the load is constant, so each frame sets the disc angle
// omega t and solves the pin's height for contact force = F.
//
// Closed form (Archard, unworn flat pin, uniform pressure F / A): one cycle
// wears V = k F 2 pi rbar, where rbar is the pin face's mean distance from
// the disc axis; for a square pin of side a centred at track radius r_c,
// rbar = r_c (1 + a^2 / (24 r_c^2)) + O(a^4 / r_c^3).
#pragma once

#include <memory>

#include "driver/rig.h"
#include "io/study.h"
#include "material/foundation_material.h"

namespace pin_on_disc {

/// The tester. SI units.
struct PinOnDiscSpec {
    double load = 100;               ///< F (N)
    double trackRadius = 0.02;       ///< r_c: disc axis to pin centre (m)
    double pinSide = 0.006;          ///< a: square pin face (m)
    int pinCells = 24;               ///< cells per side of the face (2 triangles each)
    double pinThickness = 0.008;     ///< h: elastic-foundation thickness (m)
    double cycleDuration = 1.0;      ///< one revolution (s)
    kneewear::FoundationMaterial material = kneewear::FoundationMaterial::linearUhmwpe();

    /// The closed form's mean distance of the face from the disc axis (m).
    double calcMeanRadius() const { return trackRadius * (1 + pinSide * pinSide / (24 * trackRadius * trackRadius)); }
};

/// The spec of a study's [station] (load_N, track_radius_mm, pin_side_mm,
/// pin_cells, pin_thickness_mm, cycle_s) and [material]. Throws
/// kneewear::InputError naming the file and field.
PinOnDiscSpec makePinOnDiscSpec(const kneewear::Study& study);

class PinOnDiscRig : public kneewear::Rig {
public:
    explicit PinOnDiscRig(const PinOnDiscSpec& spec);
    ~PinOnDiscRig() override;

    std::string getName() const override { return "pin-on-disc"; }
    const kneewear::ElasticFoundationContact& getContact() const override;
    kneewear::DamageField& updDamageField() override { return *m_damage; }
    double getCycleDuration() const override { return m_spec.cycleDuration; }
    SimTK::State findStaticPose() override;
    std::vector<SimTK::State> simulateCycle(const SimTK::State& start, int numFrames) override;
    std::vector<kneewear::FrameOutput> calcFrameOutputs(const SimTK::State& s) const override;

    const PinOnDiscSpec& getSpec() const { return m_spec; }

private:
    struct Model;
    void solveEquilibrium(SimTK::State& s) const;

    PinOnDiscSpec m_spec;
    std::shared_ptr<kneewear::DamageField> m_damage;
    std::unique_ptr<Model> m_model;
};

/// Adds "pin-on-disc" to kneewear's rig registry.
void registerPinOnDisc();

}  // namespace pin_on_disc
