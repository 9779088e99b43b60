#include "iso14243/iso14243_station.h"

#include <array>
#include <stdexcept>

#include "machine/quasi_static_equilibrium.h"
#include "machine/relative_kinematics.h"
#include "machine/tibial_axes.h"
#include "machine/waveform_axis.h"

namespace kneewear {

Iso14243Restraints getIso14243Restraints(int edition) {
    const double perMm = 1e3, perDeg = 180 / SimTK::Pi, deg = SimTK::Pi / 180;
    if (edition == 2009) return {{9.3 * perMm, 2.5e-3}, {0.13 * perDeg, 6 * deg}};
    if (edition == 2002) return {{30 * perMm, 0}, {0.6 * perDeg, 0}};
    throw std::invalid_argument("getIso14243Restraints: edition " + std::to_string(edition) +
                                "; expected 2002 or 2009");
}

namespace {

enum Axis { Ap = 0, Ml, Si, Ie, Vv, kNumAxes };  // TibialAxis, as indices

}  // namespace

struct Iso14243Station::Model {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    SimTK::MobilizedBody::Pin flexion;
    std::array<SimTK::MobilizedBody, kNumAxes> axes;
    std::unique_ptr<ElasticFoundationContact> contact;
    std::unique_ptr<QuasiStaticEquilibrium> equilibrium;
};

Iso14243Station::Iso14243Station(Iso14243StationSpec spec)
    : m_spec(std::move(spec)), m_model(std::make_unique<Model>()) {
    Model& m = *m_model;
    // Quasi-static: masses only make the mass matrix regular.
    const SimTK::Body::Rigid body(SimTK::MassProperties(1, SimTK::Vec3(0), SimTK::UnitInertia(1e-3)));
    m.flexion = addFlexionAxis(m.matter.updGround(), m_spec.X_GF0, body);
    WaveformMotion(m.flexion, m_spec.flexion);

    SimTK::MobilizedBody parent = m.matter.updGround();
    for (int k = 0; k < kNumAxes; ++k) parent = m.axes[k] = addTibialAxis(parent, TibialAxis(k), m_spec.X_GI0, body);
    WaveformMobilityForce(m.forces, m.axes[Si], 0, m_spec.axialForce);
    WaveformMobilityForce(m.forces, m.axes[Ap], 0, m_spec.apForce);
    WaveformMobilityForce(m.forces, m.axes[Ie], 0, m_spec.ieTorque);
    RestraintSpring(m.forces, m.axes[Ap], m_spec.restraints.ap);
    RestraintSpring(m.forces, m.axes[Ie], m_spec.restraints.ie);
    const double momentPerNewton = m_spec.calcAxialOffsetMoment(1, m_spec.axialForceMedialOffset);
    if (momentPerNewton != 0) WaveformMobilityForce(m.forces, m.axes[Vv], 0, m_spec.axialForce, momentPerNewton);

    m_damage = std::make_shared<DamageField>(m_spec.insertInI.getNumElements());
    m.contact = makeKneeContact(m.forces, m.flexion, m.axes[Vv], m_spec, m_damage);
    m.system.realizeTopology();

    // All five tibial axes are unknowns. Their speeds bound each frame's
    // trust region (m/s, rad/s: 2 mm, 1 mm, 3 mm, 0.03 and 0.02 rad in a
    // 50th of a 1 s cycle): AP and IE move freely in force control, si
    // follows the layer's deflection.
    const std::array<double, kNumAxes> maxSpeed = {0.1, 0.05, 0.15, 1.5, 1.0};
    const std::array<const PeriodicSpline*, kNumAxes> loads = {&m_spec.apForce, nullptr, &m_spec.axialForce,
                                                               &m_spec.ieTorque, nullptr};
    std::vector<EquilibriumAxis> unknowns;
    for (int k = 0; k < kNumAxes; ++k) {
        EquilibriumAxis a{m.axes[k], kneewear::getName(TibialAxis(k)), isRotational(TibialAxis(k)), maxSpeed[k], {}};
        if (const PeriodicSpline* w = loads[k])
            a.calcAppliedLoad = [w](const SimTK::State& s) { return w->calcValue(s.getTime()); };
        if (k == Vv && momentPerNewton != 0)
            a.calcAppliedLoad = [this, momentPerNewton](const SimTK::State& s) {
                return momentPerNewton * m_spec.axialForce.calcValue(s.getTime());
            };
        unknowns.push_back(std::move(a));
    }
    EquilibriumSettings settings;
    settings.owner = "Iso14243Station";
    settings.calcForceScale = [this](const SimTK::State& s) { return m_spec.axialForce.calcValue(s.getTime()); };
    settings.seatAxis = Si;
    m.equilibrium = std::make_unique<QuasiStaticEquilibrium>(m.system, *m.contact, std::move(unknowns), settings);
}

Iso14243Station::~Iso14243Station() = default;

const ElasticFoundationContact& Iso14243Station::getContact() const { return *m_model->contact; }
const QuasiStaticEquilibrium& Iso14243Station::getEquilibrium() const { return *m_model->equilibrium; }

SimTK::State Iso14243Station::findStaticPose() { return m_model->equilibrium->findStaticPose(); }

std::vector<SimTK::State> Iso14243Station::simulateCycle(const SimTK::State& start, int numFrames) {
    return m_model->equilibrium->simulateCycle(start, numFrames, getCycleDuration(), &m_lastCycle, &m_lastCycle);
}

std::vector<double> Iso14243Station::calcResiduals(const SimTK::State& s) const {
    return m_model->equilibrium->calcResiduals(s);
}

KneeKinematics Iso14243Station::calcKinematics(const SimTK::State& s) const {
    const Model& m = *m_model;
    return calcKneeKinematics(m.flexion.getBodyTransform(s), m.axes[Vv].getBodyTransform(s), m_spec.calcX_FI0());
}

std::vector<FrameOutput> Iso14243Station::calcFrameOutputs(const SimTK::State& s) const {
    const Model& m = *m_model;
    const double t = s.getTime();
    // Anatomical signs (internal rotation and torque positive), as the inputs.
    const double sign = m_spec.getAnatomicalSign();
    std::vector<FrameOutput> out = getFrameOutputs(calcKinematics(s), sign);
    out.push_back({"axial_load_N", m_spec.axialForce.calcValue(t)});
    out.push_back({"ap_force_N", m_spec.apForce.calcValue(t)});
    out.push_back({"ie_torque_Nm", sign * m_spec.ieTorque.calcValue(t)});
    const double apAxis = m.axes[Ap].getOneQ(s, 0), ieAxis = m.axes[Ie].getOneQ(s, 0);
    out.push_back({"ap_restraint_N", calcRestraintForce(apAxis, m_spec.restraints.ap)});
    out.push_back({"ie_restraint_Nm", sign * calcRestraintForce(ieAxis, m_spec.restraints.ie)});
    // The actuators' own readings: what a displacement-controlled station replays.
    out.push_back({"ap_axis_mm", apAxis * 1e3});
    out.push_back({"ie_axis_deg", sign * ieAxis * 180 / SimTK::Pi});
    if (m_spec.measuredKinematics) appendMeasuredOutputs(*m_spec.measuredKinematics, t, sign, out);
    return out;
}

}  // namespace kneewear
