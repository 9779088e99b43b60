#include "numerics/root_finding.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace kneewear {

TEST(RootFinding, FindsRootsToTolerance) {
    // x^3 - 2 = 0 -> 2^(1/3); cos x = x -> 0.7390851332151607 (Dottie number).
    EXPECT_NEAR(findRoot([](double x) { return x * x * x - 2; }, 0, 2, "cube root"),
                std::cbrt(2.0), 1e-14);
    EXPECT_NEAR(findRoot([](double x) { return std::cos(x) - x; }, 0, 1, "Dottie"),
                0.7390851332151607, 1e-14);
    RootOptions loose;
    loose.relTolerance = 1e-3;
    EXPECT_NEAR(findRoot([](double x) { return x - 0.5; }, 0, 1, "line", loose), 0.5, 1e-3);
    EXPECT_EQ(findRoot([](double x) { return x; }, 0, 1, "endpoint"), 0);
}

TEST(RootFinding, NoSignChangeNamesTheProblem) {
    try {
        findRoot([](double x) { return x * x + 1; }, -1, 1, "static equilibrium of axis SI");
        FAIL();
    } catch (const std::runtime_error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("static equilibrium of axis SI"), std::string::npos) << what;
        EXPECT_NE(what.find("no sign change"), std::string::npos) << what;
    }
}

TEST(RootFinding, SecantStepIsTheLeastPointOfAQuadratic) {
    // f(s) = (s - c)^2: f'(0) = -2c, f'(1) = 2(1 - c), so the secant root of
    // f' is c exactly; clamped to the range; no positive curvature: hi.
    for (double c : {0.3, 0.42, 0.05, 0.9}) {
        const double step = calcSecantStep(-2 * c, 2 * (1 - c), 0.25, 0.5);
        EXPECT_DOUBLE_EQ(step, std::clamp(c, 0.25, 0.5)) << "c = " << c;
    }
    EXPECT_DOUBLE_EQ(calcSecantStep(-2 * 0.01, 2 * 0.99, 0.0, 1.0), 0.01);
    EXPECT_EQ(calcSecantStep(-1, -1, 0.25, 0.5), 0.5);   // a line
    EXPECT_EQ(calcSecantStep(-1, -3, 0.25, 0.5), 0.5);   // concave
    EXPECT_THROW(calcSecantStep(-1, 1, 0.5, 0.25), std::invalid_argument);
}

}  // namespace kneewear
