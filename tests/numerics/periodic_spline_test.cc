#include "numerics/periodic_spline.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "common/simbody.h"

namespace kneewear {

TEST(PeriodicSpline, InterpolatesAndIsPeriodicWithDerivatives) {
    // Samples of sin(2 pi t) over one period: the spline passes through them,
    // approximates sine to O(h^4) and its derivatives match across t = T.
    std::vector<double> t, y;
    const int n = 40;
    for (int i = 0; i < n; ++i) {
        t.push_back(double(i) / n);
        y.push_back(std::sin(2 * SimTK::Pi * t.back()));
    }
    const PeriodicSpline s(t, y, 1.0);
    for (int i = 0; i < n; ++i) EXPECT_NEAR(s.calcValue(t[i]), y[i], 1e-14);
    for (double x : {0.013, 0.31, 0.77, 0.999}) {
        EXPECT_NEAR(s.calcValue(x), std::sin(2 * SimTK::Pi * x), 2e-5);
        EXPECT_NEAR(s.calcFirstDerivative(x), 2 * SimTK::Pi * std::cos(2 * SimTK::Pi * x), 2e-3);
        EXPECT_NEAR(s.calcValue(x + 3), s.calcValue(x), 1e-12);  // periodic
        EXPECT_NEAR(s.calcValue(x - 1), s.calcValue(x), 1e-12);
    }
    // C2 across the cycle boundary.
    EXPECT_NEAR(s.calcValue(1 - 1e-9), s.calcValue(1e-9), 1e-7);
    EXPECT_NEAR(s.calcFirstDerivative(1 - 1e-9), s.calcFirstDerivative(1e-9), 1e-6);
    EXPECT_NEAR(s.calcSecondDerivative(1 - 1e-9), s.calcSecondDerivative(1e-9), 1e-5);
    // Derivatives are the derivatives of the value (central differences).
    const double x = 0.4, h = 1e-5;
    EXPECT_NEAR(s.calcFirstDerivative(x), (s.calcValue(x + h) - s.calcValue(x - h)) / (2 * h), 1e-6);
    EXPECT_NEAR(s.calcSecondDerivative(x),
                (s.calcFirstDerivative(x + h) - s.calcFirstDerivative(x - h)) / (2 * h), 1e-4);
}

TEST(PeriodicSpline, RejectsBadSamples) {
    EXPECT_THROW(PeriodicSpline({0, 0.5}, {1, 2}, 1), std::invalid_argument);
    EXPECT_THROW(PeriodicSpline({0, 0.5, 0.4}, {1, 2, 3}, 1), std::invalid_argument);
    EXPECT_THROW(PeriodicSpline({0, 0.5, 1.0}, {1, 2, 3}, 1), std::invalid_argument);
}

}  // namespace kneewear
