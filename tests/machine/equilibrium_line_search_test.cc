// The line search (machine/equilibrium_line_search.h) on a 1-D potential
// V(q) = k q^4 / 4 - f q, r = -dV/dq = f - k q^3, whose Newton step from far
// out overshoots: the secant root of V's slope brings the trial back.
#include "machine/equilibrium_line_search.h"

#include <gtest/gtest.h>

#include <cmath>

namespace kneewear {
namespace {

constexpr double kStiffness = 1e9, kLoad = 1000;  // N/m^3, N

LineSearchPoint evaluateQuartic(const std::vector<double>& q) {
    const double x = q[0];
    return {q, {kLoad - kStiffness * x * x * x}, kStiffness * std::pow(x, 4) / 4 - kLoad * x};
}

LineSearchStep makeStep(double dx, bool farOut) {
    LineSearchStep step;
    step.dx = {dx};
    step.lo = {-1};
    step.hi = {1};
    step.stepScale = {1e-3};
    step.scale = {kLoad};
    step.neutral = {false};
    step.mustLowerEnergy = farOut;
    return step;
}

TEST(EquilibriumLineSearch, AnImprovingFullStepIsAccepted) {
    const LineSearchPoint start = evaluateQuartic({0.0});
    const LineSearchResult result = searchLine(start, makeStep(0.005, true), evaluateQuartic, SolverSettings{});
    ASSERT_TRUE(result.accepted);
    EXPECT_DOUBLE_EQ(result.accepted->q[0], 0.005);
    EXPECT_LT(result.accepted->energy, start.energy);
}

TEST(EquilibriumLineSearch, FarOutAnOvershootComesBackAtTheSecantRootOfTheSlope) {
    // From q = 0 a step to 0.1 m overshoots the root (0.01 m) tenfold: V
    // rises there. Halving alone would try 0.05, 0.025, 0.0125 and fail
    // until the fourth; the secant's first fraction is its lower bound.
    const LineSearchPoint start = evaluateQuartic({0.0});
    std::vector<double> tried;
    const auto evaluate = [&](const std::vector<double>& q) {
        tried.push_back(q[0]);
        return evaluateQuartic(q);
    };
    const LineSearchResult result = searchLine(start, makeStep(0.1, true), evaluate, SolverSettings{});
    ASSERT_GE(tried.size(), 2u);
    EXPECT_DOUBLE_EQ(tried[1], 0.1 * SolverSettings{}.secantLow);
    ASSERT_TRUE(result.accepted);
    EXPECT_LT(result.accepted->energy, start.energy);
}

TEST(EquilibriumLineSearch, CloseInTheResidualDecidesAndTrialsAreHalved) {
    const LineSearchPoint start = evaluateQuartic({0.0099});
    std::vector<double> tried;
    const auto evaluate = [&](const std::vector<double>& q) {
        tried.push_back(q[0]);
        return evaluateQuartic(q);
    };
    // A step four times too long: halved twice to land near the root.
    const double dx = 4 * (0.01 - 0.0099);
    const LineSearchResult result = searchLine(start, makeStep(dx, false), evaluate, SolverSettings{});
    ASSERT_TRUE(result.accepted);
    ASSERT_EQ(tried.size(), 3u);
    EXPECT_NEAR(tried[1] - 0.0099, dx / 2, 1e-15);
    EXPECT_LT(std::abs(result.accepted->r[0]), std::abs(start.r[0]));
}

TEST(EquilibriumLineSearch, AStepThatCannotMoveIsBlocked) {
    LineSearchStep step = makeStep(0.005, true);
    step.hi = {0.0};  // the trust region ends at the start
    int evaluations = 0;
    const LineSearchResult result = searchLine(evaluateQuartic({0.0}), step, [&](const std::vector<double>& q) {
        ++evaluations;
        return evaluateQuartic(q);
    }, SolverSettings{});
    EXPECT_TRUE(result.blocked);
    EXPECT_FALSE(result.accepted);
    EXPECT_EQ(evaluations, 0);
}

TEST(EquilibriumLineSearch, ANeutralAxisRunningIntoAWallIsReported) {
    // One neutral axis in a play of +-1 mm walled by a stiff spring: its
    // residual r = f inside, f - k (q - 1 mm) beyond. A 3 mm step overshoots
    // into the wall: the residual reverses and grows.
    const auto evaluate = [](const std::vector<double>& q) {
        const double x = q[0], f = 1.0, k = 1e6;
        const double r = x > 1e-3 ? f - k * (x - 1e-3) : f;
        return LineSearchPoint{q, {r}, 0.0};
    };
    LineSearchStep step = makeStep(3e-3, false);
    step.neutral = {true};
    const LineSearchResult result = searchLine(evaluate({0.0}), step, evaluate, SolverSettings{});
    ASSERT_TRUE(result.wall);
    EXPECT_GT(result.wall->q[0], 1e-3);
}

}  // namespace
}  // namespace kneewear
