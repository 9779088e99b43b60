// One-dimensional bracketing root finder used across kneewear: static
// equilibrium of a free axis, the variable evolution step, the
// cylinder-on-plate closed form. A wrapper over Boost.Math's TOMS 748
// (Alefeld, Potra & Shi 1995) that states its errors in kneewear's terms.
// And the secant step of a line search (calcSecantStep).
#pragma once

#include <functional>
#include <optional>
#include <string>

namespace kneewear {

/// Options of findRoot.
struct RootOptions {
    int maxIterations = 200;
    /// Stop when the bracket is this wide relative to its ends (or absTolerance).
    double relTolerance = 1e-14;
    double absTolerance = 0;  ///< in the unit of x
};

/// Finds x in [lo, hi] with f(x) = 0, given that f(lo) and f(hi) have
/// opposite signs (or one is zero). Returns the bracket end whose |f| is
/// smaller. Throws std::runtime_error naming `what`, the bracket and the
/// values if the signs do not differ or the iteration limit is reached.
double findRoot(const std::function<double(double)>& f, double lo, double hi,
                const std::string& what, const RootOptions& options = {});

/// A bracket of a sign change: f(below) < 0 <= f(above).
struct RootBracket {
    double below = 0, above = 0;
};

/// The first sign change of f on (lo, hi] from f(lo) < 0, for f that need
/// not be monotone (a creep term that recovers): f is sampled at
/// lo + (hi - lo) 2^-k, k = numSamples..0, so a crossing at a tiny fraction
/// of the range is found; the first sample with f >= 0 and the one before it
/// are then narrowed by TOMS 748 to `options`' tolerance. A crossing and
/// return both between two samples (a factor 2 apart) is not seen.
/// Returns nullopt when no sample reaches f >= 0. Throws std::runtime_error
/// naming `what` if f(lo) >= 0, a value is NaN or the iteration limit is hit.
std::optional<RootBracket> findFirstCrossing(const std::function<double(double)>& f, double lo, double hi,
                                             const std::string& what, const RootOptions& options = {},
                                             int numSamples = 48);

/// The secant root, within [lo, hi], of a function's slope along a line
/// search: with slope g0 at s = 0 and g1 at s = 1 (the failed trial), the
/// s where the slope interpolated linearly between them vanishes,
///     s = g0 / (g0 - g1),
/// the least point of the quadratic that matches both slopes. Returns hi
/// where g1 <= g0 (no positive curvature: the quadratic has no least point).
/// Requires lo <= hi; throws std::invalid_argument otherwise.
double calcSecantStep(double g0, double g1, double lo, double hi);

}  // namespace kneewear
