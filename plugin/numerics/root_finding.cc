#include "numerics/root_finding.h"

#include <boost/math/tools/roots.hpp>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace kneewear {
namespace {

// TOMS 748 on [lo, hi] with f(lo) = flo and f(hi) = fhi of opposite signs;
// returns the final bracket.
std::pair<double, double> narrowBracket(const std::function<double(double)>& f, double lo, double hi, double flo,
                                        double fhi, const std::string& what, const RootOptions& options) {
    const auto tolerance = [&](double a, double b) {
        return std::abs(b - a) <=
               std::max(options.absTolerance, options.relTolerance * std::min(std::abs(a), std::abs(b)));
    };
    boost::uintmax_t iterations = options.maxIterations;
    const auto bracket = boost::math::tools::toms748_solve(f, lo, hi, flo, fhi, tolerance, iterations);
    if (iterations >= static_cast<boost::uintmax_t>(options.maxIterations) &&
        !tolerance(bracket.first, bracket.second)) {
        std::ostringstream msg;
        msg.precision(17);
        msg << what << ": no convergence in " << options.maxIterations << " iterations; bracket ["
            << bracket.first << ", " << bracket.second << "]";
        throw std::runtime_error(msg.str());
    }
    return bracket;
}

}  // namespace

double findRoot(const std::function<double(double)>& f, double lo, double hi,
                const std::string& what, const RootOptions& options) {
    const double flo = f(lo), fhi = f(hi);
    if (flo == 0) return lo;
    if (fhi == 0) return hi;
    if (!(std::signbit(flo) != std::signbit(fhi)) || std::isnan(flo) || std::isnan(fhi)) {
        std::ostringstream msg;
        msg.precision(17);
        msg << what << ": no sign change to bracket a root: f(" << lo << ") = " << flo << ", f("
            << hi << ") = " << fhi;
        throw std::runtime_error(msg.str());
    }
    const auto [a, b] = narrowBracket(f, lo, hi, flo, fhi, what, options);
    return std::abs(f(a)) <= std::abs(f(b)) ? a : b;
}

std::optional<RootBracket> findFirstCrossing(const std::function<double(double)>& f, double lo, double hi,
                                             const std::string& what, const RootOptions& options,
                                             int numSamples) {
    double below = lo, fBelow = f(lo);
    if (!(fBelow < 0)) {
        std::ostringstream msg;
        msg.precision(17);
        msg << what << ": f(" << lo << ") = " << fBelow << " at the start; expected < 0";
        throw std::runtime_error(msg.str());
    }
    for (int k = numSamples; k >= 0; --k) {
        const double x = lo + std::ldexp(hi - lo, -k), fx = f(x);
        if (std::isnan(fx)) {
            std::ostringstream msg;
            msg.precision(17);
            msg << what << ": f(" << x << ") is NaN";
            throw std::runtime_error(msg.str());
        }
        if (fx < 0) {
            below = x;
            fBelow = fx;
            continue;
        }
        if (fx == 0) return RootBracket{below, x};
        const auto [a, b] = narrowBracket(f, below, x, fBelow, fx, what, options);
        // toms748 keeps the sign change inside [a, b]; f(a) < 0 < f(b) since f(below) < 0.
        return f(a) < 0 ? RootBracket{a, b} : RootBracket{below, a};
    }
    return std::nullopt;
}

double calcSecantStep(double g0, double g1, double lo, double hi) {
    if (!(lo <= hi))
        throw std::invalid_argument("calcSecantStep: the range [" + std::to_string(lo) + ", " + std::to_string(hi) +
                                    "] is empty; expected lo <= hi");
    if (!(g1 > g0)) return hi;
    return std::clamp(g0 / (g0 - g1), lo, hi);
}

}  // namespace kneewear
