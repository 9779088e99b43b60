// The quasi-static solver's fallbacks (docs/solver.md, "Fallbacks"): the
// axis-by-axis relaxation and seat, damped pseudo-dynamics, the balance to
// one element's force, and the error that names why there is no equilibrium.
#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "numerics/root_finding.h"
#include "machine/equilibrium_step.h"
#include "machine/equilibrium_support.h"
#include "machine/pseudo_transient.h"

namespace kneewear {
namespace {

// The 1-D balance search of one axis (balanceAxis): an axis within this
// share of its residual scale is balanced already; the bracket starts this
// far (m or rad) along the force and doubles; the root is found to this
// tolerance (m or rad) in at most this many iterations.
constexpr double kBalancedShare = 1e-5;
constexpr double kFirstStepLinear = 1e-5, kFirstStepRotational = 2e-4;
constexpr double kRootToleranceLinear = 1e-9, kRootToleranceRotational = 1e-8;
constexpr int kRootIterations = 40;

}  // namespace

bool QuasiStaticEquilibrium::balanceAxis(SimTK::State& s, int k, const std::vector<double>& scale, double below,
                                         double above) const {
    const EquilibriumAxis& a = m_unknowns[k];
    const double q0 = a.mobod.getOneQ(s, 0);
    const auto residual = [&](double q) {
        a.mobod.setOneQ(s, 0, q);
        return calcResiduals(s)[k];
    };
    const double r0 = residual(q0);
    if (std::abs(r0) < kBalancedShare * scale[k]) return false;
    RootOptions options;
    options.maxIterations = kRootIterations;
    options.absTolerance = a.rotational ? kRootToleranceRotational : kRootToleranceLinear;
    // Along the generalized force (downhill), doubling to the reach that
    // way, to the first change of sign.
    const double direction = r0 > 0 ? 1 : -1, reach = r0 > 0 ? above : below;
    double last = q0;
    for (double step = a.rotational ? kFirstStepRotational : kFirstStepLinear; step <= reach; step *= 2) {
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
    for (int sweep = 0; sweep < maxSweeps && calcMerit(calcResiduals(s), scale) > m_settings.solver.convergedMerit;
         ++sweep) {
        bool moved = false;
        for (int k = 0; k < static_cast<int>(m_unknowns.size()); ++k) {
            const double reach = m_unknowns[k].rotational ? m_settings.solver.relaxReachRotational
                                                          : m_settings.solver.relaxReachLinear;
            moved = balanceAxis(s, k, scale, reach, reach) || moved;
        }
        if (!moved) break;
    }
}

void QuasiStaticEquilibrium::throwNoEquilibrium(const SimTK::State& s, Workspace& ws) const {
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
        const SimTK::Matrix K = calcStiffness(s, ws);
        const std::vector<double> length = getStepScales();
        Eigen::MatrixXd Ks(n, n);
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) {
                const double li = length[i], lj = length[j];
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
    options.absTolerance = kRootToleranceLinear;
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

void QuasiStaticEquilibrium::relaxPseudoTransient(SimTK::State& s, const Bounds& bounds, Workspace& ws) const {
    const SolverSettings& c = m_settings.solver;
    const int n = static_cast<int>(m_unknowns.size());
    const std::vector<double> scale = calcResidualScales(s), cap = getStepCaps();
    std::vector<double> q(n);
    for (int a = 0; a < n; ++a) q[a] = m_unknowns[a].mobod.getOneQ(s, 0);
    const Eigen::VectorXd length = toEigen(getStepScales());
    Eigen::VectorXd rhs;
    std::vector<double> r = calcResiduals(s);
    double damping = 1;  // 1 / the pseudo-time step, in units of the largest |A_aa|
    for (int iter = 0; iter < c.pseudoTransientSteps && calcMerit(r, scale) >= c.convergedMerit; ++iter) {
        Eigen::MatrixXd A;
        calcScaledSystem(toEigen(calcStiffness(s, ws)), r, scale, length, A, rhs);
        const std::optional<Eigen::VectorXd> step = calcPseudoTransientStep(A, rhs, damping);
        if (!step) return;  // nothing holds any axis (the contact lost): no step to take
        const Eigen::VectorXd dx = length.cwiseProduct(*step);
        const double limit = calcStepLimit(dx, cap);
        for (int a = 0; a < n; ++a) q[a] = std::clamp(q[a] + limit * dx[a], bounds.lo[a], bounds.hi[a]);
        setUnknownQ(m_unknowns, q, s);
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

}  // namespace kneewear
