#include "machine/quasi_static_equilibrium.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <Eigen/Dense>

#include "common/root_finding.h"
#include "machine/pseudo_transient.h"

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
        std::max(10.0, m_settings.calcForceScale ? std::abs(m_settings.calcForceScale(s)) : 0.0);
    std::vector<double> scale;
    for (const EquilibriumAxis& a : m_unknowns) scale.push_back(a.rotational ? m_settings.momentArm * forceScale : forceScale);
    return scale;
}

namespace {

// The motion (m or rad) the solver weighs an axis's steps and stiffness in.
double getStepScale(const EquilibriumAxis& a) { return a.rotational ? 0.02 : 1e-3; }

// The Newton system in those units: A = K L / S and rhs = r / S, with K =
// -dr/dq, L = diag(getStepScale) and S = diag(scale).
void calcScaledSystem(const SimTK::Matrix& K, const std::vector<double>& r, const std::vector<double>& scale,
                      const Eigen::VectorXd& length, Eigen::MatrixXd& A, Eigen::VectorXd& rhs) {
    const int n = static_cast<int>(r.size());
    A.resize(n, n);
    rhs.resize(n);
    for (int a = 0; a < n; ++a) {
        rhs[a] = r[a] / scale[a];
        for (int b = 0; b < n; ++b) A(a, b) = K(a, b) * length[b] / scale[a];
    }
}

// The least-norm solution of A x = rhs (a direction without stiffness gets
// none), back in m or rad: dx = L x.
Eigen::VectorXd solveLeastNorm(const Eigen::MatrixXd& A, const Eigen::VectorXd& rhs, const Eigen::VectorXd& length) {
    Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> solver(A.rows(), A.cols());
    solver.setThreshold(1e-7);
    solver.compute(A);
    return length.cwiseProduct(solver.solve(rhs));
}

// The most an axis may move in one iteration (m or rad).
double getStepCap(const EquilibriumAxis& a) { return a.rotational ? 0.02 : 5e-4; }

// The largest fraction (at most 1) of the step dx that moves no axis by more
// than its cap.
double calcStepLimit(const std::vector<EquilibriumAxis>& axes, const Eigen::VectorXd& dx) {
    double limit = 1;
    for (size_t a = 0; a < axes.size(); ++a)
        limit = std::min(limit, getStepCap(axes[a]) / std::max(std::abs(dx[a]), 1e-300));
    return limit;
}

// sum (r_i / scale_i)^2: converged below 1e-8.
double calcMerit(const std::vector<double>& r, const std::vector<double>& scale) {
    double sum = 0;
    for (size_t i = 0; i < r.size(); ++i) sum += (r[i] / scale[i]) * (r[i] / scale[i]);
    return sum;
}

}  // namespace

double QuasiStaticEquilibrium::calcEnergy(const SimTK::State& s) const {
    m_system.realize(s, SimTK::Stage::Dynamics);
    double e = m_system.calcPotentialEnergy(s);
    for (const EquilibriumAxis& a : m_unknowns)
        if (a.calcAppliedLoad) e -= a.calcAppliedLoad(s) * a.mobod.getOneQ(s, 0);
    return e;
}

std::vector<double> QuasiStaticEquilibrium::calcFrozenContactResiduals(const SimTK::SpatialVec& W_B) const {
    SimTK::State& f = m_frozenState;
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

SimTK::State& QuasiStaticEquilibrium::updFrozenState(const SimTK::State& s) const {
    if (!m_hasFrozenState) {
        m_frozenState = s;
        m_contact.disable(m_frozenState);
        m_hasFrozenState = true;
    }
    SimTK::State& f = m_frozenState;
    f.updTime() = s.getTime();
    f.updQ() = s.getQ();
    f.updU() = s.getU();
    return f;
}

SimTK::Matrix QuasiStaticEquilibrium::calcStiffness(const SimTK::State& s) const {
    const int n = static_cast<int>(m_unknowns.size());
    m_system.realize(s, SimTK::Stage::Dynamics);
    const SimTK::Mat66 K_G = calcContactStiffnessInG(m_contact.getContactReport(s));
    const std::vector<SimTK::Vec6> xi = calcRelativeMotions(s);
    // The contact's wrench on B, frozen below.
    const SimTK::SpatialVec W_B = calcContactWrenchOnBInB(s);
    SimTK::State& f = updFrozenState(s);

    SimTK::Matrix K(n, n);
    for (int j = 0; j < n; ++j) {
        // Smooth in q (trigonometry and springs): central differences to ~1e-10.
        const EquilibriumAxis& a = m_unknowns[j];
        const double q = a.mobod.getOneQ(s, 0), h = a.rotational ? 1e-6 : 1e-7;
        a.mobod.setOneQ(f, 0, q + h);
        const std::vector<double> plus = calcFrozenContactResiduals(W_B);
        a.mobod.setOneQ(f, 0, q - h);
        const std::vector<double> minus = calcFrozenContactResiduals(W_B);
        a.mobod.setOneQ(f, 0, q);
        const SimTK::Vec6 dW = K_G * xi[j];
        // r_k = -W . Xi_k for the contact, so its part of dr_k/dq_j is -Xi_k . K_G Xi_j.
        for (int k = 0; k < n; ++k) K(k, j) = ~xi[k] * dW - (plus[k] - minus[k]) / (2 * h);
    }
    return K;
}

std::vector<double> QuasiStaticEquilibrium::calcTangentPrediction(const SimTK::State& e, double t) const {
    return calcTangentPrediction(e, t, calcStiffness(e));
}

std::vector<double> QuasiStaticEquilibrium::calcTangentPrediction(const SimTK::State& e, double t,
                                                                  const SimTK::Matrix& K) const {
    const int n = static_cast<int>(m_unknowns.size());
    const SimTK::Mat66 K_G = calcContactStiffnessInG(m_contact.getContactReport(e));
    const std::vector<SimTK::Vec6> xi = calcRelativeMotions(e);
    const SimTK::SpatialVec W_B = calcContactWrenchOnBInB(e);
    const SimTK::MobilizedBody& A = m_contact.getRigidBody();
    const SimTK::MobilizedBody& B = m_contact.getLayerBody();
    SimTK::State& f = updFrozenState(e);
    const std::vector<double> before = calcFrozenContactResiduals(W_B);
    f.updTime() = t;
    m_system.realize(f, SimTK::Stage::Time);
    m_system.prescribe(f);
    const std::vector<double> after = calcFrozenContactResiduals(W_B);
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
    Eigen::VectorXd length(n);
    for (int k = 0; k < n; ++k) {
        dr[k] = after[k] - before[k] - ~xi[k] * dW;
        length[k] = getStepScale(m_unknowns[k]);
    }
    Eigen::MatrixXd Ascaled;
    Eigen::VectorXd rhs;
    calcScaledSystem(K, dr, scale, length, Ascaled, rhs);
    const Eigen::VectorXd dq = solveLeastNorm(Ascaled, rhs, length);
    std::vector<double> q(n);
    for (int k = 0; k < n; ++k) q[k] = m_unknowns[k].mobod.getOneQ(e, 0) + (dq.allFinite() ? dq[k] : 0.0);
    return q;
}

bool QuasiStaticEquilibrium::balanceAxis(SimTK::State& s, int k, const std::vector<double>& scale, double below,
                                         double above) const {
    const EquilibriumAxis& a = m_unknowns[k];
    const double q0 = a.mobod.getOneQ(s, 0);
    const auto residual = [&](double q) {
        a.mobod.setOneQ(s, 0, q);
        return calcResiduals(s)[k];
    };
    const double r0 = residual(q0);
    if (std::abs(r0) < 1e-5 * scale[k]) return false;
    RootOptions options;
    options.maxIterations = 40;
    options.absTolerance = a.rotational ? 1e-8 : 1e-9;
    // Along the generalized force (downhill), doubling from 10 um or 0.2 mrad
    // to the reach that way, to the first change of sign.
    const double direction = r0 > 0 ? 1 : -1, reach = r0 > 0 ? above : below;
    double last = q0;
    for (double step = a.rotational ? 2e-4 : 1e-5; step <= reach; step *= 2) {
        const double q = q0 + direction * step;
        if (residual(q) * r0 <= 0) {
            double root = q;  // the iteration limit on a kink: the bracket's end will do
            try {
                root = findRoot(residual, std::min(last, q), std::max(last, q), a.name, options);
            } catch (const std::runtime_error&) {
            }
            a.mobod.setOneQ(s, 0, root);
            return true;
        }
        last = q;
    }
    a.mobod.setOneQ(s, 0, q0);  // no sign change: a neutral or runaway axis stays
    return false;
}

void QuasiStaticEquilibrium::relax(SimTK::State& s, int maxSweeps) const {
    const std::vector<double> scale = calcResidualScales(s);
    for (int sweep = 0; sweep < maxSweeps && calcMerit(calcResiduals(s), scale) > 1e-8; ++sweep) {
        bool moved = false;
        for (int k = 0; k < static_cast<int>(m_unknowns.size()); ++k) {
            const double reach = m_unknowns[k].rotational ? 0.05 : 2e-3;
            moved = balanceAxis(s, k, scale, reach, reach) || moved;
        }
        if (!moved) break;
    }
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

QuasiStaticEquilibrium::Outcome QuasiStaticEquilibrium::solve(SimTK::State& s, const Bounds& bounds) const {
    if (m_settings.jacobian == EquilibriumJacobian::Exact) return solve(s, bounds, false);
    // Reusing the Jacobian is about twice as fast; where it fails (it can
    // wander off on a worn surface), the fresh-Jacobian solve decides.
    // Only the unknowns' q change in a solve: restoring them restores the start.
    std::vector<double> q0;
    for (const EquilibriumAxis& a : m_unknowns) q0.push_back(a.mobod.getOneQ(s, 0));
    const Outcome reused = solve(s, bounds, true);
    if (reused != Outcome::Stalled) return reused;
    m_jacobian.clear();
    for (size_t i = 0; i < q0.size(); ++i) m_unknowns[i].mobod.setOneQ(s, 0, q0[i]);
    return solve(s, bounds, false);
}

QuasiStaticEquilibrium::Outcome QuasiStaticEquilibrium::solve(SimTK::State& s, const Bounds& bounds,
                                                              bool reuseJacobian) const {
    const int n = static_cast<int>(m_unknowns.size());
    if (n == 0) return Outcome::Converged;
    const std::vector<double> scale = calcResidualScales(s);
    const std::vector<double>&lo = bounds.lo, &hi = bounds.hi;
    std::vector<double> q(n), step(n);
    for (int i = 0; i < n; ++i) {
        const EquilibriumAxis& a = m_unknowns[i];
        step[i] = a.rotational ? 1e-5 : 1e-6;
        q[i] = a.mobod.getOneQ(s, 0);
    }
    auto setQ = [&](const std::vector<double>& x) {
        for (int i = 0; i < n; ++i) m_unknowns[i].mobod.setOneQ(s, 0, x[i]);
    };
    auto merit = [&](const std::vector<double>& r) { return calcMerit(r, scale); };
    auto energy = [&] { return calcEnergy(s); };
    // Stalled below this, a solve has found its equilibrium (see the end).
    const bool exact = m_settings.jacobian == EquilibriumJacobian::Exact;
    const double stalled = exact ? 1e-6 : 1e-8;
    std::vector<double> r = calcResiduals(s);
    double e = energy();
    double mu = 1e-6;
    bool energyDecides = true;  // far out (merit above 1e-2), a step must lower V
    const auto mustLowerEnergy = [&] { return energyDecides && merit(r) > 1e-2; };
    // An axis at its bound whose own residual (unconverged) pushes it out:
    // r_a > 0 pushes q_a up (K = -dr/dq), so at hi the equilibrium is beyond.
    // (Exact only: the round-1 solver had no such test.)
    const auto isHeld = [&] {
        if (!exact || merit(r) < stalled) return false;
        for (int a = 0; a < n; ++a)
            if ((q[a] >= hi[a] ? r[a] > 0 : q[a] <= lo[a] && r[a] < 0) && (r[a] / scale[a]) * (r[a] / scale[a]) > 1e-8)
                return true;
        return false;
    };
    int held = 0;  // consecutive iterations that started held
    int wallProbes = 0;  // iterates taken inside a wall (see below), at most two a solve
    for (int iter = 0; iter < 60; ++iter) {
        if (merit(r) < 1e-8) return Outcome::Converged;
        held = isHeld() ? held + 1 : 0;
        if (held >= 3) {
            setQ(q);
            return Outcome::Pinned;
        }
        // Exact: -K at q (s holds q here), fresh at every iteration and final.
        // Differences: the Jacobian of the last accepted step, Broyden-updated,
        // until a step fails with it; then forward differences, then central
        // ones (the soft AP-IE mode of a force-controlled station makes the
        // Newton step sensitive to the forward differences' O(h) error).
        SimTK::Matrix& J = m_jacobian;
        auto calcJacobian = [&](bool central) {
            if (exact) {
                J = calcStiffness(s);
                J *= -1;
                m_jacobianTime = s.getTime();
                return;
            }
            J.resize(n, n);
            for (int k = 0; k < n; ++k) {
                std::vector<double> qk = q;
                qk[k] += step[k];
                setQ(qk);
                const std::vector<double> rPlus = calcResiduals(s);
                std::vector<double> rMinus = r;
                if (central) {
                    qk[k] = q[k] - step[k];
                    setQ(qk);
                    rMinus = calcResiduals(s);
                }
                for (int i = 0; i < n; ++i) J(i, k) = (rPlus[i] - rMinus[i]) / (central ? 2 * step[k] : step[k]);
            }
        };
        bool fresh = false, central = exact;
        if (J.nrow() != n || !reuseJacobian || exact) {
            calcJacobian(false);
            fresh = true;
        }
        bool improved = false, blocked = false;
        for (int tries = 0; tries < 10 && !improved && !blocked; ++tries) {
            // (K + mu diag) dx = r in units of the residual scales and of 1 mm
            // or 0.02 rad, solved for the least-norm dx: a direction without
            // stiffness (a neutral axis: flat-on-flat ML inside its play)
            // gets no step instead of an unbounded one that would scale
            // every other axis's step down to nothing.
            Eigen::MatrixXd A;
            Eigen::VectorXd rhs, length(n);
            for (int a = 0; a < n; ++a) length[a] = getStepScale(m_unknowns[a]);
            calcScaledSystem(-J, r, scale, length, A, rhs);
            // Damping mu |A_aa|, but (exact) at least mu 1e-2 max |A_bb|: an
            // axis with about no stiffness (ML in its play on flat condyles)
            // is damped too, instead of taking the whole step at every mu.
            // (The differences solver keeps round 1's damping.)
            const double floor = exact ? 1e-2 * A.diagonal().cwiseAbs().maxCoeff() : 0.0;
            std::vector<bool> neutral(n);
            int numNeutral = 0;
            for (int a = 0; a < n; ++a) {
                neutral[a] = std::abs(A(a, a)) < floor;
                numNeutral += neutral[a];
                A(a, a) += mu * std::max(std::abs(A(a, a)), floor);
            }
            const Eigen::VectorXd dx = solveLeastNorm(A, rhs, length);
            if (!dx.allFinite() || dx.norm() == 0) {
                mu *= 10;
                continue;
            }
            // Far out, where a step must lower V: a step along which V rises
            // (dV = -r . dx to first order; K indefinite there, a femur
            // rocking onto one condyle) fails at every halving, four
            // evaluations each. A stiffer damping turns it downhill (at large
            // mu each axis steps along its own residual), without one.
            if (exact && mustLowerEnergy()) {
                double slope = 0;  // -dV/dlimit at q (J)
                for (int a = 0; a < n; ++a) slope += r[a] * dx[a];
                if (!(slope > 0)) {
                    mu = std::max(10 * mu, 1e-3);
                    continue;
                }
            }
            // At most 0.5 mm or 0.02 rad per axis and iteration, inside the
            // trust region; then halved up to three times (the Newton model
            // can hold for a fraction of the step only, near contact kinks).
            double limit = calcStepLimit(m_unknowns, dx);
            // Whether a neutral axis's long step (to its cap: ML across its
            // play, on a residual of 1e-4 to 1e-3 of the force scale) is what
            // shortens the step. Scaled down with it, the other axes' Newton
            // steps shrink to a fraction (1-50 %), and if the step fails the
            // halvings shorten every axis's alike, though it is the neutral
            // one that fails (into a wall, or where the flat's kinks reverse
            // its residual). A stiffer damping shortens the neutral step first
            // (its damping is the floor's) and leaves the others' about whole.
            // So the damping grows, with no evaluation, before a step cut to
            // under half is tried (up to 1e-2), and at once after such a
            // full step failed. Flat-on-flat: 10-16 % fewer evaluations a
            // simulation on both stations; the default -2 to +3 %.
            bool neutralCapped = false;
            for (int a = 0; a < n; ++a)
                neutralCapped = neutralCapped ||
                                (neutral[a] && std::abs(limit * dx[a]) >= getStepCap(m_unknowns[a]) * (1 - 1e-12));
            if (exact && neutralCapped && limit < 0.5 && mu < 1e-2) {
                mu = std::max(10 * mu, 1e-3);
                continue;
            }
            // The failed trial nearest q where a neutral axis ran into a wall:
            // its residual reversed and grew (ML past its play, into the
            // eminence's side). Empty: none.
            std::vector<double> wall, wallR;
            double wallE = 0;
            double shrink = 0.5;  // the next trial's fraction of this one
            const bool withinStall = exact && merit(r) < stalled;  // r is q's throughout the line search
            for (int halvings = 0; halvings < 4 && !improved; ++halvings, limit *= shrink) {
                std::vector<double> trial(n);
                for (int a = 0; a < n; ++a) trial[a] = std::clamp(q[a] + limit * dx[a], lo[a], hi[a]);
                // Every axis that would move is at its bound: shorter or
                // more damped steps cannot move either. Nor, within the stall
                // tolerance, can a step of a billionth of each axis's scale
                // (Newton's step on ML in its play, whose residual the flat's
                // kinks hold).
                const double negligible = withinStall ? 1e-9 : 0.0;
                blocked = exact;
                for (int a = 0; a < n; ++a)
                    blocked = blocked && std::abs(trial[a] - q[a]) <= negligible * getStepScale(m_unknowns[a]);
                if (blocked) break;
                setQ(trial);
                const double et = energy();
                const std::vector<double> rt = calcResiduals(s);
                if (mustLowerEnergy() ? et < e : merit(rt) < merit(r)) {
                    improved = true;
                    // Broyden: J += (dr - J dq) (D dq)^T / (dq^T D dq), D = diag(1 / step^2).
                    std::vector<double> dq(n), Ddq(n);
                    double dqDdq = 0;
                    for (int a = 0; a < n; ++a) {
                        dq[a] = trial[a] - q[a];
                        Ddq[a] = dq[a] / (step[a] * step[a]);
                        dqDdq += dq[a] * Ddq[a];
                    }
                    if (!exact && dqDdq > 0)
                        for (int i = 0; i < n; ++i) {
                            double residual = rt[i] - r[i];
                            for (int b = 0; b < n; ++b) residual -= J(i, b) * dq[b];
                            for (int b = 0; b < n; ++b) J(i, b) += residual * Ddq[b] / dqDdq;
                        }
                    q = trial;
                    r = rt;
                    e = et;
                    mu = std::max(mu / 10, 1e-6);
                } else {
                    for (int a = 0; a < n; ++a)
                        if (neutral[a] && numNeutral == 1 && rt[a] * r[a] < 0 && std::abs(rt[a]) > std::abs(r[a])) {
                            wall = trial;
                            wallR = rt;
                            wallE = et;
                        }
                    // (A full step into a wall still halves: its nearest trial is the next iterate.)
                    if (exact && neutralCapped && halvings == 0 && wall.empty()) break;
                    // Within the stall tolerance a failed full step ends the solve
                    // (below): its halvings land on the same kinks.
                    if (withinStall && halvings == 0) break;
                    // Far out, the next trial is where V's slope along the step
                    // (-r . dq), interpolated between q and this trial, vanishes,
                    // within [1/4, 1/2] of this one: a step into a stiffening
                    // contact (a flat condyle coming down on its edge, its
                    // residual 10-100x the tangent's prediction) needed three
                    // halvings to come back within reach of the root.
                    // Flat-on-flat: 5-10 % fewer evaluations a simulation
                    // (with the stall rules above); [0.1, 0.5] cost the
                    // J-curve and the low-conformity insert 4 %.
                    if (exact && mustLowerEnergy()) {
                        double slopeAtQ = 0, slopeAtTrial = 0;  // dV/ds, s the trial's fraction (J)
                        for (int a = 0; a < n; ++a) {
                            slopeAtQ -= r[a] * (trial[a] - q[a]);
                            slopeAtTrial -= rt[a] * (trial[a] - q[a]);
                        }
                        shrink = calcSecantStep(slopeAtQ, slopeAtTrial, 0.25, 0.5);
                    }
                }
            }
            if (improved) break;
            // Exact: the next iterate is that trial, inside the wall, where K
            // sees the wall and Newton returns to its surface (from the flat,
            // the model sees neither the wall nor where it begins: halvings
            // land in the flat or past it, and the damping grows; 10460 ->
            // 8627 trial steps on the flat-on-flat AMTI run). At most twice a
            // solve, so that it cannot cycle between the walls. Only where one
            // axis is neutral: with several (AP, IE and ML in their free zones
            // on the ISO station) the trial's place along the others is the
            // damping's guess, no better a start inside one's wall than the
            // flat (flat-on-flat ISO: 9 % slower a simulation).
            if (exact && !wall.empty() && wallProbes < 2) {
                ++wallProbes;
                q = wall;
                r = wallR;
                e = wallE;
                mu = 1e-6;  // undamped: from inside the wall, K is the wall's
                setQ(q);
                improved = true;
                break;
            }
            // Already as close as a stall accepts: a stiffer damping would
            // only try shorter versions of the same step.
            if (merit(r) < stalled) break;
            // Far out, no energy descent even at a damping that makes the
            // step mostly a short one along r: the generalized force is not
            // -grad V here (the ray-cast force off the rigid normal on a
            // steep wall, or a load V does not know). Exact: from now on the
            // residual decides; the energy would only let mu grow unbounded.
            if (exact && mustLowerEnergy() && mu >= 0.1) {
                energyDecides = false;
                continue;
            }
            if (!fresh || !central) {
                calcJacobian(fresh);  // forward differences first, then central
                central = fresh;
                fresh = true;
                continue;
            }
            // Exact: from 1e-3 on, below which the damping changes no step
            // (a failed step at mu = 1e-6 fails at 1e-5 too).
            mu = exact ? std::max(10 * mu, 1e-3) : 10 * mu;
        }
        if (!improved) break;
    }
    setQ(q);
    if (isHeld()) return Outcome::Pinned;  // no step lowers the residual but one beyond the bound
    // Stalled: no step lowers the residual. The discretised contact's
    // residual has kinks (elements entering contact, rays crossing rigid
    // edges: many at once on flat-on-flat condyles) and its least value near
    // them need not be 0; within 1e-3 of the force scale (0.17 N of the
    // 167.6 N swing load) that is an equilibrium for the wear. (The
    // differences solver keeps round 1's criterion.)
    return merit(calcResiduals(s)) < stalled ? Outcome::Converged : Outcome::Stalled;
}

void QuasiStaticEquilibrium::throwNoEquilibrium(const SimTK::State& s) const {
    const std::vector<double> r = calcResiduals(s);
    const std::vector<double> scale = calcResidualScales(s);
    std::ostringstream msg;
    msg << m_settings.owner << ": no quasi-static equilibrium at t = " << s.getTime() << " s; residuals";
    for (size_t i = 0; i < r.size(); ++i) msg << ' ' << m_unknowns[i].name << '=' << r[i];
    const ContactReport& report = m_contact.getContactReport(s);
    msg << " (N or N m), " << report.total.numInContact << " elements in contact carrying "
        << report.total.forceOnLayerInG.norm() << " N";
    if (m_settings.calcForceScale) msg << " against a force scale of " << m_settings.calcForceScale(s) << " N";
    msg << '.';
    // The axis that runs away: the largest share of the softest mode of K's
    // symmetric part, in units of the residual scales and of 1 mm or 0.02 rad.
    const int n = static_cast<int>(m_unknowns.size());
    if (n > 0) {
        const SimTK::Matrix K = calcStiffness(s);
        Eigen::MatrixXd Ks(n, n);
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) {
                const double li = getStepScale(m_unknowns[i]), lj = getStepScale(m_unknowns[j]);
                Ks(i, j) = 0.5 * (K(i, j) * lj / scale[i] + K(j, i) * li / scale[j]);
            }
        const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> modes(Ks);
        const Eigen::VectorXd v = modes.eigenvectors().col(0);
        int axis = 0;
        for (int i = 1; i < n; ++i)
            if (std::abs(v[i]) > std::abs(v[axis])) axis = i;
        const double softest = modes.eigenvalues()[0], stiffest = modes.eigenvalues()[n - 1];
        if (softest <= 1e-3 * std::abs(stiffest))
            msg << " The " << m_unknowns[axis].name << " axis runs away: nothing restores it here (stiffness "
                << (softest < 0 ? "negative" : "about zero") << " along it, " << K(axis, axis)
                << (m_unknowns[axis].rotational ? " N m/rad" : " N/m") << " on the axis alone).";
        else
            msg << " Its softest direction is mostly the " << m_unknowns[axis].name << " axis.";
    }
    // Each region's share of the load: a condyle that carries (almost) nothing has lifted off.
    const std::vector<std::string>& names = m_contact.getParameters().regions.names;
    const double total = report.total.forceOnLayerInG.norm();
    for (size_t j = 0; j < report.regions.size() && names.size() > 1; ++j) {
        const double share = report.regions[j].forceOnLayerInG.norm();
        msg << " The " << names[j] << " region carries " << share << " N";
        msg << (share < 0.05 * total ? " (lifted off)." : ".");
    }
    msg << " The contact may be lost or the free axes unstable at this point of the cycle";
    throw std::runtime_error(msg.str());
}

void QuasiStaticEquilibrium::seat(SimTK::State& s) const {
    if (m_settings.seatAxis < 0) return;
    const EquilibriumAxis& a = m_unknowns[m_settings.seatAxis];
    const double q0 = a.mobod.getOneQ(s, 0);
    const auto residual = [&](double q) {
        a.mobod.setOneQ(s, 0, q);
        return calcResiduals(s)[m_settings.seatAxis];
    };
    RootOptions options;
    options.absTolerance = 1e-9;
    try {
        a.mobod.setOneQ(s, 0, findRoot(residual, q0 - m_settings.seatBelow, q0 + m_settings.seatAbove,
                                       m_settings.owner + " (" + a.name + " alone)", options));
    } catch (const std::runtime_error& e) {
        std::ostringstream msg;
        msg << m_settings.owner << ": at t = " << s.getTime() << " s the surfaces carry the load nowhere within -"
            << m_settings.seatBelow * 1e3 << "..+" << m_settings.seatAbove * 1e3 << " mm along " << a.name << " ("
            << e.what() << "). Check implant.femoral_pose and implant.insert_pose (the surfaces should touch in "
            << "the zero pose: kneewear check reports their gap, and femoral_pose.seat = true places the femur so) "
            << "and that the meshes cover the motion";
        throw std::runtime_error(msg.str());
    }
}

SimTK::State QuasiStaticEquilibrium::findStaticPose() const {
    SimTK::State s = m_system.getDefaultState();
    m_system.realize(s, SimTK::Stage::Time);
    m_system.prescribe(s);
    seat(s);
    // Where Newton stalls on a worn surface's kinks, relax to rest along
    // the generalized forces and let Newton finish from there.
    const Bounds anywhere = calcFrameBounds(s, SimTK::Infinity);
    if (solve(s, anywhere, false) != Outcome::Converged) {
        relax(s, 12);
        if (solve(s, anywhere, false) != Outcome::Converged) throwNoEquilibrium(s);
    }
    m_system.realize(s, SimTK::Stage::Velocity);
    return s;
}

void QuasiStaticEquilibrium::relaxPseudoTransient(SimTK::State& s, const Bounds& bounds) const {
    const int n = static_cast<int>(m_unknowns.size());
    const std::vector<double> scale = calcResidualScales(s);
    std::vector<double> q(n);
    Eigen::VectorXd length(n), rhs;
    for (int a = 0; a < n; ++a) {
        q[a] = m_unknowns[a].mobod.getOneQ(s, 0);
        length[a] = getStepScale(m_unknowns[a]);
    }
    std::vector<double> r = calcResiduals(s);
    double damping = 1;  // 1 / the pseudo-time step, in units of the largest |A_aa|
    for (int iter = 0; iter < 20 && calcMerit(r, scale) >= 1e-8; ++iter) {
        Eigen::MatrixXd A;
        calcScaledSystem(calcStiffness(s), r, scale, length, A, rhs);
        const std::optional<Eigen::VectorXd> step = calcPseudoTransientStep(A, rhs, damping);
        if (!step) return;  // nothing holds any axis (the contact lost): no step to take
        const Eigen::VectorXd dx = length.cwiseProduct(*step);
        const double limit = calcStepLimit(m_unknowns, dx);
        for (int a = 0; a < n; ++a) q[a] = std::clamp(q[a] + limit * dx[a], bounds.lo[a], bounds.hi[a]);
        for (int a = 0; a < n; ++a) m_unknowns[a].mobod.setOneQ(s, 0, q[a]);
        const double before = calcMerit(r, scale);
        r = calcResiduals(s);
        damping = calcNextPseudoTransientDamping(damping, before, calcMerit(r, scale));
    }
}

bool QuasiStaticEquilibrium::isBalancedToOneElement(const SimTK::State& s) const {
    const std::vector<double> r = calcResiduals(s);
    double largest = 0;  // N
    for (const ElementContact& c : m_contact.getContactReport(s).proximity)
        largest = std::max(largest, c.forceOnLayerInG.norm());
    for (size_t a = 0; a < r.size(); ++a)
        if (!(std::abs(r[a]) <= largest * (m_unknowns[a].rotational ? m_settings.momentArm : 1.0))) return false;
    return largest > 0;
}

void QuasiStaticEquilibrium::advance(SimTK::State& s, double t, double frameTime, double frameStep, int depth,
                                     const std::vector<double>* guess, bool guessWasReached) const {
    const SimTK::State before = s;
    Bounds bounds = calcFrameBounds(before, frameStep);
    // The last cycle's pose (shifted) is an equilibrium of this branch one
    // simulation before, however far from the last frame the halvings then
    // took it: the region spans one frame's around it too, so a jump beyond
    // the region (IE snapping across its free zone) is not halved again
    // every simulation. Low conformity, ISO in-vivo-like loads, 5 Mc: 800
    // -> 98 contact evaluations a simulation at 12 frames, 930 -> 283 at 50.
    if (guess && guessWasReached)
        for (size_t k = 0; k < m_unknowns.size(); ++k) {
            const double region = m_unknowns[k].maxSpeed * frameStep;
            bounds.lo[k] = std::min(bounds.lo[k], (*guess)[k] - region);
            bounds.hi[k] = std::max(bounds.hi[k], (*guess)[k] + region);
        }
    const bool exact = m_settings.jacobian == EquilibriumJacobian::Exact;
    s.updTime() = t;
    m_system.realize(s, SimTK::Stage::Time);
    m_system.prescribe(s);
    // A start with nothing in contact (the femur lifted clear between frames
    // far apart: a J-curve's shorter posterior radius coming round at 12
    // frames a cycle) gives Newton no stiffness along the load, so no step:
    // the seat axis first moves alone to its own balance, within the seat
    // range and the frame's trust region.
    const auto solveSeated = [&] {
        const int k = m_settings.seatAxis;
        if (exact && k >= 0) {
            m_system.realize(s, SimTK::Stage::Dynamics);
            if (m_contact.getContactReport(s).total.numInContact == 0) {
                const double q = m_unknowns[k].mobod.getOneQ(s, 0);
                balanceAxis(s, k, calcResidualScales(s), std::min(m_settings.seatBelow, q - bounds.lo[k]),
                            std::min(m_settings.seatAbove, bounds.hi[k] - q));
            }
        }
        return solve(s, bounds);
    };
    Outcome outcome = Outcome::Stalled;
    if (guess) {
        // Start from the prediction; where it stalls, from the last pose.
        for (size_t k = 0; k < m_unknowns.size(); ++k)
            m_unknowns[k].mobod.setOneQ(s, 0, std::clamp((*guess)[k], bounds.lo[k], bounds.hi[k]));
        outcome = solveSeated();
        if (outcome == Outcome::Converged) return;
        if (outcome == Outcome::Stalled) {
            s = before;
            s.updTime() = t;
            m_system.realize(s, SimTK::Stage::Time);
            m_system.prescribe(s);
        }
    }
    if (outcome == Outcome::Stalled) outcome = solveSeated();
    if (outcome == Outcome::Converged) return;
    // Stalled close in (within about 3 % of the force scale): the kinks of a
    // worn or flat surface; move the axes one by one to their own balance and
    // let Newton finish. Stopped far away or held at the trust region's edge:
    // the frame is too far, halve the time step (the deepest level tries the
    // relaxation too). Exact: two sweeps above the deepest level, for Newton
    // to leave the kink from (coupled axes, AP and IE on a force-controlled
    // station, converge slowly axis by axis: 12 sweeps took 700 evaluations),
    // then the halved steps; twelve at the deepest.
    if (depth >= 8 ||
        (outcome == Outcome::Stalled && calcMerit(calcResiduals(s), calcResidualScales(s)) < 1e-3)) {
        relax(s, depth < 8 && exact ? 2 : 12);
        if (solve(s, bounds) == Outcome::Converged) return;
    }
    if (depth >= 8) {
        if (exact) {
            relaxPseudoTransient(s, bounds);
            if (solve(s, bounds) == Outcome::Converged) return;
        }
        // Exact: a sub-step between frames only seeds the next one. Where it
        // is balanced to within one element's force (a worn low-conformity
        // insert near IE's instability: 3 N of 1557 N left, no step lowers
        // it, the largest element carrying 11 N), the mesh resolves no
        // better; the frame itself must converge.
        if (exact && t < frameTime && isBalancedToOneElement(s)) return;
        throwNoEquilibrium(s);
    }
    s = before;
    advance(s, 0.5 * (before.getTime() + t), frameTime, frameStep, depth + 1);
    advance(s, t, frameTime, frameStep, depth + 1);
}

std::vector<SimTK::State> QuasiStaticEquilibrium::simulateCycle(const SimTK::State& start, int numFrames,
                                                                double period, const CyclePoses* last,
                                                                CyclePoses* poses) const {
    if (numFrames < 1 || !(period > 0))
        throw std::invalid_argument("QuasiStaticEquilibrium::simulateCycle: " + std::to_string(numFrames) +
                                    " frames over " + std::to_string(period) + " s; expected >= 1 and > 0 s");
    m_jacobian.clear();  // each cycle starts afresh: a resumed run repeats it exactly
    const double dt = period / numFrames;
    std::vector<SimTK::State> frames;
    frames.reserve(numFrames);
    SimTK::State s = start;
    // Each frame (from the second on) starts from the prediction, per axis,
    // that would have predicted the last frame best: an extrapolation of the
    // frames before of degree 0, 1 or 2 (a smooth axis gets the quadratic,
    // an axis that jumps about in its play, ML on flat condyles, the last
    // value), or the tangent from the last frame (calcTangentPrediction: the
    // change of the motions and loads through the exact stiffness; taken at
    // the second frame, with nothing to test it on, and not made for the
    // first, which starts from the given pose). The tangent: 15 % fewer
    // contact evaluations a simulation with in-vivo-like kinematics on the
    // AMTI station, 1-10 % fewer on most other runs measured, 4 % more on
    // low conformity with ISO in-vivo-like loads. (The differences solver
    // keeps round 1's extrapolations.)
    // Given the cycle before, every frame (the first too) starts from its
    // pose there plus the offset the frame before has from its own: the
    // surface has worn little since, so a neutral axis (ML in its play)
    // lands where it did, which no extrapolation within the cycle foresees.
    // Against the extrapolations and the tangent, 5 Mc runs: 18-24 % fewer
    // contact evaluations a simulation on the default implant, 24-29 % on
    // flat-on-flat (both stations; the first simulation has no cycle
    // before). Taking it per axis only where it would have predicted the
    // last frame better saved less (flat-on-flat AMTI 261 against 252 a
    // simulation).
    const int nu = static_cast<int>(m_unknowns.size());
    const bool fromLast = last && last->numFrames == numFrames && last->numUnknowns == nu &&
                          last->q.size() == static_cast<size_t>((numFrames + 1) * nu);
    const auto lastAt = [&](int i, int k) { return last->q[i * nu + k]; };
    const bool exact = m_settings.jacobian == EquilibriumJacobian::Exact;
    std::vector<double> guess(m_unknowns.size()), tangent, lastTangent;
    frames.push_back(s);
    for (int i = 1; i <= numFrames; ++i) {
        const double t = start.getTime() + i * dt;
        if (fromLast) {
            for (int k = 0; k < nu; ++k)
                guess[k] = lastAt(i, k) + (m_unknowns[k].mobod.getOneQ(frames[i - 1], 0) - lastAt(i - 1, k));
            advance(s, t, t, dt, 0, &guess, true);
            if (i < numFrames) frames.push_back(s);
            continue;
        }
        lastTangent = std::move(tangent);  // made for frame i - 1 (none for the first two)
        // K of the last iteration at this frame's time (within a Newton step
        // of s) where there is one: a fresh one costs 2n kinematic
        // realizations, 4 % of the default prediction's wall time.
        if (exact && i >= 2)
            tangent = m_jacobian.nrow() == static_cast<int>(m_unknowns.size()) && m_jacobianTime == s.getTime()
                          ? calcTangentPrediction(s, t, -m_jacobian)
                          : calcTangentPrediction(s, t);
        for (size_t k = 0; k < m_unknowns.size() && i >= 2; ++k) {
            auto q = [&](int j) { return m_unknowns[k].mobod.getOneQ(frames[i - j], 0); };
            // Extrapolation of degree d to frame i - back from the d + 1 frames before it.
            auto extrapolate = [&](int d, int back) {
                const double q1 = q(back + 1), q2 = d > 0 ? q(back + 2) : 0, q3 = d > 1 ? q(back + 3) : 0;
                return d == 0 ? q1 : d == 1 ? 2 * q1 - q2 : 3 * q1 - 3 * q2 + q3;
            };
            int degree = 1;  // the secant (the differences solver's second frame)
            double best = SimTK::Infinity;
            for (int d = 0; i >= 3 && d <= std::min(2, i - 2); ++d) {
                const double error = std::abs(q(1) - extrapolate(d, 1));
                if (error < best) {
                    best = error;
                    degree = d;
                }
            }
            const bool takeTangent = exact && (i == 2 || std::abs(q(1) - lastTangent[k]) < best);
            guess[k] = takeTangent ? tangent[k] : extrapolate(degree, 0);
        }
        advance(s, t, t, dt, 0, i >= 2 ? &guess : nullptr);
        if (i < numFrames) frames.push_back(s);
    }
    // s is now the pose one period on: q_{-1} = q_{n-1} + (q_0 - q_n) keeps
    // the central difference periodic even if the cycle drifts.
    // The same positions are this cycle's poses, the next one's start.
    const int n = numFrames;
    if (poses) *poses = {n, nu, std::vector<double>((n + 1) * nu)};
    for (int k = 0; k < nu; ++k) {
        const EquilibriumAxis& a = m_unknowns[k];
        std::vector<double> q(n + 1);
        for (int i = 0; i < n; ++i) q[i] = a.mobod.getOneQ(frames[i], 0);
        q[n] = a.mobod.getOneQ(s, 0);
        for (int i = 0; poses && i <= n; ++i) poses->q[i * nu + k] = q[i];
        for (int i = 0; i < n; ++i) {
            const double prev = i > 0 ? q[i - 1] : q[n - 1] + (q[0] - q[n]);
            a.mobod.setOneU(frames[i], 0, (q[i + 1] - prev) / (2 * dt));
        }
    }
    for (SimTK::State& f : frames) m_system.realize(f, SimTK::Stage::Velocity);
    return frames;
}

}  // namespace kneewear
