// Pin-on-plate wear tester: a flat-ended or spherical polyethylene pin pressed onto a
// CoCr plate that moves along a path under the pin, the test that wear
// factors and their cross-shear dependence are measured on (Wang 1997;
// Kang et al. 2008). The pin's face is the elastic-foundation layer (its
// length the layer thickness); the plate is rigid and flat.
//
//   Pin:   slider along ground z carrying the load F(t) = F + F_a sin(2 pi t / T),
//          its height solved for static equilibrium at every frame; it may
//          turn about its axis (pin_rotation_deg: a sinusoid of that amplitude).
//   Plate: translates in ground x, y along the path, relative to the pin axis:
//     linear     reciprocating stroke L along x at speed v    T = 2 L / v
//     rectangle  A (x) by B (y) walked at speed v            T = 2 (A + B) / v
//     circle     diameter D at speed v                        T = pi D / v
//     ellipse    axes A (x), B (y) at a constant angular rate, T = cycle_s
//     table      a CSV of time_s, x_mm, y_mm [, rotation_deg] over one cycle
//                T = cycle_s, periodic cubic splines through the rows
//   Frames sample t_i = i T / n; each sees the path velocity at t_i.
//
// Outputs: the insert measures (wear volume = the pin's volume loss), its
// cross-shear and sliding distance per cycle (summary.json), with CS of a
// rectangle at constant load min(A, B) / (A + B) (cross_shear.h).
// A spherical end (pin_end_radius_mm > 0) is a cap of that radius over the
// pin's diameter; its lowest point touches the plate at zero load.
// Limitations: the plate does not wear.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "driver/rig.h"
#include "numerics/periodic_spline.h"
#include "io/study.h"
#include "material/foundation_material.h"

namespace kneewear {

struct PlatePath {
    enum class Shape { Linear, Rectangle, Circle, Ellipse, Table };
    Shape shape = Shape::Rectangle;
    double a = 0.025;       ///< stroke L, side A, diameter D or x axis A (m)
    double b = 0.010;       ///< side B or y axis B (m); unused by linear and circle
    double speed = 0.035;   ///< v (m/s), not used by the ellipse
    double cycle = 1;       ///< T of the ellipse and the table (s)
    /// Table: x(t), y(t) (m) and, if the file has it, the pin's rotation (rad).
    std::shared_ptr<const PeriodicSpline> x, y, rotation;

    /// T (s).
    double calcCycleDuration() const;
    /// Plate position p (m) and velocity v (m/s) in the pin's x-y at time t (s).
    void calcMotion(double t, SimTK::Vec2& position, SimTK::Vec2& velocity) const;
    /// Sliding distance of one cycle (m).
    double calcSlidingDistancePerCycle() const;
};

struct PinOnPlateSpec {
    double pinDiameter = 0.009;      ///< face diameter (m)
    double pinEndRadius = 0;         ///< spherical end's radius (m), >= diameter / 2; 0: flat
    double pinLength = 0.012;        ///< polyethylene pin length: the layer thickness (m)
    int pinCells = 24;               ///< cells across the face's square-to-disc grid
    double load = 80;                ///< F (N)
    double loadAmplitude = 0;        ///< F_a (N), < F
    double pinRotationAmplitude = 0; ///< pin rotation about its axis, amplitude (rad), sinusoid at 1/T
    PlatePath path;
    FoundationMaterial material = FoundationMaterial::linearUhmwpe();
};

/// The spec of a study's [station] (fields with units in their names);
/// InputError naming the file and field.
PinOnPlateSpec makePinOnPlateSpec(const Study& study);

class PinOnPlateRig : public Rig {
public:
    explicit PinOnPlateRig(const PinOnPlateSpec& spec);
    ~PinOnPlateRig() override;

    std::string getName() const override { return "pin-on-plate"; }
    const ElasticFoundationContact& getContact() const override;
    DamageField& updDamageField() override { return *m_damage; }
    double getCycleDuration() const override { return m_spec.path.calcCycleDuration(); }
    SimTK::State findStaticPose() override;
    std::vector<SimTK::State> simulateCycle(const SimTK::State& start, int numFrames) override;
    std::vector<FrameOutput> calcFrameOutputs(const SimTK::State& s) const override;

    const PinOnPlateSpec& getSpec() const { return m_spec; }

private:
    struct Model;
    void setMotion(SimTK::State& s) const;
    void solveEquilibrium(SimTK::State& s) const;
    double calcLoad(double t) const;

    PinOnPlateSpec m_spec;
    std::shared_ptr<DamageField> m_damage;
    std::unique_ptr<Model> m_model;
};

}  // namespace kneewear
