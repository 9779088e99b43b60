// Force-controlled knee-simulator station after ISO 14243-1 (load control,
// as on Stanmore/Instron-type machines and AMTI machines run in load mode),
// as a Simbody system. The worked example of rigs/README.md.
//
// Ground G: x anterior, y medial-lateral, z superior.
//   Femoral side: Ground -> Pin "flexion" (about -y through the flexion axis,
//                 motion: WaveformMotion) -> femoral component (frame F).
//   Tibial side:  Ground -> Slider "ap" (x) -> Slider "ml" (y) -> Slider "si" (z)
//                 -> Pin "ie" (about z) -> Pin "vv" (about x) -> insert (frame I).
// Loads (WaveformMobilityForce): the axial force on si (pushes the tibia up,
// N), the AP force on ap (N, +anterior) and the IE torque on ie (N m, about
// +z). Soft-tissue restraint springs (RestraintSpring) on ap and ie, about
// the zero pose. ml and vv are free, as on the AMTI station: the load shares
// between the condyles as the contact dictates. So flexion is the only
// motion input; AP and IE kinematics come out of the contact mechanics.
//
// Forward analysis is quasi-static (machine/quasi_static_equilibrium.h): at
// every frame all five tibial axes are in equilibrium.
#pragma once

#include <memory>

#include "driver/rig.h"
#include "numerics/periodic_spline.h"
#include "machine/knee_implant.h"
#include "machine/quasi_static_equilibrium.h"
#include "machine/knee_kinematics.h"
#include "machine/restraint_spring.h"

namespace kneewear {

/// The soft-tissue restraint defaults of one edition of ISO 14243-1, in SI.
struct Iso14243Restraints {
    RestraintSpec ap;  ///< N/m and m
    RestraintSpec ie;  ///< N m/rad and rad
};

/// Restraint defaults by edition, as reported in the secondary literature
/// for cruciate-retaining designs (the standard is sold by ISO; check your
/// copy): 2009 (second edition): AP 9.3 N/mm with a +-2.5 mm free zone, IE
/// 0.13 N m/deg with a +-6 deg free zone; 2002 (first edition): AP 30 N/mm,
/// IE 0.6 N m/deg, no free zone. Throws std::invalid_argument for another edition.
Iso14243Restraints getIso14243Restraints(int edition);

struct Iso14243StationSpec : KneeImplant {
    PeriodicSpline flexion;                   ///< rad, positive = knee flexion
    PeriodicSpline axialForce;                ///< N, > 0 compressive
    PeriodicSpline apForce;                   ///< N on the tibia, + anterior
    PeriodicSpline ieTorque;                  ///< N m on the tibia, about +z
    Iso14243Restraints restraints = getIso14243Restraints(2009);
    /// The axial force line's offset from the insert origin towards medial
    /// (m); its moment loads vv (KneeImplant::calcAxialOffsetMoment). The
    /// study's default is the standard's 7 % of the insert width.
    double axialForceMedialOffset = 0;
};

class Iso14243Station : public Rig {
public:
    explicit Iso14243Station(Iso14243StationSpec spec);
    ~Iso14243Station() override;

    std::string getName() const override { return "iso14243-1"; }
    const ElasticFoundationContact& getContact() const override;
    /// The quasi-static solver over the station's non-motion axes.
    const QuasiStaticEquilibrium& getEquilibrium() const;
    DamageField& updDamageField() override { return *m_damage; }
    double getCycleDuration() const override { return m_spec.flexion.getPeriod(); }
    SimTK::State findStaticPose() override;
    std::vector<SimTK::State> simulateCycle(const SimTK::State& start, int numFrames) override;
    CyclePoses getLastCyclePoses() const override { return m_lastCycle; }
    void setLastCyclePoses(CyclePoses poses) override { m_lastCycle = std::move(poses); }
    /// Kinematics (knee_kinematics.h), the applied loads axial_load_N,
    /// ap_force_N, ie_torque_Nm, the restraint springs' ap_restraint_N,
    /// ie_restraint_Nm, and the ap and ie actuator positions ap_axis_mm,
    /// ie_axis_deg (what a displacement-controlled station would replay).
    std::vector<FrameOutput> calcFrameOutputs(const SimTK::State& s) const override;

    const Iso14243StationSpec& getSpec() const { return m_spec; }
    /// Insert relative to the femoral component; state realized to Position.
    KneeKinematics calcKinematics(const SimTK::State& s) const;
    /// Generalized force residual on ap, ml, si, ie, vv (N or N m).
    std::vector<double> calcResiduals(const SimTK::State& s) const;

private:
    struct Model;
    Iso14243StationSpec m_spec;
    std::shared_ptr<DamageField> m_damage;
    CyclePoses m_lastCycle;  // the quasi-static solver's last cycle, the next one's start
    std::unique_ptr<Model> m_model;
};

}  // namespace kneewear
