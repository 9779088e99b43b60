#include "cylinder/cylinder_on_plate_closed_form.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "numerics/root_finding.h"

namespace kneewear {

constexpr double kHalfPi = 1.5707963267948966;

double calcSegmentFunction(double th) {
    // th - sin(2 th)/2 = (x - sin x)/2 with x = 2 th: cancels badly for small
    // th, so use the series (x^3/6 - x^5/120 + x^7/5040 - x^9/362880)/2 there.
    if (th < 0.05) {
        const double x = 2 * th, x2 = x * x;
        return 0.5 * x * x2 * (1.0 / 6 - x2 * (1.0 / 120 - x2 * (1.0 / 5040 - x2 / 362880)));
    }
    return th - std::sin(th) * std::cos(th);
}

CylinderWearSolution calcCylinderWearClosedForm(const CylinderWearInputs& in, double cycles) {
    if (!(cycles >= 0))
        throw std::invalid_argument("calcCylinderWearClosedForm(): cycles = " + std::to_string(cycles) +
                                    "; expected >= 0");
    CylinderWearSolution s;
    const double C = in.confinedModulus / in.plateThickness;
    const double R = in.cylinderRadius, w = in.plateWidth;
    s.wearVolume = in.wearFactor * cycles * in.slidingDistance * in.load;  // A1
    // A6: R^2 (th - sin th cos th) w = F/C + V.
    const double target = (in.load / C + s.wearVolume) / (R * R * w);
    RootOptions options;
    options.relTolerance = 1e-15;
    s.contactHalfAngle =
        findRoot([&](double th) { return calcSegmentFunction(th) - target; }, 0, kHalfPi,
                 "cylinder closed form, A6", options);
    s.halfWidth = R * std::sin(s.contactHalfAngle);
    s.wearArea = 2 * s.halfWidth * w;  // A3
    if (s.wearVolume == 0) {
        s.wornRadius = std::numeric_limits<double>::infinity();
        return s;
    }
    // A4 + A5: V = a^2 w (th' - sin th' cos th') / sin^2 th'.
    const double a = s.halfWidth;
    s.wornHalfAngle = findRoot(
        [&](double tp) {
            const double st = std::sin(tp);
            return a * a * w * calcSegmentFunction(tp) / (st * st) - s.wearVolume;
        },
        1e-12, kHalfPi, "cylinder closed form, A5", options);
    s.wornRadius = a / std::sin(s.wornHalfAngle);
    const double half = std::sin(0.5 * s.wornHalfAngle);
    s.wearDepth = 2 * s.wornRadius * half * half;  // A2, R_w (1 - cos th') without cancellation
    return s;
}

}  // namespace kneewear
