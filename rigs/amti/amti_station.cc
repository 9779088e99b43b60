#include "amti/amti_station.h"

#include <cmath>
#include <stdexcept>

#include "machine/quasi_static_equilibrium.h"
#include "machine/relative_kinematics.h"
#include "machine/tibial_axes.h"
#include "machine/waveform_axis.h"

namespace kneewear {

void AmtiStationSpec::setDisplacementControl(PeriodicSpline ap, PeriodicSpline ie, PeriodicSpline axial) {
    axes[static_cast<int>(AmtiAxis::Ap)].control = AxisControl::Motion;
    axes[static_cast<int>(AmtiAxis::Ap)].waveform = std::move(ap);
    axes[static_cast<int>(AmtiAxis::Ie)].control = AxisControl::Motion;
    axes[static_cast<int>(AmtiAxis::Ie)].waveform = std::move(ie);
    axes[static_cast<int>(AmtiAxis::Si)].control = AxisControl::Load;
    axes[static_cast<int>(AmtiAxis::Si)].waveform = std::move(axial);
    axes[static_cast<int>(AmtiAxis::Ml)].control = AxisControl::Free;
    axes[static_cast<int>(AmtiAxis::Vv)].control = AxisControl::Free;
}

struct AmtiStation::Model {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    SimTK::MobilizedBody::Pin flexion;
    std::array<SimTK::MobilizedBody, kNumAmtiAxes> axes;
    std::unique_ptr<ElasticFoundationContact> contact;
    std::unique_ptr<QuasiStaticEquilibrium> equilibrium;  // over the non-motion axes
};

AmtiStation::AmtiStation(AmtiStationSpec spec) : m_spec(std::move(spec)), m_model(std::make_unique<Model>()) {
    Model& m = *m_model;
    for (int k = 0; k < kNumAmtiAxes; ++k) {
        const AmtiAxisSpec& a = m_spec.axes[k];
        if (a.control != AxisControl::Free && !a.waveform)
            throw std::invalid_argument(std::string("AmtiStation: axis '") + kneewear::getName(AmtiAxis(k)) +
                                        "' is motion- or load-controlled but has no waveform");
        if (!(a.mass > 0))
            throw std::invalid_argument(std::string("AmtiStation: axis '") + kneewear::getName(AmtiAxis(k)) +
                                        "' mass " + std::to_string(a.mass) + " kg; expected > 0");
    }
    auto inertia = [](double mass) { return SimTK::MassProperties(mass, SimTK::Vec3(0), SimTK::UnitInertia(1e-3)); };
    m.flexion = addFlexionAxis(m.matter.updGround(), m_spec.X_GF0, SimTK::Body::Rigid(inertia(m_spec.femoralMass)));
    WaveformMotion(m.flexion, m_spec.flexion);

    SimTK::MobilizedBody parent = m.matter.updGround();
    for (int k = 0; k < kNumAmtiAxes; ++k) {
        const AmtiAxis axis = AmtiAxis(k);
        const double mass = m_spec.axes[k].mass + (k == kNumAmtiAxes - 1 ? m_spec.insertMass : 0);
        SimTK::MobilizedBody mobod = addTibialAxis(parent, axis, m_spec.X_GI0, SimTK::Body::Rigid(inertia(mass)));
        const AmtiAxisSpec& a = m_spec.axes[k];
        if (a.control == AxisControl::Motion) WaveformMotion(mobod, *a.waveform);
        if (a.control == AxisControl::Load) WaveformMobilityForce(m.forces, mobod, 0, *a.waveform);
        if (a.damping > 0 && m_spec.dynamic) SimTK::Force::MobilityLinearDamper(m.forces, mobod, 0, a.damping);
        if (a.spring.stiffness > 0) RestraintSpring(m.forces, mobod, a.spring);
        m.axes[k] = mobod;
        parent = mobod;
    }
    const AmtiAxisSpec& si = m_spec.axes[static_cast<int>(AmtiAxis::Si)];
    if (m_spec.axialForceMedialOffset != 0) {
        if (si.control != AxisControl::Load)
            throw std::invalid_argument("AmtiStation: axial force medial offset " +
                                        std::to_string(m_spec.axialForceMedialOffset) +
                                        " m needs a load-controlled si axis; si is not");
        WaveformMobilityForce(m.forces, m.axes[static_cast<int>(AmtiAxis::Vv)], 0, *si.waveform,
                              m_spec.calcAxialOffsetMoment(1, m_spec.axialForceMedialOffset));
    }
    m_damage = std::make_shared<DamageField>(m_spec.insertInI.getNumElements());
    m.contact = makeKneeContact(m.forces, m.flexion, m.axes.back(), m_spec, m_damage);
    m.system.realizeTopology();

    // Trust regions of one quasi-static frame: 1 mm, 3 mm on si (the layer's
    // deflection follows the axial load), 0.02 rad.
    std::vector<EquilibriumAxis> unknowns;
    EquilibriumSettings settings;
    settings.owner = "AmtiStation";
    settings.calcForceScale = [this](const SimTK::State& s) { return calcAppliedLoad(s, AmtiAxis::Si); };
    for (int k = 0; k < kNumAmtiAxes; ++k) {
        const AmtiAxis axis = AmtiAxis(k);
        if (m_spec.axes[k].control == AxisControl::Motion) continue;
        if (axis == AmtiAxis::Si) settings.seatAxis = static_cast<int>(unknowns.size());
        EquilibriumAxis a{m.axes[k], kneewear::getName(axis), isRotational(axis),
                          isRotational(axis) ? 1.0 : axis == AmtiAxis::Si ? 0.15 : 0.05, {}};  // m/s, rad/s
        if (m_spec.axes[k].control == AxisControl::Load || (axis == AmtiAxis::Vv && m_spec.axialForceMedialOffset != 0))
            a.calcAppliedLoad = [this, axis](const SimTK::State& s) { return calcAppliedLoad(s, axis); };
        unknowns.push_back(std::move(a));
    }
    m.equilibrium = std::make_unique<QuasiStaticEquilibrium>(m.system, *m.contact, std::move(unknowns), settings);
}

AmtiStation::~AmtiStation() = default;

const ElasticFoundationContact& AmtiStation::getContact() const { return *m_model->contact; }
const QuasiStaticEquilibrium& AmtiStation::getEquilibrium() const { return *m_model->equilibrium; }
const SimTK::MultibodySystem& AmtiStation::getSystem() const { return m_model->system; }

double AmtiStation::calcAppliedLoad(const SimTK::State& s, AmtiAxis axis) const {
    const AmtiAxisSpec& a = m_spec.axes[static_cast<int>(axis)];
    const double offsetMoment =
        axis == AmtiAxis::Vv && m_spec.axialForceMedialOffset != 0
            ? m_spec.calcAxialOffsetMoment(calcAppliedLoad(s, AmtiAxis::Si), m_spec.axialForceMedialOffset)
            : 0.0;
    return (a.control == AxisControl::Load ? a.waveform->calcValue(s.getTime()) : 0.0) + offsetMoment;
}

KneeKinematics AmtiStation::calcKinematics(const SimTK::State& s) const {
    const Model& m = *m_model;
    return calcKneeKinematics(m.flexion.getBodyTransform(s), m.axes.back().getBodyTransform(s), m_spec.calcX_FI0());
}

std::vector<FrameOutput> AmtiStation::calcFrameOutputs(const SimTK::State& s) const {
    std::vector<FrameOutput> out = getFrameOutputs(calcKinematics(s), m_spec.getAnatomicalSign());
    out.push_back({"axial_load_N", calcAppliedLoad(s, AmtiAxis::Si)});
    if (m_spec.measuredKinematics)
        appendMeasuredOutputs(*m_spec.measuredKinematics, s.getTime(), m_spec.getAnatomicalSign(), out);
    return out;
}

SimTK::State AmtiStation::findStaticPose() { return m_model->equilibrium->findStaticPose(); }

std::vector<SimTK::State> AmtiStation::simulateCycle(const SimTK::State& start, int numFrames) {
    const Model& m = *m_model;
    const double T = getCycleDuration();
    std::vector<SimTK::State> frames;
    frames.reserve(numFrames);
    if (!m_spec.dynamic) return m.equilibrium->simulateCycle(start, numFrames, T, &m_lastCycle, &m_lastCycle);
    SimTK::RungeKuttaMersonIntegrator integrator(m.system);
    integrator.setAccuracy(m_spec.integratorAccuracy);
    SimTK::TimeStepper stepper(m.system, integrator);
    stepper.initialize(start);
    frames.push_back(integrator.getState());
    m.system.realize(frames.back(), SimTK::Stage::Velocity);
    for (int i = 1; i < numFrames; ++i) {
        stepper.stepTo(start.getTime() + i * T / numFrames);
        frames.push_back(integrator.getState());
        m.system.realize(frames.back(), SimTK::Stage::Velocity);
    }
    return frames;
}

}  // namespace kneewear
