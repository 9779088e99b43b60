#include "common/root_finding.h"

#include <gtest/gtest.h>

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

}  // namespace kneewear
