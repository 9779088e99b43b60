// The quasi-static solver's continuation (docs/solver.md, "Continuation"):
// the static pose, each frame from its prediction, the time step halved
// where a frame is too far, and the frames' velocities.
#include <algorithm>
#include <stdexcept>

#include "machine/equilibrium_step.h"
#include "machine/equilibrium_support.h"

namespace kneewear {

SimTK::State QuasiStaticEquilibrium::findStaticPose() const {
    Workspace ws;
    SimTK::State s = m_system.getDefaultState();
    m_system.realize(s, SimTK::Stage::Time);
    m_system.prescribe(s);
    seat(s);
    // Where Newton stalls on a worn surface's kinks, relax to rest along
    // the generalized forces and let Newton finish from there.
    const Bounds anywhere = calcFrameBounds(s, SimTK::Infinity);
    if (solve(s, anywhere, ws) != Outcome::Converged) {
        relax(s, m_settings.solver.relaxSweepsDeep);
        if (solve(s, anywhere, ws) != Outcome::Converged) throwNoEquilibrium(s, ws);
    }
    m_system.realize(s, SimTK::Stage::Velocity);
    return s;
}

void QuasiStaticEquilibrium::advance(SimTK::State& s, double t, double frameTime, double frameStep, int depth,
                                     Workspace& ws, const std::vector<double>* guess, bool guessWasReached) const {
    const SimTK::State before = s;
    Bounds bounds = calcFrameBounds(before, frameStep);
    // The last cycle's pose (shifted) is an equilibrium of this branch one
    // simulation before, however far from the last frame the halvings then
    // took it: the region spans one frame's around it too, so a jump beyond
    // the region (IE snapping across its free zone) is not halved again
    // every simulation.
    if (guess && guessWasReached)
        for (size_t k = 0; k < m_unknowns.size(); ++k) {
            const double region = m_unknowns[k].maxSpeed * frameStep;
            bounds.lo[k] = std::min(bounds.lo[k], (*guess)[k] - region);
            bounds.hi[k] = std::max(bounds.hi[k], (*guess)[k] + region);
        }
    const auto startAt = [&](double time) {
        s.updTime() = time;
        m_system.realize(s, SimTK::Stage::Time);
        m_system.prescribe(s);
    };
    startAt(t);
    // A start with nothing in contact (the femur lifted clear between frames
    // far apart: a J-curve's shorter posterior radius coming round at 12
    // frames a cycle) gives Newton no stiffness along the load, so no step:
    // the seat axis first moves alone to its own balance, within the seat
    // range and the frame's trust region.
    const auto solveSeated = [&] {
        const int k = m_settings.seatAxis;
        if (k >= 0) {
            m_system.realize(s, SimTK::Stage::Dynamics);
            if (m_contact.getContactReport(s).total.numInContact == 0) {
                const double q = m_unknowns[k].mobod.getOneQ(s, 0);
                balanceAxis(s, k, calcResidualScales(s), std::min(m_settings.seatBelow, q - bounds.lo[k]),
                            std::min(m_settings.seatAbove, bounds.hi[k] - q));
            }
        }
        return solve(s, bounds, ws);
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
            startAt(t);
        }
    }
    if (outcome == Outcome::Stalled) outcome = solveSeated();
    if (outcome == Outcome::Converged || recover(s, outcome, t, frameTime, depth, bounds, ws)) return;
    s = before;
    advance(s, 0.5 * (before.getTime() + t), frameTime, frameStep, depth + 1, ws);
    advance(s, t, frameTime, frameStep, depth + 1, ws);
}

bool QuasiStaticEquilibrium::recover(SimTK::State& s, Outcome outcome, double t, double frameTime, int depth,
                                     const Bounds& bounds, Workspace& ws) const {
    const SolverSettings& c = m_settings.solver;
    const bool deepest = depth >= c.maxHalvingDepth;
    // Stalled close in: the kinks of a worn or flat surface; move the axes
    // one by one to their own balance and let Newton finish (a few sweeps
    // above the deepest level, for Newton to leave the kink from: coupled
    // axes, AP and IE on a force-controlled station, converge slowly axis by
    // axis). Stopped far away or held at the trust region's edge: the frame
    // is too far, and the caller halves the time step.
    if (deepest ||
        (outcome == Outcome::Stalled && calcMerit(calcResiduals(s), calcResidualScales(s)) < c.relaxBelowMerit)) {
        relax(s, deepest ? c.relaxSweepsDeep : c.relaxSweepsShallow);
        if (solve(s, bounds, ws) == Outcome::Converged) return true;
    }
    if (!deepest) return false;
    relaxPseudoTransient(s, bounds, ws);
    if (solve(s, bounds, ws) == Outcome::Converged) return true;
    // A sub-step between frames only seeds the next one. Where it is
    // balanced to within one element's force (a worn low-conformity insert
    // near IE's instability: 3 N of 1557 N left, no step lowers it, the
    // largest element carrying 11 N), the mesh resolves no better; the
    // frame itself must converge.
    if (t < frameTime && isBalancedToOneElement(s)) return true;
    throwNoEquilibrium(s, ws);
}

std::vector<SimTK::State> QuasiStaticEquilibrium::simulateCycle(const SimTK::State& start, int numFrames,
                                                                double period, const CyclePoses* last,
                                                                CyclePoses* poses) const {
    if (numFrames < 1 || !(period > 0))
        throw std::invalid_argument("QuasiStaticEquilibrium::simulateCycle: " + std::to_string(numFrames) +
                                    " frames over " + std::to_string(period) + " s; expected >= 1 and > 0 s");
    Workspace ws;  // each cycle starts afresh: a resumed run repeats it exactly
    const double dt = period / numFrames;
    std::vector<SimTK::State> frames;
    frames.reserve(numFrames);
    SimTK::State s = start;
    // Given the cycle before, every frame starts from its pose there plus
    // the offset the frame before has from its own: the surface has worn
    // little since, so a neutral axis (ML in its play) lands where it did,
    // which no extrapolation within the cycle foresees. Else each frame from
    // the second on starts from predictFramePosition's choice between
    // extrapolations of the frames before and the tangent from the last
    // frame (calcTangentPrediction on the last iteration's K where it is at
    // this time: a fresh one costs 2n kinematic realizations).
    const int nu = static_cast<int>(m_unknowns.size());
    const bool fromLast = last && last->numFrames == numFrames && last->numUnknowns == nu &&
                          last->q.size() == static_cast<size_t>((numFrames + 1) * nu);
    const auto lastAt = [&](int i, int k) { return last->q[i * nu + k]; };
    std::vector<double> guess(nu), tangent, lastTangent;
    frames.push_back(s);
    for (int i = 1; i <= numFrames; ++i) {
        const double t = start.getTime() + i * dt;
        if (fromLast) {
            for (int k = 0; k < nu; ++k)
                guess[k] = lastAt(i, k) + (m_unknowns[k].mobod.getOneQ(frames[i - 1], 0) - lastAt(i - 1, k));
            advance(s, t, t, dt, 0, ws, &guess, true);
            if (i < numFrames) frames.push_back(s);
            continue;
        }
        if (i >= 2) {
            lastTangent = std::move(tangent);  // made for frame i - 1 (none for the second)
            tangent = ws.stiffness.nrow() == nu && ws.stiffnessTime == s.getTime()
                          ? calcTangentPrediction(s, t, ws.stiffness, ws)
                          : calcTangentPrediction(s, t, calcStiffness(s, ws), ws);
            for (int k = 0; k < nu; ++k) {
                std::vector<double> recent;
                for (int j = 1; j <= std::min(i, 4); ++j) recent.push_back(m_unknowns[k].mobod.getOneQ(frames[i - j], 0));
                guess[k] = predictFramePosition(recent, tangent[k], i >= 3 ? lastTangent[k] : 0.0);
            }
        }
        advance(s, t, t, dt, 0, ws, i >= 2 ? &guess : nullptr);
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
