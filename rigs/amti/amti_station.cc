#include "amti/amti_station.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "common/root_finding.h"
#include "machine/waveform_axis.h"

namespace kneewear {

const char* getName(AmtiAxis axis) {
    static const char* names[] = {"ap", "ml", "si", "ie", "vv"};
    return names[static_cast<int>(axis)];
}

namespace {

bool isRotational(AmtiAxis axis) { return axis == AmtiAxis::Ie || axis == AmtiAxis::Vv; }

// Mobilizer frame whose x (sliders) or z (pins) is the given ground axis.
SimTK::Transform getAxisFrame(AmtiAxis axis) {
    switch (axis) {
    case AmtiAxis::Ap: return SimTK::Transform();
    case AmtiAxis::Ml: return SimTK::Transform(SimTK::Rotation(SimTK::UnitVec3(0, 1, 0), SimTK::XAxis));
    case AmtiAxis::Si: return SimTK::Transform(SimTK::Rotation(SimTK::UnitVec3(0, 0, 1), SimTK::XAxis));
    case AmtiAxis::Ie: return SimTK::Transform();
    case AmtiAxis::Vv: return SimTK::Transform(SimTK::Rotation(SimTK::UnitVec3(1, 0, 0), SimTK::ZAxis));
    }
    return SimTK::Transform();
}

}  // namespace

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
    std::vector<AmtiAxis> unknowns;  // non-motion axes, in chain order
    std::unique_ptr<ElasticFoundationContact> contact;
    SimTK::Transform X_FI0;  // insert in femoral frame at the zero pose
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
    // Flexion turns the femoral component about -y (knee flexion positive).
    const SimTK::Transform X_flex(SimTK::Rotation(SimTK::UnitVec3(0, -1, 0), SimTK::ZAxis));
    m.flexion = SimTK::MobilizedBody::Pin(m.matter.updGround(), m_spec.X_GF0 * X_flex,
                                          SimTK::Body::Rigid(inertia(m_spec.femoralMass)), X_flex);
    WaveformMotion(m.flexion, m_spec.flexion);

    SimTK::MobilizedBody parent = m.matter.updGround();
    for (int k = 0; k < kNumAmtiAxes; ++k) {
        const AmtiAxis axis = AmtiAxis(k);
        const SimTK::Transform X_axis = getAxisFrame(axis);
        const SimTK::Transform X_inboard = k == 0 ? m_spec.X_GI0 * X_axis : X_axis;
        const double mass = m_spec.axes[k].mass + (k == kNumAmtiAxes - 1 ? m_spec.insertMass : 0);
        const SimTK::Body::Rigid body(inertia(mass));
        SimTK::MobilizedBody mobod =
            isRotational(axis) ? SimTK::MobilizedBody(SimTK::MobilizedBody::Pin(parent, X_inboard, body, X_axis))
                               : SimTK::MobilizedBody(SimTK::MobilizedBody::Slider(parent, X_inboard, body, X_axis));
        const AmtiAxisSpec& a = m_spec.axes[k];
        if (a.control == AxisControl::Motion) WaveformMotion(mobod, *a.waveform);
        else m.unknowns.push_back(axis);
        if (a.control == AxisControl::Load) WaveformMobilityForce(m.forces, mobod, 0, *a.waveform);
        if (a.damping > 0) SimTK::Force::MobilityLinearDamper(m.forces, mobod, 0, a.damping);
        m.axes[k] = mobod;
        parent = mobod;
    }
    m_damage = std::make_shared<DamageField>(m_spec.insertInI.getNumElements());
    ElasticFoundationParameters params;
    params.material = m_spec.material;
    params.thickness = m_spec.thickness;
    params.regions = m_spec.regions;
    params.damage = m_damage;
    m.contact = std::make_unique<ElasticFoundationContact>(m.forces, m.flexion, m_spec.femoralInF,
                                                           m.axes.back(), m_spec.insertInI, std::move(params));
    m.X_FI0 = ~m_spec.X_GF0 * m_spec.X_GI0;
    m.system.realizeTopology();
}

AmtiStation::~AmtiStation() = default;

const ElasticFoundationContact& AmtiStation::getContact() const { return *m_model->contact; }
const SimTK::MultibodySystem& AmtiStation::getSystem() const { return m_model->system; }

double AmtiStation::calcAppliedLoad(const SimTK::State& s, AmtiAxis axis) const {
    const AmtiAxisSpec& a = m_spec.axes[static_cast<int>(axis)];
    return a.control == AxisControl::Load ? a.waveform->calcValue(s.getTime()) : 0.0;
}

KneeKinematics AmtiStation::calcKinematics(const SimTK::State& s) const {
    const Model& m = *m_model;
    // Femoral frame in the insert frame, relative to the zero pose; the tibia
    // moves by the opposite of that, expressed along the insert's axes.
    const SimTK::Transform X_IF = ~m.axes.back().getBodyTransform(s) * m.flexion.getBodyTransform(s);
    const SimTK::Transform X_IF0 = ~m.X_FI0;
    const SimTK::Vec3 a = (~X_IF0.R() * X_IF.R())
                              .convertThreeAxesRotationToThreeAngles(SimTK::BodyRotationSequence, SimTK::ZAxis,
                                                                     SimTK::XAxis, SimTK::YAxis);
    const SimTK::Vec3 d = X_IF0.p() - X_IF.p();
    return {-a[2], -a[1], -a[0], d[0], d[1], d[2]};
}

std::vector<double> AmtiStation::calcResiduals(const SimTK::State& s) const {
    const Model& m = *m_model;
    m.system.realize(s, SimTK::Stage::Dynamics);
    SimTK::Vector g;
    m.matter.multiplyBySystemJacobianTranspose(s, m.system.getRigidBodyForces(s, SimTK::Stage::Dynamics), g);
    g += m.system.getMobilityForces(s, SimTK::Stage::Dynamics);
    std::vector<double> r;
    for (AmtiAxis axis : m.unknowns) r.push_back(g[m.axes[static_cast<int>(axis)].getFirstUIndex(s)]);
    return r;
}

bool AmtiStation::solveEquilibrium(SimTK::State& s, bool local) const {
    const Model& m = *m_model;
    const int n = static_cast<int>(m.unknowns.size());
    if (n == 0) return true;
    auto mobod = [&](int i) -> const SimTK::MobilizedBody& { return m.axes[static_cast<int>(m.unknowns[i])]; };
    // Residual scales: the applied axial load (>= 10 N), and that times 10 mm
    // for moments. A local solve stays within a trust region around the start
    // (1 mm, 3 mm on si, 0.02 rad) so it follows the equilibrium branch it
    // starts on instead of jumping to another (possibly unstable) one.
    const double forceScale = std::max(10.0, std::abs(calcAppliedLoad(s, AmtiAxis::Si)));
    std::vector<double> scale(n), q(n), step(n), lo(n), hi(n);
    for (int i = 0; i < n; ++i) {
        const bool rot = isRotational(m.unknowns[i]);
        scale[i] = rot ? 0.01 * forceScale : forceScale;
        step[i] = rot ? 1e-5 : 1e-6;
        q[i] = mobod(i).getOneQ(s, 0);
        const double region = !local ? SimTK::Infinity : rot ? 0.02 : m.unknowns[i] == AmtiAxis::Si ? 3e-3 : 1e-3;
        lo[i] = q[i] - region;
        hi[i] = q[i] + region;
    }
    auto setQ = [&](const std::vector<double>& x) {
        for (int i = 0; i < n; ++i) mobod(i).setOneQ(s, 0, x[i]);
    };
    auto merit = [&](const std::vector<double>& r) {
        double sum = 0;
        for (int i = 0; i < n; ++i) sum += (r[i] / scale[i]) * (r[i] / scale[i]);
        return sum;
    };
    // Far from equilibrium (residual above 10 % of the load) steps are accepted
    // when they lower the potential energy at frozen time: the layer's strain
    // energy minus the work of the applied loads. Energy descent heads for a
    // stable equilibrium where a residual-norm descent can stall on the kinks
    // of a worn surface or climb to an unstable one. Close in, the residual
    // norm decides: the ray-cast spring force is the energy's gradient only up
    // to the angle between layer and rigid normals.
    auto energy = [&] {
        m.system.realize(s, SimTK::Stage::Velocity);
        double e = m.contact->getContactReport(s).total.strainEnergy;
        for (int a = 0; a < n; ++a) e -= calcAppliedLoad(s, m.unknowns[a]) * mobod(a).getOneQ(s, 0);
        return e;
    };
    std::vector<double> r = calcResiduals(s);
    double e = energy();
    double mu = 1e-6;
    for (int iter = 0; iter < 60; ++iter) {
        if (merit(r) < 1e-8) return true;  // 1e-4 of the load
        SimTK::Matrix J(n, n);
        for (int k = 0; k < n; ++k) {
            std::vector<double> qk = q;
            qk[k] += step[k];
            setQ(qk);
            const std::vector<double> rk = calcResiduals(s);
            for (int i = 0; i < n; ++i) J(i, k) = (rk[i] - r[i]) / step[k];
        }
        // Levenberg-Marquardt on the stiffness K = -J: (K + mu diag|K|) dx = r.
        // Small mu is Newton; large mu steps along the generalized force,
        // i.e. downhill in potential energy, towards a stable equilibrium.
        bool improved = false;
        for (int tries = 0; tries < 10 && !improved; ++tries) {
            SimTK::Matrix A(n, n);
            SimTK::Vector rhs(n), dx;
            for (int a = 0; a < n; ++a) {
                rhs[a] = r[a];
                for (int b = 0; b < n; ++b) A(a, b) = -J(a, b) + (a == b ? mu * std::abs(J(a, a)) : 0.0);
            }
            SimTK::FactorLU(A).solve(rhs, dx);
            if (!std::isfinite(dx.normRMS())) {
                mu *= 10;
                continue;
            }
            // At most 0.5 mm or 0.02 rad per axis, and inside the trust region.
            double limit = 1;
            for (int a = 0; a < n; ++a)
                limit = std::min(limit, (isRotational(m.unknowns[a]) ? 0.02 : 5e-4) / std::max(std::abs(dx[a]), 1e-300));
            std::vector<double> trial(n);
            for (int a = 0; a < n; ++a) trial[a] = std::clamp(q[a] + limit * dx[a], lo[a], hi[a]);
            setQ(trial);
            const double et = energy();
            const std::vector<double> rt = calcResiduals(s);
            if (merit(r) > 1e-2 ? et < e : merit(rt) < merit(r)) {
                improved = true;
                q = trial;
                r = rt;
                e = et;
                mu = std::max(mu / 10, 1e-6);
            } else {
                mu *= 10;
            }
        }
        if (!improved) break;
    }
    setQ(q);
    return merit(calcResiduals(s)) < 1e-8;
}

void AmtiStation::throwNoEquilibrium(const SimTK::State& s) const {
    const std::vector<double> r = calcResiduals(s);
    std::ostringstream msg;
    msg << "AmtiStation: no quasi-static equilibrium at t = " << s.getTime() << " s; residuals";
    for (size_t i = 0; i < r.size(); ++i) msg << ' ' << kneewear::getName(m_model->unknowns[i]) << '=' << r[i];
    m_model->system.realize(s, SimTK::Stage::Velocity);
    const ContactReport& report = m_model->contact->getContactReport(s);
    msg << " (N or N m), " << report.total.numInContact << " elements in contact carrying "
        << -report.total.forceOnLayerInG[2] << " N of " << calcAppliedLoad(s, AmtiAxis::Si)
        << " N. The contact may be lost or the free axes unstable at this point of the cycle";
    throw std::runtime_error(msg.str());
}

void AmtiStation::seatOnSi(SimTK::State& s) const {
    const Model& m = *m_model;
    // Carry the axial load on si alone (the other unknowns held), so Newton
    // starts in contact.
    const SimTK::MobilizedBody& si = m.axes[static_cast<int>(AmtiAxis::Si)];
    const auto it = std::find(m.unknowns.begin(), m.unknowns.end(), AmtiAxis::Si);
    if (it == m.unknowns.end()) return;
    const double z0 = si.getOneQ(s, 0);
    const auto excess = [&](double z) {
        si.setOneQ(s, 0, z);
        return calcResiduals(s)[it - m.unknowns.begin()];
    };
    RootOptions options;
    options.absTolerance = 1e-9;
    try {
        si.setOneQ(s, 0, findRoot(excess, z0 - 2e-3, z0 + 4e-3, "AmtiStation (si alone)", options));
    } catch (const std::runtime_error& e) {
        std::ostringstream msg;
        msg << "AmtiStation: at t = " << s.getTime() << " s the femoral and insert surfaces carry the axial load "
            << "nowhere within -2..+4 mm along si (" << e.what() << "). Check implant.femoral_pose and "
            << "implant.insert_pose (the surfaces should touch in the zero pose) and that the meshes cover the motion";
        throw std::runtime_error(msg.str());
    }
}

SimTK::State AmtiStation::findStaticPose() {
    const Model& m = *m_model;
    SimTK::State s = m.system.getDefaultState();
    m.system.realize(s, SimTK::Stage::Time);
    m.system.prescribe(s);
    seatOnSi(s);
    if (!solveEquilibrium(s, false)) throwNoEquilibrium(s);
    m.system.realize(s, SimTK::Stage::Velocity);
    return s;
}

void AmtiStation::advanceQuasiStatic(SimTK::State& s, double t, int depth) const {
    const Model& m = *m_model;
    const SimTK::State before = s;
    s.updTime() = t;
    m.system.realize(s, SimTK::Stage::Time);
    m.system.prescribe(s);
    if (solveEquilibrium(s, true)) return;
    // Too far for a local solve: halve the time step (the branch moved fast).
    if (depth >= 8) throwNoEquilibrium(s);
    s = before;
    advanceQuasiStatic(s, 0.5 * (before.getTime() + t), depth + 1);
    advanceQuasiStatic(s, t, depth + 1);
}

std::vector<SimTK::State> AmtiStation::simulateCycle(const SimTK::State& start, int numFrames) {
    const Model& m = *m_model;
    const double T = getCycleDuration();
    std::vector<SimTK::State> frames;
    frames.reserve(numFrames);
    if (!m_spec.dynamic) {
        SimTK::State s = start;
        for (int i = 0; i < numFrames; ++i) {
            if (i > 0) advanceQuasiStatic(s, start.getTime() + i * T / numFrames, 0);
            m.system.realize(s, SimTK::Stage::Velocity);
            frames.push_back(s);
            m.system.realize(frames.back(), SimTK::Stage::Velocity);  // a copied State must be re-realized
        }
        return frames;
    }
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
