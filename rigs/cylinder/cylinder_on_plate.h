// Cylinder-on-plate wear rig (docs/method.md section 6): the analytical
// validation of the damage method.
//
// A rigid cylinder (R_c = 40 mm, 30 mm long, axis along the plate's width)
// on a vertical slider under a constant 1000 N load spins about its own axis
// at a prescribed 2 pi rad/s on a linear elastic plate 40 x 20 x 10 mm
// (E = 463 MPa, nu = 0.46) fixed to ground. Plate contact grid: 400 x 1
// cells of 0.1 mm, two triangles per cell (800 elements).
//
// Bodies: Ground -> Slider (carriage, vertical, free: load-controlled by a
// MobilityConstantForce) -> Pin (cylinder, spin prescribed by Motion::Steady).
// Static analysis: root of (contact force - load) on the slider position.
// Forward analysis: quasi-static. The load is constant and the counterface
// axisymmetric, so the free axis stays in equilibrium at every frame; each
// frame sets the spin angle omega t and re-solves the slider equilibrium.
#pragma once

#include <memory>

#include "driver/rig.h"
#include "material/foundation_material.h"

namespace kneewear {

/// Geometry, load and motion of the cylinder-on-plate case. SI units.
struct CylinderOnPlateSpec {
    double cylinderRadius = 0.04;      ///< R_c (m)
    double cylinderLength = 0.03;      ///< (m)
    int cylinderFacets = 3600;         ///< facets around the cylinder
    double plateLength = 0.04;         ///< along the sliding direction x (m)
    double plateWidth = 0.02;          ///< w, along the cylinder axis y (m)
    double plateThickness = 0.01;      ///< h (m)
    int plateCells = 400;              ///< cells along x (one cell across the width)
    double load = 1000;                ///< F_n (N)
    double spinRate = 2 * SimTK::Pi;   ///< omega (rad/s); one cycle = one revolution
    FoundationMaterial material = FoundationMaterial::linearUhmwpe();

    /// Sliding distance per cycle S = 2 pi R_c (m) for one revolution.
    double calcSlidingDistancePerCycle() const { return 2 * SimTK::Pi * cylinderRadius; }
};

class CylinderOnPlateRig : public Rig {
public:
    explicit CylinderOnPlateRig(const CylinderOnPlateSpec& spec = {});
    ~CylinderOnPlateRig() override;

    std::string getName() const override { return "cylinder-on-plate"; }
    const ElasticFoundationContact& getContact() const override;
    DamageField& updDamageField() override { return *m_damage; }
    double getCycleDuration() const override { return 2 * SimTK::Pi / m_spec.spinRate; }
    SimTK::State findStaticPose() override;
    std::vector<SimTK::State> simulateCycle(const SimTK::State& start, int numFrames) override;

    const CylinderOnPlateSpec& getSpec() const { return m_spec; }

private:
    struct Model;
    // Sets the slider so the contact carries the load, at the state's time.
    void solveEquilibrium(SimTK::State& s) const;

    CylinderOnPlateSpec m_spec;
    std::shared_ptr<DamageField> m_damage;
    std::unique_ptr<Model> m_model;
};

}  // namespace kneewear
