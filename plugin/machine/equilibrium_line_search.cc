#include "machine/equilibrium_line_search.h"

#include <algorithm>
#include <cmath>

#include "numerics/root_finding.h"
#include "machine/equilibrium_step.h"

namespace kneewear {

LineSearchResult searchLine(const LineSearchPoint& start, const LineSearchStep& step,
                            const std::function<LineSearchPoint(const std::vector<double>& q)>& evaluate,
                            const SolverSettings& settings) {
    const size_t n = start.q.size();
    int numNeutral = 0;
    for (const bool isNeutral : step.neutral) numNeutral += isNeutral;
    const double startMerit = calcMerit(start.r, step.scale);
    LineSearchResult result;
    double limit = step.limit;
    double shrink = 0.5;  // the next trial's fraction of this one
    for (int trialIndex = 0; trialIndex < settings.maxTrials; ++trialIndex, limit *= shrink) {
        std::vector<double> q(n);
        for (size_t a = 0; a < n; ++a) q[a] = std::clamp(start.q[a] + limit * step.dx[a], step.lo[a], step.hi[a]);
        // Within the stall tolerance, a step of a billionth of each axis's
        // scale (Newton's step on ML in its play, whose residual the flat's
        // kinks hold) cannot move either.
        const double negligible = step.withinStall ? settings.negligibleStep : 0.0;
        result.blocked = true;
        for (size_t a = 0; a < n; ++a)
            result.blocked = result.blocked && std::abs(q[a] - start.q[a]) <= negligible * step.stepScale[a];
        if (result.blocked) break;
        LineSearchPoint trial = evaluate(q);
        if (step.mustLowerEnergy ? trial.energy < start.energy : calcMerit(trial.r, step.scale) < startMerit) {
            result.accepted = std::move(trial);
            break;
        }
        for (size_t a = 0; a < n; ++a)
            if (step.neutral[a] && numNeutral == 1 && trial.r[a] * start.r[a] < 0 &&
                std::abs(trial.r[a]) > std::abs(start.r[a]))
                result.wall = trial;
        // A full step that a neutral axis's cap shortened fails on that axis:
        // the damping, not a shorter step, is the remedy (unless it hit a
        // wall, whose nearest trial is the next iterate).
        if (step.neutralCapped && trialIndex == 0 && !result.wall) break;
        // Within the stall tolerance the shorter trials land on the same kinks.
        if (step.withinStall && trialIndex == 0) break;
        if (step.mustLowerEnergy) {
            double slopeAtStart = 0, slopeAtTrial = 0;  // dV/dlambda (J per unit of the trial's fraction)
            for (size_t a = 0; a < n; ++a) {
                slopeAtStart -= start.r[a] * (q[a] - start.q[a]);
                slopeAtTrial -= trial.r[a] * (q[a] - start.q[a]);
            }
            shrink = calcSecantStep(slopeAtStart, slopeAtTrial, settings.secantLow, settings.secantHigh);
        }
    }
    return result;
}

}  // namespace kneewear
