#include "evolution/evolution_rule.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace kneewear {
namespace {

struct Case {
    DamageState state{2};
    CycleLoading loading{1.0, {2e5, 1e5}, {5e6, 2e6}};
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
