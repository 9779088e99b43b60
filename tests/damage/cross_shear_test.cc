// Cross-shear (damage/cross_shear.h) against its closed forms: linear
// reciprocation 0, a circle 0.5 without orientation, an A x B rectangle at
// constant speed and load min(A, B) / (A + B) along the longer side, for
// several aspect ratios; invariance under rotating the path.
#include "damage/cross_shear.h"

#include <gtest/gtest.h>

#include <cmath>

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

}  // namespace
}  // namespace kneewear
