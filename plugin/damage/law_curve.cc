#include "damage/law_curve.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace kneewear {

double LawCurve::calcValue(double t) const {
    switch (form) {
    case Form::Table: {
        if (t <= x.front()) return y.front();
        if (t >= x.back()) return y.back();
        const auto hi = std::upper_bound(x.begin(), x.end(), t);
        const size_t j = hi - x.begin();
        const double u = (t - x[j - 1]) / (x[j] - x[j - 1]);
        return y[j - 1] + u * (y[j] - y[j - 1]);
    }
    case Form::Linear: return a + b * t;
    case Form::Power:
        if (t < 0) throw std::domain_error("LawCurve::calcValue(power): x = " + std::to_string(t) + " < 0");
        return a * std::pow(t / xRef, b);
    case Form::Saturating: return a + (c - a) * (1 - std::exp(-t / s));
    }
    return 0;
}

void LawCurve::validate(const std::string& what, double xMin, double xMax) const {
    auto fail = [&](const std::string& why) { throw std::invalid_argument(what + ": " + why); };
    auto finite = [](double v) { return std::isfinite(v); };
    if (form == Form::Table) {
        if (x.size() < 2 || x.size() != y.size())
            fail("a table needs >= 2 nodes and as many values as abscissae; got " + std::to_string(x.size()) +
                 " and " + std::to_string(y.size()));
        for (size_t j = 0; j < x.size(); ++j) {
            if (!finite(x[j]) || !finite(y[j])) fail("node " + std::to_string(j) + " is not finite");
            if (j > 0 && !(x[j] > x[j - 1]))
                fail("abscissae must increase; node " + std::to_string(j) + " is " + std::to_string(x[j]) +
                     " after " + std::to_string(x[j - 1]));
            if (y[j] < 0) fail("value " + std::to_string(j) + " is " + std::to_string(y[j]) + "; expected >= 0");
        }
        return;
    }
    if (!finite(a) || !finite(b) || !finite(c) || !finite(s) || !finite(xRef)) fail("a constant is not finite");
    if (form == Form::Power && !(xRef > 0)) fail("reference " + std::to_string(xRef) + " must be > 0");
    if (form == Form::Power && xMin < 0) fail("a power law needs x >= 0");
    if (form == Form::Saturating && !(s > 0)) fail("scale " + std::to_string(s) + " must be > 0");
    // Every closed form is monotone, so its ends bound it.
    for (double t : {xMin, xMax})
        if (!(std::isfinite(calcValue(t)) && calcValue(t) >= 0))
            fail("the curve is " + std::to_string(calcValue(t)) + " at x = " + std::to_string(t) +
                 "; a wear or creep rate must be finite and >= 0 over [" + std::to_string(xMin) + ", " +
                 std::to_string(xMax) + "]");
}

const char* getName(LawCurve::Form form) {
    switch (form) {
    case LawCurve::Form::Table: return "table";
    case LawCurve::Form::Linear: return "linear";
    case LawCurve::Form::Power: return "power";
    case LawCurve::Form::Saturating: return "saturating";
    }
    return "?";
}

}  // namespace kneewear
