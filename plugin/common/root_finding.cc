#include "common/root_finding.h"

#include <boost/math/tools/roots.hpp>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace kneewear {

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
    const auto tolerance = [&](double a, double b) {
        return std::abs(b - a) <=
               std::max(options.absTolerance, options.relTolerance * std::min(std::abs(a), std::abs(b)));
    };
    boost::uintmax_t iterations = options.maxIterations;
    const auto [a, b] =
        boost::math::tools::toms748_solve(f, lo, hi, flo, fhi, tolerance, iterations);
    if (iterations >= static_cast<boost::uintmax_t>(options.maxIterations) && !tolerance(a, b)) {
        std::ostringstream msg;
        msg.precision(17);
        msg << what << ": no convergence in " << options.maxIterations
            << " iterations; bracket [" << a << ", " << b << "]";
        throw std::runtime_error(msg.str());
    }
    return std::abs(f(a)) <= std::abs(f(b)) ? a : b;
}

}  // namespace kneewear
