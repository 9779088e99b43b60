// The Newton step's kernels (machine/equilibrium_step.h) on systems small
// enough to solve by hand.
#include "machine/equilibrium_step.h"

#include <gtest/gtest.h>

#include <cmath>

namespace kneewear {
namespace {

TEST(EquilibriumStep, TheScaledSystemIsKInResidualAndStepUnits) {
    // A = S^-1 K L, rhs = S^-1 r: a slider (N/m) and a pin (N m/rad).
    Eigen::MatrixXd K(2, 2);
    K << 2e6, 3e4, 5e4, 70;
    Eigen::MatrixXd A;
    Eigen::VectorXd rhs;
    calcScaledSystem(K, {100, 2}, {1000, 10}, Eigen::Vector2d(1e-3, 0.02), A, rhs);
    EXPECT_DOUBLE_EQ(A(0, 0), 2e6 * 1e-3 / 1000);
    EXPECT_DOUBLE_EQ(A(0, 1), 3e4 * 0.02 / 1000);
    EXPECT_DOUBLE_EQ(A(1, 0), 5e4 * 1e-3 / 10);
    EXPECT_DOUBLE_EQ(A(1, 1), 70 * 0.02 / 10);
    EXPECT_DOUBLE_EQ(rhs[0], 0.1);
    EXPECT_DOUBLE_EQ(rhs[1], 0.2);
}

TEST(EquilibriumStep, DampingHasAFloorSoANeutralAxisIsDampedToo) {
    Eigen::MatrixXd A(2, 2);
    A << 4, 0, 0, 1e-6;
    const std::vector<bool> neutral = addDamping(A, 0.5, 1e-2);
    EXPECT_FALSE(neutral[0]);
    EXPECT_TRUE(neutral[1]);
    EXPECT_DOUBLE_EQ(A(0, 0), 4 + 0.5 * 4);
    EXPECT_DOUBLE_EQ(A(1, 1), 1e-6 + 0.5 * 4e-2);  // the floor's damping, not its own
}

TEST(EquilibriumStep, ADirectionWithoutStiffnessGetsNoStep) {
    // Rank 1: the second axis has no stiffness. Least norm: no step along it;
    // the first solves its own equation, in m (step scale 1e-3).
    Eigen::MatrixXd A(2, 2);
    A << 2, 0, 0, 0;
    const Eigen::VectorXd dx = solveLeastNorm(A, Eigen::Vector2d(1, 1), Eigen::Vector2d(1e-3, 0.02), 1e-7);
    EXPECT_NEAR(dx[0], 0.5e-3, 1e-15);
    EXPECT_EQ(dx[1], 0.0);
    // Full rank: the exact solution.
    A << 2, 1, 1, 3;
    const Eigen::VectorXd x = solveLeastNorm(A, Eigen::Vector2d(1, 2), Eigen::Vector2d(1, 1), 1e-7);
    EXPECT_NEAR((A * x - Eigen::Vector2d(1, 2)).norm(), 0, 1e-14);
}

TEST(EquilibriumStep, TheStepLimitKeepsEveryAxisWithinItsCap) {
    EXPECT_DOUBLE_EQ(calcStepLimit(Eigen::Vector2d(2e-3, 0.01), {5e-4, 0.02}), 0.25);
    EXPECT_DOUBLE_EQ(calcStepLimit(Eigen::Vector2d(1e-4, -0.04), {5e-4, 0.02}), 0.5);
    EXPECT_DOUBLE_EQ(calcStepLimit(Eigen::Vector2d(1e-4, 0.0), {5e-4, 0.02}), 1.0);
}

TEST(EquilibriumStep, MeritIsTheSquaredScaledResidual) {
    EXPECT_DOUBLE_EQ(calcMerit({3, 4}, {10, 10}), 0.25);
}

TEST(EquilibriumStep, AnAxisIsHeldOnlyWhereItsOwnUnconvergedResidualPushesItOut) {
    const std::vector<double> lo{-1, -1}, hi{1, 1}, scale{1, 1};
    EXPECT_TRUE(isHeldAtBound({1, 0}, {0.1, 0}, lo, hi, scale, 1e-8, 1e-6));    // at hi, pushed up
    EXPECT_FALSE(isHeldAtBound({1, 0}, {-0.1, 0}, lo, hi, scale, 1e-8, 1e-6));  // at hi, pulled back in
    EXPECT_TRUE(isHeldAtBound({0, -1}, {0, -0.1}, lo, hi, scale, 1e-8, 1e-6));  // at lo, pushed down
    EXPECT_FALSE(isHeldAtBound({0.5, 0}, {0.1, 0}, lo, hi, scale, 1e-8, 1e-6)); // inside
    EXPECT_FALSE(isHeldAtBound({1, 0}, {1e-4, 0}, lo, hi, scale, 1e-8, 1e-6));  // within the stall tolerance
}

TEST(EquilibriumStep, ThePredictionIsTheExtrapolationThatPredictedTheLastFrameBest) {
    // A quadratic path: the quadratic extrapolation is exact, so it wins.
    const auto quadratic = [](int i) { return 0.1 * i * i; };
    EXPECT_DOUBLE_EQ(predictFramePosition({quadratic(4), quadratic(3), quadratic(2), quadratic(1)}, 99, 99),
                     3 * quadratic(4) - 3 * quadratic(3) + quadratic(2));
    // A constant path with one jump: the constant wins.
    EXPECT_DOUBLE_EQ(predictFramePosition({1.0, 1.0, 1.0, 0.0}, 99, 99), 1.0);
    // A tangent that predicted the last frame exactly beats every extrapolation.
    EXPECT_DOUBLE_EQ(predictFramePosition({quadratic(4), quadratic(3), quadratic(2), 7.0}, 42, quadratic(4)), 42);
    // Two frames only: the tangent.
    EXPECT_DOUBLE_EQ(predictFramePosition({1.0, 0.0}, 5, 0), 5);
}

}  // namespace
}  // namespace kneewear
