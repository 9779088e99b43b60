// AMTI knee-simulator station (docs/method.md section 7), as a Simbody system.
//
// Ground G: x anterior, y medial-lateral, z superior.
//   Femoral side: Ground -> Pin "flexion" (about -y through the flexion axis)
//                 -> femoral component (frame F, origin on the flexion axis).
//   Tibial side:  Ground -> Slider "ap" (x) -> Slider "ml" (y) -> Slider "si" (z)
//                 -> Pin "ie" (about z) -> Pin "vv" (about x) -> insert (frame I).
// Each of ap, ml, si, ie, vv is motion-controlled (WaveformMotion), load-
// controlled (WaveformMobilityForce) or free; flexion is always motion-
// controlled. The AMTI station in displacement control (the default): flexion,
// ap and ie motion; si load (the axial force pushes the tibia up, N); ml and
// vv free, so the load shares between the condyles as the contact dictates.
//
// Static analysis and the quasi-static forward analysis solve the
// equilibrium of every non-motion axis (machine/quasi_static_equilibrium.h):
// the generalized contact force balances the applied load on each. The
// dynamic forward analysis integrates one cycle (Runge-Kutta-Merson) from the
// static pose, with the carriage masses and axis dampers below.
#pragma once

#include <array>
#include <memory>
#include <optional>

#include "driver/rig.h"
#include "numerics/periodic_spline.h"
#include "machine/knee_implant.h"
#include "machine/quasi_static_equilibrium.h"
#include "machine/knee_kinematics.h"
#include "machine/restraint_spring.h"
#include "machine/tibial_axes.h"

namespace kneewear {

/// The tibial axes, in chain order (machine/tibial_axes.h).
using AmtiAxis = TibialAxis;
constexpr int kNumAmtiAxes = kNumTibialAxes;

enum class AxisControl { Motion, Load, Free };

/// One tibial axis: control mode, waveform (SI: m, rad, N or N m; motion
/// or load), carriage mass, damping and an optional spring.
struct AmtiAxisSpec {
    AxisControl control = AxisControl::Free;
    std::optional<PeriodicSpline> waveform;   ///< required for Motion and Load
    double mass = 1.0;                        ///< carriage (and moving fixture) mass (kg), > 0
    double damping = 0;                       ///< N s/m or N m s/rad; dynamic mode only
    RestraintSpec spring;                     ///< N/m or N m/rad, free zone m or rad; none when k = 0
};

struct AmtiStationSpec : KneeImplant {
    PeriodicSpline flexion;                   ///< rad, positive = knee flexion
    std::array<AmtiAxisSpec, kNumAmtiAxes> axes;
    /// The axial force line's offset from the insert origin towards medial
    /// (m): its moment loads vv (KneeImplant::calcAxialOffsetMoment). Needs
    /// a load-controlled si axis.
    double axialForceMedialOffset = 0;
    double femoralMass = 2.0;                 ///< kg
    double insertMass = 0.5;                  ///< kg
    bool dynamic = false;                     ///< forward analysis: dynamics (true) or quasi-static
    double integratorAccuracy = 1e-5;         ///< dynamic mode

    /// Sets the AMTI displacement-control modes: ap and ie motion, si load,
    /// ml and vv free (waveforms in SI: m, rad, N).
    void setDisplacementControl(PeriodicSpline ap, PeriodicSpline ie, PeriodicSpline axial);
};

class AmtiStation : public Rig {
public:
    explicit AmtiStation(AmtiStationSpec spec);
    ~AmtiStation() override;

    std::string getName() const override { return "amti"; }
    const ElasticFoundationContact& getContact() const override;
    /// The quasi-static solver over the station's non-motion axes.
    const QuasiStaticEquilibrium& getEquilibrium() const;
    DamageField& updDamageField() override { return *m_damage; }
    double getCycleDuration() const override { return m_spec.flexion.getPeriod(); }
    SimTK::State findStaticPose() override;
    std::vector<SimTK::State> simulateCycle(const SimTK::State& start, int numFrames) override;
    CyclePoses getLastCyclePoses() const override { return m_lastCycle; }
    void setLastCyclePoses(CyclePoses poses) override { m_lastCycle = std::move(poses); }
    /// Kinematics (knee_kinematics.h) and axial_load_N.
    std::vector<FrameOutput> calcFrameOutputs(const SimTK::State& s) const override;

    const AmtiStationSpec& getSpec() const { return m_spec; }
    const SimTK::MultibodySystem& getSystem() const;
    /// Insert relative to the femoral component (the measurement joint,
    /// knee_kinematics.h); state realized to Position.
    KneeKinematics calcKinematics(const SimTK::State& s) const;
    /// Applied load (N or N m) of a load-controlled axis at the state's time; 0 otherwise.
    double calcAppliedLoad(const SimTK::State& s, AmtiAxis axis) const;

private:
    struct Model;

    AmtiStationSpec m_spec;
    std::shared_ptr<DamageField> m_damage;
    CyclePoses m_lastCycle;  // the quasi-static solver's last cycle, the next one's start
    std::unique_ptr<Model> m_model;
};

}  // namespace kneewear
