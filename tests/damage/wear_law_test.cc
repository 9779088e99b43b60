// Wear laws (damage/wear_law.h) on hand-built cycle loadings: a k(CS) law
// with constant k is the constant-k Archard law bit for bit; k(CS) and the
// pressure multiplier follow their formulas; the area law's depth per cycle
// is C(CS) times the sliding distance in contact, whatever the pressure.
#include "damage/wear_law.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "damage/damage_analysis.h"

namespace kneewear {
namespace {

// Adds one frame of sliding to element e the way calcCycleLoading does.
void addFrame(CycleLoading& L, int e, double p, double distance, double angle) {
    const SlidingStep st{p, distance, std::cos(angle), std::sin(angle)};
    L.archardIntegral[e] += p * distance;
    L.slidingDistance[e] += distance;
    L.crossShear[e].add(p * distance, st.d1, st.d2);
    L.sliding[e].push_back(st);
}

// Element 0 reciprocates (CS 0), element 1 walks a square (CS 0.5 by
// distance, 0.5 by work at equal pressure), element 2 a 3:1 rectangle at
// varying pressure (CS = 1/4 by distance), element 3 never slides.
CycleLoading makeLoading() {
    CycleLoading L;
    L.cycleDuration = 1;
    const int n = 4;
    L.archardIntegral.assign(n, 0.0), L.meanPressure.assign(n, 1e6), L.crossShear.assign(n, {});
    L.slidingDistance.assign(n, 0.0), L.sliding.assign(n, {});
    for (int i = 0; i < 6; ++i) addFrame(L, 0, 4e6 + 1e5 * i, 2e-3, i % 2 ? M_PI : 0);
    for (int i = 0; i < 4; ++i) addFrame(L, 1, 5e6, 1e-3, i * M_PI / 2);
    for (int i = 0; i < 4; ++i) addFrame(L, 2, 1e6 * (2 + i), i % 2 ? 1e-3 : 3e-3, i * M_PI / 2);
    return L;
}

LawCurve linear(double a, double b) {
    LawCurve c;
    c.a = a, c.b = b;
    return c;
}

TEST(CrossShearArchardWear, ConstantFactorIsTheConstantArchardLawBitForBit) {
    const CycleLoading L = makeLoading();
    const double k = 2.59e-16;
    DamageLaws constant, crossShear;
    constant.wearFactor = k;
    crossShear.wearLaw = std::make_shared<CrossShearArchardWear>(linear(k, 0), std::nullopt,
                                                                 CrossShearConvention::WorkWeightedTensor);
    const std::vector<double> h(4, 6e-3);
    const DamageState a = calcDamageCandidate(DamageState(4), L, 123456.0, constant, h);
    const DamageState b = calcDamageCandidate(DamageState(4), L, 123456.0, crossShear, h);
    for (int e = 0; e < 4; ++e) {
        EXPECT_EQ(a.wearDepth[e], b.wearDepth[e]) << e;
        EXPECT_EQ(a.creepDepth[e], b.creepDepth[e]) << e;
    }
    EXPECT_GT(a.wearDepth[0], 0);
}

TEST(CrossShearArchardWear, FactorFollowsCrossShearAndPressureMultiplier) {
    const CycleLoading L = makeLoading();
    const double k0 = 1e-16, k1 = 8e-16;
    std::vector<double> factor, integral;
    CrossShearArchardWear byDistance(linear(k0, k1), std::nullopt, CrossShearConvention::DistanceSplit);
    byDistance.calcWearRates(L, factor, integral);
    EXPECT_NEAR(factor[0], k0, 1e-30);
    EXPECT_NEAR(factor[1], k0 + 0.5 * k1, 1e-28);
    EXPECT_NEAR(factor[2], k0 + 0.25 * k1, 1e-28);
    EXPECT_EQ(factor[3], k0);
    for (int e = 0; e < 4; ++e) EXPECT_EQ(integral[e], L.archardIntegral[e]);

    // g(p) = (p / 4 MPa)^-0.5: each frame's work scaled by its own pressure.
    LawCurve g;
    g.form = LawCurve::Form::Power, g.a = 1, g.b = -0.5, g.xRef = 4e6;
    CrossShearArchardWear withPressure(linear(k0, k1), g, CrossShearConvention::WorkWeightedTensor);
    withPressure.calcWearRates(L, factor, integral);
    double expected = 0;
    for (int i = 0; i < 4; ++i) {
        const double p = 1e6 * (2 + i);
        expected += std::sqrt(4e6 / p) * p * (i % 2 ? 1e-3 : 3e-3);
    }
    EXPECT_NEAR(integral[2], expected, 1e-12 * expected);
    EXPECT_EQ(integral[3], 0.0);
}

TEST(CrossShearAreaWear, DepthPerCycleIsTheCoefficientTimesTheDistanceSlid) {
    const CycleLoading L = makeLoading();
    LawCurve C;
    C.form = LawCurve::Form::Table, C.x = {0, 0.5}, C.y = {1e-10, 5e-10};
    DamageLaws laws;
    laws.creepEnabled = false;
    laws.wearLaw = std::make_shared<CrossShearAreaWear>(C, CrossShearConvention::DistanceSplit);
    const double N = 1e6;
    const DamageState d = calcDamageCandidate(DamageState(4), L, N, laws, std::vector<double>(4, 6e-3));
    EXPECT_NEAR(d.wearDepth[0], 1e-10 * N * 12e-3, 1e-14 * d.wearDepth[0]);
    EXPECT_NEAR(d.wearDepth[1], 5e-10 * N * 4e-3, 1e-14 * d.wearDepth[1]);
    EXPECT_NEAR(d.wearDepth[2], 3e-10 * N * 8e-3, 1e-14 * d.wearDepth[2]);
    EXPECT_EQ(d.wearDepth[3], 0.0);

    // Independent of pressure: ten times the pressures, the same depths.
    CycleLoading heavy = makeLoading();
    for (auto& steps : heavy.sliding)
        for (SlidingStep& st : steps) st.pressure *= 10;
    for (double& w : heavy.archardIntegral) w *= 10;
    const DamageState dh = calcDamageCandidate(DamageState(4), heavy, N, laws, std::vector<double>(4, 6e-3));
    for (int e = 0; e < 4; ++e) EXPECT_EQ(dh.wearDepth[e], d.wearDepth[e]) << e;
}

TEST(WearLaws, RefuseCurvesThatAreNotRatesOnCrossShearsDomain) {
    EXPECT_THROW(CrossShearArchardWear(linear(1e-16, -1e-15), std::nullopt, CrossShearConvention::WorkWeightedTensor),
                 std::invalid_argument);
    EXPECT_THROW(CrossShearAreaWear(linear(-1e-10, 0), CrossShearConvention::WorkWeightedTensor),
                 std::invalid_argument);
}

}  // namespace
}  // namespace kneewear
