// One-dimensional bracketing root finder used across kneewear: static
// equilibrium of a free axis, the variable evolution step, the
// cylinder-on-plate closed form. A wrapper over Boost.Math's TOMS 748
// (Alefeld, Potra & Shi 1995) that states its errors in kneewear's terms.
#pragma once

#include <functional>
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

}  // namespace kneewear
