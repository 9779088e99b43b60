#include "machine/quasi_static_equilibrium.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Dense>

#include "machine/equilibrium_line_search.h"
#include "machine/equilibrium_step.h"
#include "machine/equilibrium_support.h"

namespace kneewear {

QuasiStaticEquilibrium::QuasiStaticEquilibrium(const SimTK::MultibodySystem& system,
                                               const ElasticFoundationContact& contact,
                                               std::vector<EquilibriumAxis> unknowns,
                                               EquilibriumSettings settings)
    : m_system(system), m_contact(contact), m_unknowns(std::move(unknowns)), m_settings(std::move(settings)) {
    const SimTK::State& s = m_system.getDefaultState();
    for (const EquilibriumAxis& a : m_unknowns) {
        if (a.mobod.getNumQ(s) != 1 || a.mobod.getNumU(s) != 1)
            throw std::invalid_argument("QuasiStaticEquilibrium: axis '" + a.name + "' has " +
                                        std::to_string(a.mobod.getNumQ(s)) + " q; expected a 1-dof mobilizer");
        if (!(a.maxSpeed > 0))
            throw std::invalid_argument("QuasiStaticEquilibrium: axis '" + a.name + "' maxSpeed " +
                                        std::to_string(a.maxSpeed) + " (m/s or rad/s); expected > 0");
    }
    if (m_settings.seatAxis < -1 || m_settings.seatAxis >= static_cast<int>(m_unknowns.size()))
        throw std::invalid_argument("QuasiStaticEquilibrium: seatAxis " + std::to_string(m_settings.seatAxis) +
                                    "; expected -1 or an index below " + std::to_string(m_unknowns.size()));
    if (!(m_settings.momentArm > 0))
        throw std::invalid_argument("QuasiStaticEquilibrium: momentArm " + std::to_string(m_settings.momentArm) +
                                    " m; expected > 0");
}

std::vector<double> QuasiStaticEquilibrium::calcResiduals(const SimTK::State& s) const {
    m_system.realize(s, SimTK::Stage::Dynamics);
    SimTK::Vector g;
    m_system.getMatterSubsystem().multiplyBySystemJacobianTranspose(
        s, m_system.getRigidBodyForces(s, SimTK::Stage::Dynamics), g);
    g += m_system.getMobilityForces(s, SimTK::Stage::Dynamics);
    std::vector<double> r;
    r.reserve(m_unknowns.size());
    for (const EquilibriumAxis& a : m_unknowns) r.push_back(g[a.mobod.getFirstUIndex(s)]);
    return r;
}

std::vector<double> QuasiStaticEquilibrium::calcResidualScales(const SimTK::State& s) const {
    const double forceScale =
        std::max(m_settings.solver.minForceScale, m_settings.calcForceScale ? std::abs(m_settings.calcForceScale(s)) : 0.0);
    std::vector<double> scale;
    for (const EquilibriumAxis& a : m_unknowns) scale.push_back(a.rotational ? m_settings.momentArm * forceScale : forceScale);
    return scale;
}

std::vector<double> QuasiStaticEquilibrium::getStepScales() const {
    std::vector<double> length;
    for (const EquilibriumAxis& a : m_unknowns)
        length.push_back(a.rotational ? m_settings.solver.stepScaleRotational : m_settings.solver.stepScaleLinear);
    return length;
}

std::vector<double> QuasiStaticEquilibrium::getStepCaps() const {
    std::vector<double> cap;
    for (const EquilibriumAxis& a : m_unknowns)
        cap.push_back(a.rotational ? m_settings.solver.stepCapRotational : m_settings.solver.stepCapLinear);
    return cap;
}

double QuasiStaticEquilibrium::calcEnergy(const SimTK::State& s) const {
    m_system.realize(s, SimTK::Stage::Dynamics);
    double e = m_system.calcPotentialEnergy(s);
    for (const EquilibriumAxis& a : m_unknowns)
        if (a.calcAppliedLoad) e -= a.calcAppliedLoad(s) * a.mobod.getOneQ(s, 0);
    return e;
}

std::vector<double> QuasiStaticEquilibrium::calcFrozenContactResiduals(SimTK::State& f,
                                                                       const SimTK::SpatialVec& W_B) const {
    m_system.realize(f, SimTK::Stage::Dynamics);
    const SimTK::MobilizedBody& A = m_contact.getRigidBody();
    const SimTK::MobilizedBody& B = m_contact.getLayerBody();
    SimTK::Vector_<SimTK::SpatialVec> bodyForces = m_system.getRigidBodyForces(f, SimTK::Stage::Dynamics);
    const SimTK::Vec3 F = B.getBodyRotation(f) * W_B[1], M_Bo = B.getBodyRotation(f) * W_B[0];
    bodyForces[B.getMobilizedBodyIndex()] += SimTK::SpatialVec(M_Bo, F);
    bodyForces[A.getMobilizedBodyIndex()] -=
        SimTK::SpatialVec(M_Bo + SimTK::cross(B.getBodyOriginLocation(f) - A.getBodyOriginLocation(f), F), F);
    SimTK::Vector g;
    m_system.getMatterSubsystem().multiplyBySystemJacobianTranspose(f, bodyForces, g);
    g += m_system.getMobilityForces(f, SimTK::Stage::Dynamics);
    std::vector<double> r;
    for (const EquilibriumAxis& a : m_unknowns) r.push_back(g[a.mobod.getFirstUIndex(f)]);
    return r;
}

std::vector<SimTK::Vec6> QuasiStaticEquilibrium::calcRelativeMotions(const SimTK::State& s) const {
    const SimTK::MobilizedBody& A = m_contact.getRigidBody();
    const SimTK::MobilizedBody& B = m_contact.getLayerBody();
    // [w_A - w_B; (v_A - w_A x p_GA) - (v_B - w_B x p_GB)]
    std::vector<SimTK::Vec6> xi;
    for (const EquilibriumAxis& a : m_unknowns) {
        SimTK::Vector u(s.getNU(), 0.0);
        u[a.mobod.getFirstUIndex(s)] = 1;
        SimTK::Vector_<SimTK::SpatialVec> V;
        m_system.getMatterSubsystem().multiplyBySystemJacobian(s, u, V);
        const SimTK::SpatialVec& V_A = V[A.getMobilizedBodyIndex()];
        const SimTK::SpatialVec& V_B = V[B.getMobilizedBodyIndex()];
        const SimTK::Vec3 w = V_A[0] - V_B[0];
        const SimTK::Vec3 v = V_A[1] - SimTK::cross(V_A[0], A.getBodyOriginLocation(s)) - V_B[1] +
                              SimTK::cross(V_B[0], B.getBodyOriginLocation(s));
        xi.emplace_back(w[0], w[1], w[2], v[0], v[1], v[2]);
    }
    return xi;
}

SimTK::SpatialVec QuasiStaticEquilibrium::calcContactWrenchOnBInB(const SimTK::State& s) const {
    const ContactReport& report = m_contact.getContactReport(s);
    const SimTK::MobilizedBody& B = m_contact.getLayerBody();
    const SimTK::Rotation& R_GB = B.getBodyRotation(s);
    const SimTK::Vec3& F_G = report.total.forceOnLayerInG;
    return {~R_GB * (report.total.momentOnLayerInG - SimTK::cross(B.getBodyOriginLocation(s), F_G)), ~R_GB * F_G};
}

SimTK::State& QuasiStaticEquilibrium::updFrozenState(const SimTK::State& s, Workspace& ws) const {
    if (!ws.hasFrozen) {
        ws.frozen = s;
        m_contact.disable(ws.frozen);
        ws.hasFrozen = true;
    }
    SimTK::State& f = ws.frozen;
    f.updTime() = s.getTime();
    f.updQ() = s.getQ();
    f.updU() = s.getU();
    return f;
}

SimTK::Matrix QuasiStaticEquilibrium::calcStiffness(const SimTK::State& s) const {
    Workspace ws;
    return calcStiffness(s, ws);
}

SimTK::Matrix QuasiStaticEquilibrium::calcStiffness(const SimTK::State& s, Workspace& ws) const {
    const int n = static_cast<int>(m_unknowns.size());
    m_system.realize(s, SimTK::Stage::Dynamics);
    const SimTK::Mat66 K_G = calcContactStiffnessInG(m_contact.getContactReport(s));
    const std::vector<SimTK::Vec6> xi = calcRelativeMotions(s);
    // The contact's wrench on B, frozen below.
    const SimTK::SpatialVec W_B = calcContactWrenchOnBInB(s);
    SimTK::State& f = updFrozenState(s, ws);

    SimTK::Matrix K(n, n);
    for (int j = 0; j < n; ++j) {
        // Smooth in q (trigonometry and springs): central differences to ~1e-10.
        const EquilibriumAxis& a = m_unknowns[j];
        const double q = a.mobod.getOneQ(s, 0);
        const double h = a.rotational ? m_settings.solver.stiffnessStepRotational : m_settings.solver.stiffnessStepLinear;
        a.mobod.setOneQ(f, 0, q + h);
        const std::vector<double> plus = calcFrozenContactResiduals(f, W_B);
        a.mobod.setOneQ(f, 0, q - h);
        const std::vector<double> minus = calcFrozenContactResiduals(f, W_B);
        a.mobod.setOneQ(f, 0, q);
        const SimTK::Vec6 dW = K_G * xi[j];
        // r_k = -W . Xi_k for the contact, so its part of dr_k/dq_j is -Xi_k . K_G Xi_j.
        for (int k = 0; k < n; ++k) K(k, j) = ~xi[k] * dW - (plus[k] - minus[k]) / (2 * h);
    }
    return K;
}

std::vector<double> QuasiStaticEquilibrium::calcTangentPrediction(const SimTK::State& e, double t) const {
    Workspace ws;
    return calcTangentPrediction(e, t, calcStiffness(e, ws), ws);
}

std::vector<double> QuasiStaticEquilibrium::calcTangentPrediction(const SimTK::State& e, double t,
                                                                  const SimTK::Matrix& K, Workspace& ws) const {
    const int n = static_cast<int>(m_unknowns.size());
    const SimTK::Mat66 K_G = calcContactStiffnessInG(m_contact.getContactReport(e));
    const std::vector<SimTK::Vec6> xi = calcRelativeMotions(e);
    const SimTK::SpatialVec W_B = calcContactWrenchOnBInB(e);
    const SimTK::MobilizedBody& A = m_contact.getRigidBody();
    const SimTK::MobilizedBody& B = m_contact.getLayerBody();
    SimTK::State& f = updFrozenState(e, ws);
    const std::vector<double> before = calcFrozenContactResiduals(f, W_B);
    f.updTime() = t;
    m_system.realize(f, SimTK::Stage::Time);
    m_system.prescribe(f);
    const std::vector<double> after = calcFrozenContactResiduals(f, W_B);
    // A body's small displacement from e to f as a twist about G's origin:
    // [theta; d - theta x p], theta its rotation vector, d its origin's move.
    const auto twist = [&](const SimTK::MobilizedBody& b) {
        const SimTK::Vec4 aa = (b.getBodyRotation(f) * ~b.getBodyRotation(e)).convertRotationToAngleAxis();
        const SimTK::Vec3 theta = aa[0] * SimTK::Vec3(aa[1], aa[2], aa[3]);
        const SimTK::Vec3 d = b.getBodyOriginLocation(f) - b.getBodyOriginLocation(e);
        const SimTK::Vec3 v = d - SimTK::cross(theta, b.getBodyOriginLocation(e));
        return SimTK::Vec6(theta[0], theta[1], theta[2], v[0], v[1], v[2]);
    };
    const SimTK::Vec6 dW = K_G * (twist(A) - twist(B));
    const std::vector<double> scale = calcResidualScales(e);
    std::vector<double> dr(n);
    for (int k = 0; k < n; ++k) dr[k] = after[k] - before[k] - ~xi[k] * dW;
    const Eigen::VectorXd length = toEigen(getStepScales());
    Eigen::MatrixXd Ascaled;
    Eigen::VectorXd rhs;
    calcScaledSystem(toEigen(K), dr, scale, length, Ascaled, rhs);
    const Eigen::VectorXd dq = solveLeastNorm(Ascaled, rhs, length, m_settings.solver.leastNormThreshold);
    std::vector<double> q(n);
    for (int k = 0; k < n; ++k) q[k] = m_unknowns[k].mobod.getOneQ(e, 0) + (dq.allFinite() ? dq[k] : 0.0);
    return q;
}

QuasiStaticEquilibrium::Bounds QuasiStaticEquilibrium::calcFrameBounds(const SimTK::State& last,
                                                                       double frameStep) const {
    Bounds b;
    for (const EquilibriumAxis& a : m_unknowns) {
        const double q = a.mobod.getOneQ(last, 0), region = a.maxSpeed * frameStep;
        b.lo.push_back(q - region);
        b.hi.push_back(q + region);
    }
    return b;
}

QuasiStaticEquilibrium::Outcome QuasiStaticEquilibrium::solve(SimTK::State& s, const Bounds& bounds,
                                                              Workspace& ws) const {
    const int n = static_cast<int>(m_unknowns.size());
    if (n == 0) return Outcome::Converged;
    const SolverSettings& c = m_settings.solver;
    const std::vector<double> scale = calcResidualScales(s);
    NewtonIterate it;
    for (const EquilibriumAxis& a : m_unknowns) it.q.push_back(a.mobod.getOneQ(s, 0));
    it.r = calcResiduals(s);
    it.energy = calcEnergy(s);
    it.mu = c.minDamping;
    const auto isHeld = [&] {
        return isHeldAtBound(it.q, it.r, bounds.lo, bounds.hi, scale, c.convergedMerit, c.stalledMerit);
    };
    int held = 0;  // consecutive iterations that started held
    for (int iter = 0; iter < c.maxIterations; ++iter) {
        if (calcMerit(it.r, scale) < c.convergedMerit) return Outcome::Converged;
        held = isHeld() ? held + 1 : 0;
        if (held >= c.heldIterations) {
            setUnknownQ(m_unknowns, it.q, s);
            return Outcome::Pinned;
        }
        // K at it.q (s holds it here), fresh at every iteration; kept for the
        // next frame's tangent.
        ws.stiffness = calcStiffness(s, ws);
        ws.stiffnessTime = s.getTime();
        if (!iterate(s, bounds, scale, ws.stiffness, it)) break;
    }
    setUnknownQ(m_unknowns, it.q, s);
    if (isHeld()) return Outcome::Pinned;  // no step lowers the residual but one beyond the bound
    // Stalled: no step lowers the residual. The discretised contact's
    // residual has kinks (elements entering contact, rays crossing rigid
    // edges: many at once on flat-on-flat condyles) and its least value near
    // them need not be 0; within stalledMerit that is an equilibrium for the wear.
    return calcMerit(calcResiduals(s), scale) < c.stalledMerit ? Outcome::Converged : Outcome::Stalled;
}

bool QuasiStaticEquilibrium::iterate(SimTK::State& s, const Bounds& bounds, const std::vector<double>& scale,
                                     const SimTK::Matrix& K, NewtonIterate& it) const {
    const SolverSettings& c = m_settings.solver;
    const int n = static_cast<int>(m_unknowns.size());
    const std::vector<double> stepScale = getStepScales(), cap = getStepCaps();
    const Eigen::VectorXd length = toEigen(stepScale);
    const Eigen::MatrixXd K_eigen = toEigen(K);
    const auto mustLowerEnergy = [&] { return it.energyDecides && calcMerit(it.r, scale) > c.energyMerit; };
    const auto evaluate = [&](const std::vector<double>& q) {
        setUnknownQ(m_unknowns, q, s);
        LineSearchPoint p{q, {}, calcEnergy(s)};
        p.r = calcResiduals(s);
        return p;
    };
    const auto growDamping = [&] { it.mu = std::max(c.dampingGrowth * it.mu, c.dampingRestart); };
    bool blocked = false;
    for (int tries = 0; tries < c.maxDampedSystems && !blocked; ++tries) {
        Eigen::MatrixXd A;
        Eigen::VectorXd rhs;
        calcScaledSystem(K_eigen, it.r, scale, length, A, rhs);
        LineSearchStep step;
        step.neutral = addDamping(A, it.mu, c.dampingFloor);
        const Eigen::VectorXd dx = solveLeastNorm(A, rhs, length, c.leastNormThreshold);
        if (!dx.allFinite() || dx.norm() == 0) {
            it.mu *= c.dampingGrowth;
            continue;
        }
        // Far out: a step along which V rises (dV = -r . dx to first order; K
        // indefinite there, a femur rocking onto one condyle) fails at every
        // trial. A stiffer damping turns it downhill (at large mu each axis
        // steps along its own residual), without an evaluation.
        if (mustLowerEnergy()) {
            double slope = 0;  // -dV/dlimit at q (J)
            for (int a = 0; a < n; ++a) slope += it.r[a] * dx[a];
            if (!(slope > 0)) {
                growDamping();
                continue;
            }
        }
        step.dx.assign(dx.data(), dx.data() + n);
        step.limit = calcStepLimit(dx, cap);
        // A neutral axis's long step (to its cap: ML across its play) that
        // cuts the whole step short: scaled down with it, the other axes'
        // Newton steps shrink to a fraction. A stiffer damping shortens the
        // neutral step first (its damping is the floor's), so the damping
        // grows before a step cut below neutralCapFraction is tried.
        for (int a = 0; a < n; ++a)
            step.neutralCapped = step.neutralCapped ||
                                 (step.neutral[a] && std::abs(step.limit * dx[a]) >= cap[a] * (1 - 1e-12));
        if (step.neutralCapped && step.limit < c.neutralCapFraction && it.mu < c.neutralCapMaxDamping) {
            growDamping();
            continue;
        }
        step.lo = bounds.lo;
        step.hi = bounds.hi;
        step.stepScale = stepScale;
        step.scale = scale;
        step.mustLowerEnergy = mustLowerEnergy();
        step.withinStall = calcMerit(it.r, scale) < c.stalledMerit;
        LineSearchResult result = searchLine({it.q, it.r, it.energy}, step, evaluate, c);
        blocked = result.blocked;
        if (result.accepted) {
            it.q = std::move(result.accepted->q);
            it.r = std::move(result.accepted->r);
            it.energy = result.accepted->energy;
            it.mu = std::max(it.mu / c.dampingGrowth, c.minDamping);
            return true;
        }
        // The next iterate is the trial inside the wall, where K sees the
        // wall and Newton returns to its surface (from the flat the model sees
        // neither). At most maxWallProbes a solve, so that it cannot cycle
        // between the walls; only where one axis is neutral.
        if (result.wall && it.wallProbes < c.maxWallProbes) {
            ++it.wallProbes;
            it.q = std::move(result.wall->q);
            it.r = std::move(result.wall->r);
            it.energy = result.wall->energy;
            it.mu = c.minDamping;  // undamped: from inside the wall, K is the wall's
            setUnknownQ(m_unknowns, it.q, s);
            return true;
        }
        // Already as close as a stall accepts: a stiffer damping would only
        // try shorter versions of the same step.
        if (calcMerit(it.r, scale) < c.stalledMerit) break;
        // Far out, no energy descent even at a damping that makes the step
        // mostly one along r: the generalized force is not -grad V here (the
        // ray-cast force off the rigid normal on a steep wall, or a load V
        // does not know). From now on the residual decides.
        if (mustLowerEnergy() && it.mu >= c.energyGiveUpDamping) {
            it.energyDecides = false;
            continue;
        }
        growDamping();
    }
    return false;
}

}  // namespace kneewear
