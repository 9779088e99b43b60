// Pseudo-transient continuation: the step (backward Euler in pseudo-time,
// its damping above twice the softest mode) and the damping's update.
#include "machine/pseudo_transient.h"

#include <gtest/gtest.h>

#include <cmath>

namespace kneewear {
namespace {

// A double well, V = (x^2 - 1)^2 + y^2: minima at (+-1, 0), a saddle at (0, 0).
// r = -grad V (the generalized force), A = -dr/dx = the Hessian of V.
Eigen::VectorXd calcForce(const Eigen::Vector2d& p) {
    return Eigen::Vector2d(-4 * p[0] * (p[0] * p[0] - 1), -2 * p[1]);
}
Eigen::MatrixXd calcStiffness(const Eigen::Vector2d& p) {
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2, 2);
    A(0, 0) = 12 * p[0] * p[0] - 4;
    A(1, 1) = 2;
    return A;
}

}  // namespace

// Stiff everywhere and lightly damped: the step is Newton's, A^-1 r.
TEST(PseudoTransient, OnAStableSystemALightlyDampedStepIsNewtons) {
    Eigen::MatrixXd A(2, 2);
    A << 4, 1, 1, 9;
    const Eigen::VectorXd r = Eigen::Vector2d(5, 10);  // A (1, 1)
    const auto dx = calcPseudoTransientStep(A, r, 1e-9);
    ASSERT_TRUE(dx);
    EXPECT_NEAR((*dx)[0], 1, 1e-8);
    EXPECT_NEAR((*dx)[1], 1, 1e-8);
}

// An unstable mode (lambda = -1): mu = 2 |lambda| = 2 makes the step
// r_i / (lambda_i + mu) = (0.5 / 1, 2 / 4), along the force, where Newton's
// (0.5 / -1) goes against it, towards the saddle.
TEST(PseudoTransient, AlongAnUnstableModeTheStepFollowsTheForce) {
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2, 2);
    A(0, 0) = -1;
    A(1, 1) = 2;
    const Eigen::VectorXd r = Eigen::Vector2d(0.5, 2);
    const auto dx = calcPseudoTransientStep(A, r, 1e-6);
    ASSERT_TRUE(dx);
    EXPECT_NEAR((*dx)[0], 0.5, 1e-12);
    EXPECT_NEAR((*dx)[1], 0.5, 1e-12);
    // Large damping wins over the mode: mu = damping max |A_aa| = 100.
    const auto damped = calcPseudoTransientStep(A, r, 50);
    EXPECT_NEAR((*damped)[0], 0.5 / 99, 1e-12);
}

TEST(PseudoTransient, NoStiffnessOnAnyAxisGivesNoStep) {
    EXPECT_FALSE(calcPseudoTransientStep(Eigen::MatrixXd::Zero(3, 3), Eigen::VectorXd::Ones(3), 1));
}

// The damping follows the residual's norm (sqrt of the merit's ratio), within [1e-8, 1e2].
TEST(PseudoTransient, TheDampingFollowsTheResidualWithinItsBounds) {
    EXPECT_DOUBLE_EQ(calcNextPseudoTransientDamping(1, 4, 1), 0.5);
    EXPECT_DOUBLE_EQ(calcNextPseudoTransientDamping(1, 1, 4), 2);
    EXPECT_DOUBLE_EQ(calcNextPseudoTransientDamping(1, 1, 0), 1e-8);
    EXPECT_DOUBLE_EQ(calcNextPseudoTransientDamping(10, 1, 1e6), 1e2);
}

// From next to the double well's saddle (x = 0.1, where V curves down along
// x), Newton converges to the saddle; the pseudo-dynamics roll off it to the
// minimum at (1, 0) in the 20 steps QuasiStaticEquilibrium gives them.
TEST(PseudoTransient, FromNearASaddleItComesToRestInTheWellNotOnTheSaddle) {
    const Eigen::Vector2d start(0.1, 0.5);
    Eigen::Vector2d newton = start;
    for (int i = 0; i < 20; ++i) newton += calcStiffness(newton).colPivHouseholderQr().solve(calcForce(newton));
    EXPECT_NEAR(newton.norm(), 0, 1e-9);  // the saddle: what this fallback is for

    Eigen::Vector2d p = start;
    double damping = 1;
    for (int i = 0; i < 20 && calcForce(p).squaredNorm() > 1e-24; ++i) {
        const double before = calcForce(p).squaredNorm();
        const auto dx = calcPseudoTransientStep(calcStiffness(p), calcForce(p), damping);
        ASSERT_TRUE(dx);
        p += *dx;
        damping = calcNextPseudoTransientDamping(damping, before, calcForce(p).squaredNorm());
    }
    EXPECT_NEAR(p[0], 1, 1e-9);
    EXPECT_NEAR(p[1], 0, 1e-9);
}

}  // namespace kneewear
