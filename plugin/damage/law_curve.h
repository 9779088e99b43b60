// A user-supplied function of one variable for wear and creep laws: the wear
// factor against cross-shear k(CS), the area law's coefficient C(CS), a
// pressure multiplier g(p). Constants come from the user's calibration
// (kneewear calibrate wear, or published fits); kneewear supplies none.
//
//   table       y = piecewise-linear through (x_j, y_j), x ascending; held at
//               y_0 below x_0 and y_last above x_last (no extrapolation)
//   linear      y = a + b x
//   power       y = a (x / x_ref)^b,  x >= 0
//   saturating  y = a + (c - a)(1 - exp(-x / s)),  s > 0: a at x = 0, c as x -> inf
//
// Units are those of the law that holds the curve (x: CS (-) or p (Pa);
// y: m^3/(N m), - or -); the study reader converts at the edge.
// Pitfall: a power law with b > 0 gives y = 0 at x = 0, so a pure power
// k(CS) predicts no wear under linear reciprocation.
#pragma once

#include <string>
#include <vector>

namespace kneewear {

struct LawCurve {
    enum class Form { Table, Linear, Power, Saturating };
    Form form = Form::Linear;
    std::vector<double> x, y;   ///< table nodes (x ascending, >= 2 nodes)
    double a = 0, b = 0;        ///< linear a + b x; power a (x/xRef)^b; saturating: a at x = 0
    double c = 0, s = 1;        ///< saturating: limit c and scale s (> 0)
    double xRef = 1;            ///< power: reference x (> 0)

    /// y(x). Throws std::domain_error for a power law at x < 0.
    double calcValue(double x) const;
    /// Throws std::invalid_argument, naming `what` (e.g. "wear.factor_of_cross_shear"),
    /// if the curve is malformed or negative anywhere on [xMin, xMax].
    void validate(const std::string& what, double xMin, double xMax) const;
};

/// "table", "linear", "power" or "saturating".
const char* getName(LawCurve::Form form);

}  // namespace kneewear
