#include "evolution/evolution_rule.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "common/test_helpers.h"

namespace kneewear {
namespace {

struct Case {
    DamageState state{2};
    CycleLoading loading = testing::makeCycleLoading({2e5, 1e5}, {5e6, 2e6});
    std::vector<double> thickness{0.01, 0.01};
    DamageLaws laws;
    Case() { laws.wearFactor = 1e-16; }
};

}  // namespace

TEST(EvolutionRule, NoneAndFixed) {
    Case c;
    EvolutionRule rule;
    rule.method = EvolutionRule::Method::None;
    EXPECT_EQ(findEvolutionInterval(rule, c.state, c.loading, c.laws, c.thickness, 5e6), 5e6);
    rule.method = EvolutionRule::Method::Fixed;
    rule.interval = 2.5e5;
    EXPECT_EQ(findEvolutionInterval(rule, c.state, c.loading, c.laws, c.thickness, 5e6), 2.5e5);
    EXPECT_EQ(findEvolutionInterval(rule, c.state, c.loading, c.laws, c.thickness, 1e5), 1e5);  // never past the total
}

TEST(EvolutionRule, VariableWithoutCreepIsLinear) {
    // Wear only: the change k N W_e reaches threshold (h_e - delta_e) first on
    // the fastest-wearing element: N = threshold (h - delta) / (k W_max).
    Case c;
    c.laws.creepEnabled = false;
    c.state.wearDepth = {1e-3, 0};
    EvolutionRule rule;
    rule.method = EvolutionRule::Method::Variable;
    rule.threshold = 0.005;
    const double expected = 0.005 * (0.01 - 1e-3) / (1e-16 * 2e5);
    EXPECT_NEAR(findEvolutionInterval(rule, c.state, c.loading, c.laws, c.thickness, 1e7) / expected, 1, 1e-10);
    EXPECT_EQ(findEvolutionInterval(rule, c.state, c.loading, c.laws, c.thickness, 1e5), 1e5);
}

TEST(EvolutionRule, VariableWithCreepMeetsTheThreshold) {
    // With creep the change is nonlinear in N; at the root the largest change
    // equals the threshold times the current thickness.
    Case c;
    EvolutionRule rule;
    rule.method = EvolutionRule::Method::Variable;
    rule.threshold = 0.005;
    const double N = findEvolutionInterval(rule, c.state, c.loading, c.laws, c.thickness, 5e6);
    const DamageState next = calcDamageCandidate(c.state, c.loading, N, c.laws, c.thickness);
    double worst = 0;
    for (int e = 0; e < 2; ++e) worst = std::max(worst, next.getDamageDepth(e) / c.thickness[e]);
    EXPECT_NEAR(worst / 0.005, 1, 1e-9);
    // Creep makes the first step much shorter than wear alone would.
    c.laws.creepEnabled = false;
    EXPECT_LT(N, 0.1 * findEvolutionInterval(rule, c.state, c.loading, c.laws, c.thickness, 5e6));
}

TEST(EvolutionRule, ParsingAndValidation) {
    EXPECT_EQ(parseEvolutionMethod("fixed"), EvolutionRule::Method::Fixed);
    EXPECT_THROW(parseEvolutionMethod("adaptive"), std::invalid_argument);
    EvolutionRule rule;
    rule.method = EvolutionRule::Method::Variable;
    rule.threshold = 5;  // a percentage passed as a fraction
    EXPECT_THROW(rule.validate(), std::invalid_argument);
    rule.method = EvolutionRule::Method::Fixed;
    rule.interval = 0;
    EXPECT_THROW(rule.validate(), std::invalid_argument);
}

}  // namespace kneewear

namespace kneewear {

// Issue 11: when creep recovers, g(N) = max|change| / (h - delta) - threshold
// is not monotone; the step is its first crossing. One element loaded at
// 10 MPa for 1 Mc, now unloaded and wearing: creep falls (|change| grows),
// wear catches up with the fall (|change| passes through 0), then wear
// dominates. g crosses zero three times on [0, 5 Mc].
TEST(EvolutionRule, VariableStepIsTheFirstCrossingWhenCreepRecovers) {
    DamageLaws laws;
    laws.wearFactor = 1e-16;
    const std::vector<double> h = {0.01};
    DamageState state(1);
    state.cycles = 1e6;
    state.pressureCycleSum = {1e6 * 10e6};
    state.creepDepth = {calcCreepStrain(laws.creep, 1.0 * 1e6, 10e6) * h[0]};
    const CycleLoading loading = testing::makeCycleLoading({1e6}, {0.0});  // k W = 1e-10 m per cycle, no pressure
    EvolutionRule rule;
    rule.method = EvolutionRule::Method::Variable;
    rule.threshold = 0.005;
    const double remaining = 5e6;
    const auto g = [&](double n) {
        const DamageState next = calcDamageCandidate(state, loading, n, laws, h);
        return std::abs(next.getDamageDepth(0) - state.getDamageDepth(0)) / (h[0] - state.getDamageDepth(0)) -
               rule.threshold;
    };
    // Dense scan: the crossings of g (the test's own ground truth).
    std::vector<double> crossings;
    const int samples = 200000;
    for (int i = 1; i <= samples; ++i) {
        const double a = remaining * (i - 1) / samples, b = remaining * i / samples;
        if ((g(a) < 0) != (g(b) < 0)) crossings.push_back(b);
    }
    ASSERT_EQ(crossings.size(), 3u) << "the case must cross up, down and up again";
    const double n = findEvolutionInterval(rule, state, loading, laws, h, remaining);
    EXPECT_NEAR(n, crossings[0], remaining / samples);
    EXPECT_NEAR(g(n), 0, 1e-9);
}

TEST(EvolutionRule, NoLayerLeftIsAnError) {
    DamageLaws laws;
    DamageState state(1);
    state.wearDepth = {0.01};
    EvolutionRule rule;
    rule.method = EvolutionRule::Method::Variable;
    try {
        findEvolutionInterval(rule, state, testing::makeCycleLoading({1.0}, {1.0}), laws, {0.01}, 1e6);
        FAIL() << "expected std::domain_error";
    } catch (const std::domain_error& e) {
        EXPECT_NE(std::string(e.what()).find("element 0 has no layer left"), std::string::npos) << e.what();
    }
}

// The ETA's count of simulations left: fixed steps exactly; variable steps
// growing by r = 2 from 1e4 cycles: 2e4 + 4e4 + ... reaches 1e6 - 1e4 after
// m steps where 1e4 (2^(m+1) - 2) >= 9.9e5, m = 6 (2^7 - 2 = 126 >= 99).
TEST(EvolutionRule, RemainingSimulationsEstimate) {
    EvolutionRule fixed{EvolutionRule::Method::Fixed, 2.5e5, 0};
    EXPECT_EQ(estimateRemainingSimulations(fixed, 2.5e5, 2.5e5, 1e6), 4);
    EXPECT_EQ(estimateRemainingSimulations(fixed, 2.5e5, 2.5e5, 1.1e6), 5);
    EvolutionRule none{EvolutionRule::Method::None, 0, 0};
    EXPECT_EQ(estimateRemainingSimulations(none, 0, 5e6, 0), 0);
    EvolutionRule variable{EvolutionRule::Method::Variable, 0, 0.005};
    EXPECT_EQ(estimateRemainingSimulations(variable, 5e3, 1e4, 1e6 - 1e4), 6);
    EXPECT_EQ(estimateRemainingSimulations(variable, 1e4, 1e4, 1e5), 10);  // r = 1: remaining / last
}

}  // namespace kneewear
