// The quasi-static solver's line search along one damped Newton step
// (docs/solver.md, "Line search"), over a callback that evaluates a trial:
// no Simbody, so a test drives it with any function.
//
// Trials q + lambda dx (clamped to the trust region [lo, hi]) start at the
// step cap's lambda and shorten up to maxTrials - 1 times: halved, or far out
// (where a step must lower the energy V) to the secant root of V's slope
// along the step between q and the failed trial, within [secantLow,
// secantHigh] of it. A trial is accepted when it lowers V (far out) or the
// merit (close in).
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include "machine/equilibrium_settings.h"

namespace kneewear {

/// A point the line search has evaluated: q (m or rad), the energy V (J) and
/// the residuals (N or N m) there.
struct LineSearchPoint {
    std::vector<double> q, r;
    double energy = 0;
};

struct LineSearchStep {
    std::vector<double> dx;           ///< the damped Newton step (m or rad)
    double limit = 1;                 ///< the first trial's fraction of dx (the step caps')
    std::vector<double> lo, hi;       ///< trust region per axis (m or rad)
    std::vector<double> stepScale;    ///< per axis (m or rad)
    std::vector<double> scale;        ///< residual scales (N or N m)
    std::vector<bool> neutral;        ///< axes without stiffness (addDamping)
    bool mustLowerEnergy = false;     ///< far out: a trial must lower V
    bool withinStall = false;         ///< the start is within the stall tolerance
    bool neutralCapped = false;       ///< a neutral axis's cap is what shortens the step
};

struct LineSearchResult {
    std::optional<LineSearchPoint> accepted;  ///< the trial that improved on the start, if any
    /// Every axis that would move sat at its bound (or, within the stall
    /// tolerance, moved negligibly): no shorter or more damped step moves.
    bool blocked = false;
    /// The failed trial nearest the start where the one neutral axis ran into
    /// a wall (its residual reversed and grew), if any.
    std::optional<LineSearchPoint> wall;
};

/// Searches along `step` from `start` (its q, r and energy), calling
/// evaluate(q) for each trial (returning V and r at q).
LineSearchResult searchLine(const LineSearchPoint& start, const LineSearchStep& step,
                            const std::function<LineSearchPoint(const std::vector<double>& q)>& evaluate,
                            const SolverSettings& settings);

}  // namespace kneewear
