// LawCurve (damage/law_curve.h): each form against its formula, the table's
// interpolation and end holds, and the checks that keep a curve a rate.
#include "damage/law_curve.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace kneewear {
namespace {

TEST(LawCurve, TableInterpolatesLinearlyAndHoldsItsEnds) {
    LawCurve t;
    t.form = LawCurve::Form::Table;
    t.x = {0.0, 0.1, 0.3};
    t.y = {1.0, 3.0, 2.0};
    EXPECT_DOUBLE_EQ(t.calcValue(0.05), 2.0);
    EXPECT_DOUBLE_EQ(t.calcValue(0.2), 2.5);
    EXPECT_DOUBLE_EQ(t.calcValue(0.1), 3.0);
    EXPECT_EQ(t.calcValue(-1.0), 1.0);
    EXPECT_EQ(t.calcValue(0.5), 2.0);
}

TEST(LawCurve, ClosedFormsFollowTheirFormulas) {
    LawCurve lin;
    lin.a = 2e-16, lin.b = 4e-16;
    EXPECT_DOUBLE_EQ(lin.calcValue(0.25), 3e-16);

    LawCurve pow;
    pow.form = LawCurve::Form::Power, pow.a = 5.0, pow.b = 0.5, pow.xRef = 4.0;
    EXPECT_DOUBLE_EQ(pow.calcValue(9.0), 5.0 * 1.5);
    EXPECT_THROW(pow.calcValue(-1.0), std::domain_error);

    LawCurve sat;
    sat.form = LawCurve::Form::Saturating, sat.a = 1.0, sat.c = 3.0, sat.s = 0.1;
    EXPECT_EQ(sat.calcValue(0.0), 1.0);
    EXPECT_DOUBLE_EQ(sat.calcValue(0.1), 1.0 + 2.0 * (1 - std::exp(-1.0)));
    EXPECT_NEAR(sat.calcValue(10.0), 3.0, 1e-12);
}

TEST(LawCurve, ValidateRefusesCurvesThatAreNotRates) {
    LawCurve falling;  // 1 - 4 x: negative at CS = 0.5
    falling.a = 1, falling.b = -4;
    EXPECT_THROW(falling.validate("k", 0, 0.5), std::invalid_argument);
    EXPECT_NO_THROW(falling.validate("k", 0, 0.25));

    LawCurve diverging;  // x^-1 is infinite at x = 0
    diverging.form = LawCurve::Form::Power, diverging.a = 1, diverging.b = -1;
    EXPECT_THROW(diverging.validate("g", 0, 1), std::invalid_argument);

    LawCurve unordered;
    unordered.form = LawCurve::Form::Table, unordered.x = {0.2, 0.1}, unordered.y = {1, 1};
    EXPECT_THROW(unordered.validate("k", 0, 0.5), std::invalid_argument);
    unordered.x = {0.1, 0.2}, unordered.y = {1};
    EXPECT_THROW(unordered.validate("k", 0, 0.5), std::invalid_argument);
    unordered.y = {1, -1};
    EXPECT_THROW(unordered.validate("k", 0, 0.5), std::invalid_argument);
}

}  // namespace
}  // namespace kneewear
