// Cross-shear (damage/cross_shear.h) against its closed forms: linear
// reciprocation 0, a circle 0.5 without orientation, an A x B rectangle at
// constant speed and load min(A, B) / (A + B) along the longer side, for
// several aspect ratios; invariance under rotating the path. The
// DistanceSplit convention against its own closed forms, and where the two
// conventions part (pressure varying along the path, oblique steps).
#include "damage/cross_shear.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace kneewear {
namespace {

// A closed path walked at constant speed `v` under constant pressure `p`,
// sampled at `n` equal time steps: each sample adds w = p |v| dt along its
// velocity, rotated by `phi` (rad).
CrossShearTensor walkRectangle(double A, double B, double phi, int n) {
    const double v = 0.035, p = 5e6, perimeter = 2 * (A + B), dt = perimeter / v / n;
    CrossShearTensor M;
    for (int i = 0; i < n; ++i) {
        const double s = (i + 0.5) * perimeter / n;  // arc length at the sample
        double dx = 0, dy = 0;
        if (s < A) dx = 1;
        else if (s < A + B) dy = 1;
        else if (s < 2 * A + B) dx = -1;
        else dy = -1;
        M.add(p * v * dt, std::cos(phi) * dx - std::sin(phi) * dy, std::sin(phi) * dx + std::cos(phi) * dy);
    }
    return M;
}

TEST(CrossShear, LinearReciprocationIsZeroAlongItsStroke) {
    CrossShearTensor M;
    for (int i = 0; i < 50; ++i) M.add(2.0 + i, i % 2 ? 1.0 : -1.0, 0.0);
    const CrossShear cs = calcCrossShear(M);
    EXPECT_EQ(cs.ratio, 0.0);
    EXPECT_TRUE(cs.orientationDefined);
    EXPECT_NEAR(cs.orientation, 0.0, 1e-15);
}

TEST(CrossShear, ACircleIsOneHalfWithNoOrientation) {
    CrossShearTensor M;
    const int n = 64;
    for (int i = 0; i < n; ++i) M.add(1.5, std::cos(2 * M_PI * i / n), std::sin(2 * M_PI * i / n));
    const CrossShear cs = calcCrossShear(M);
    EXPECT_NEAR(cs.ratio, 0.5, 1e-14);
    EXPECT_FALSE(cs.orientationDefined);
}

TEST(CrossShear, ARectangleIsTheShortSideOverBothSides) {
    // The source's 25 mm x 10 mm path, a square and two more aspect ratios.
    for (const auto& [A, B] : {std::pair{25e-3, 10e-3}, {10e-3, 10e-3}, {10e-3, 40e-3}, {30e-3, 1e-3}}) {
        const CrossShear cs = calcCrossShear(walkRectangle(A, B, 0, 4000));
        EXPECT_NEAR(cs.ratio, std::min(A, B) / (A + B), 1e-3) << A << " x " << B;
        if (A != B) {
            ASSERT_TRUE(cs.orientationDefined);
            EXPECT_NEAR(std::abs(cs.orientation), A > B ? 0 : M_PI / 2, 1e-12) << A << " x " << B;
        }
    }
}

TEST(CrossShear, RotatingThePathRotatesOnlyTheOrientation) {
    const CrossShear base = calcCrossShear(walkRectangle(25e-3, 10e-3, 0, 4000));
    for (double phi : {0.3, -1.1, 1.4}) {
        const CrossShear turned = calcCrossShear(walkRectangle(25e-3, 10e-3, phi, 4000));
        EXPECT_NEAR(turned.ratio, base.ratio, 1e-12) << phi;
        EXPECT_NEAR(turned.orientation, phi, 1e-12) << phi;
    }
}

TEST(CrossShear, NoSlidingIsZeroAndZeroDirectionsAddNothing) {
    CrossShearTensor M;
    M.add(1.0, 0.0, 0.0);
    M.add(0.0, 1.0, 0.0);
    const CrossShear cs = calcCrossShear(M);
    EXPECT_EQ(cs.ratio, 0.0);
    EXPECT_FALSE(cs.orientationDefined);
}

// A rectangle's four sides as steps: distance `A` or `B` along x or y, at
// pressures pA on the A sides and pB on the B sides, rotated by phi.
std::vector<SlidingStep> rectangleSteps(double A, double B, double pA, double pB, double phi) {
    std::vector<SlidingStep> steps;
    const double c = std::cos(phi), s = std::sin(phi);
    for (int side = 0; side < 4; ++side) {
        const bool alongA = side % 2 == 0;
        const double sign = side < 2 ? 1 : -1, dx = alongA ? sign : 0, dy = alongA ? 0 : sign;
        steps.push_back({alongA ? pA : pB, alongA ? A : B, c * dx - s * dy, s * dx + c * dy});
    }
    return steps;
}

CrossShearTensor workTensor(const std::vector<SlidingStep>& steps) {
    CrossShearTensor M;
    for (const SlidingStep& st : steps) M.add(st.pressure * st.distance, st.d1, st.d2);
    return M;
}

TEST(CrossShearDistanceSplit, ClosedFormsOfLinearCircleAndRectangle) {
    std::vector<SlidingStep> linear;
    for (int i = 0; i < 10; ++i) linear.push_back({1e6 * (1 + i), 1e-3, i % 2 ? 1.0 : -1.0, 0.0});
    EXPECT_NEAR(calcDistanceSplitCrossShear(linear).ratio, 0.0, 1e-15);

    std::vector<SlidingStep> circle;
    const int n = 720;
    for (int i = 0; i < n; ++i) circle.push_back({2e6, 1e-4, std::cos(2 * M_PI * i / n), std::sin(2 * M_PI * i / n)});
    // int |sin| / int (|cos| + |sin|) over a turn = 4 / 8.
    EXPECT_NEAR(calcDistanceSplitCrossShear(circle).ratio, 0.5, 1e-12);

    for (double phi : {0.0, 0.7, -1.2})
        for (const auto& [A, B] : {std::pair{25e-3, 10e-3}, {10e-3, 40e-3}}) {
            const CrossShear cs = calcDistanceSplitCrossShear(rectangleSteps(A, B, 3e6, 3e6, phi));
            EXPECT_NEAR(cs.ratio, std::min(A, B) / (A + B), 1e-12) << A << " x " << B << " at " << phi;
        }
}

TEST(CrossShearDistanceSplit, IgnoresPressureWhereTheWorkTensorDoesNot) {
    // 25 x 10 mm at 2 MPa on the long sides and 8 MPa on the short ones:
    // work 2 * 25 * 2 against 2 * 10 * 8, so the work tensor's CS is
    // 100 / (100 + 160) with the principal direction across the long sides;
    // split by distance it stays 10 / 35.
    const std::vector<SlidingStep> steps = rectangleSteps(25e-3, 10e-3, 2e6, 8e6, 0);
    EXPECT_NEAR(calcCrossShear(workTensor(steps)).ratio, 100.0 / 260.0, 1e-12);
    EXPECT_NEAR(calcDistanceSplitCrossShear(steps).ratio, 10.0 / 35.0, 1e-12);
}

TEST(CrossShearDistanceSplit, ObliqueStepsPartTheConventions) {
    // A zigzag at +-30 deg to x with equal steps: the tensor's CS is
    // sin^2 30 = 0.25; the split gives sin 30 / (cos 30 + sin 30).
    std::vector<SlidingStep> zigzag;
    const double a = M_PI / 6;
    for (int i = 0; i < 8; ++i) zigzag.push_back({1e6, 1e-3, std::cos(a), i % 2 ? std::sin(a) : -std::sin(a)});
    EXPECT_NEAR(calcCrossShear(workTensor(zigzag)).ratio, 0.25, 1e-12);
    EXPECT_NEAR(calcDistanceSplitCrossShear(zigzag).ratio, 0.5 / (std::sqrt(3.0) / 2 + 0.5), 1e-12);
}

TEST(CrossShearDistanceSplit, ConventionNamesRoundTrip) {
    for (CrossShearConvention c : {CrossShearConvention::WorkWeightedTensor, CrossShearConvention::DistanceSplit})
        EXPECT_EQ(parseCrossShearConvention(getName(c)), c);
    EXPECT_THROW(parseCrossShearConvention("kang"), std::invalid_argument);
}

}  // namespace
}  // namespace kneewear
