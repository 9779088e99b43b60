#include "damage/creep.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "units/units.h"

namespace kneewear {

TEST(LeePienkowskiCreep, HandComputedAgainstPaperUnits) {
    // E5 in paper units: T = 1 s = 1/60 min, N = 1e6, pbar = 5 MPa:
    // (3.491e-3 + 7.966e-4 (log10(1e6 / 60) - 4)) * 5 = 0.018339...
    const double paper = (3.491e-3 + 7.966e-4 * (std::log10(1e6 / 60.0) - 4)) * 5;
    const LeePienkowskiCreep law;
    EXPECT_NEAR(calcCreepStrain(law, 1.0 * 1e6, pascalsFromMegapascals(5)), paper, 1e-15);
    // E5's shape, independent of its constants' arithmetic: linear in pbar,
    // and C2 pbar more strain per decade of time.
    const double p = pascalsFromMegapascals(5);
    EXPECT_NEAR(calcCreepStrain(law, 1e6, 2 * p), 2 * calcCreepStrain(law, 1e6, p), 1e-15);
    EXPECT_NEAR(calcCreepStrain(law, 1e7, p) - calcCreepStrain(law, 1e6, p), 7.966e-4 * 5, 1e-15);
}

TEST(LeePienkowskiCreep, ClampedAtShortTimes) {
    const LeePienkowskiCreep law;
    // Bracket zero at log10(t / t_ref) = -C1/C2: t0 = 6e5 * 10^(-4.3824) s = 24.8 s.
    const double t0 = law.referenceTime * std::pow(10.0, -law.c1 / law.c2);
    EXPECT_NEAR(t0, 24.8, 0.1);
    EXPECT_EQ(calcCreepStrain(law, 0.99 * t0, 5e6), 0);
    EXPECT_GT(calcCreepStrain(law, 1.01 * t0, 5e6), 0);
    EXPECT_EQ(calcCreepStrain(law, 0, 5e6), 0);
    EXPECT_EQ(calcCreepStrain(law, -1, 5e6), 0);
}

TEST(LeePienkowskiCreep, LinearInPressureLogarithmicInTime) {
    const LeePienkowskiCreep law;
    EXPECT_DOUBLE_EQ(calcCreepStrain(law, 1e6, 6e6), 2 * calcCreepStrain(law, 1e6, 3e6));
    // One decade of time adds C2 * pbar.
    EXPECT_NEAR(calcCreepStrain(law, 1e7, 4e6) - calcCreepStrain(law, 1e6, 4e6), law.c2 * 4e6, 1e-15);
}

// A table sampled from the fit where its bracket is positive reproduces it:
// the fit is linear in log10 t and in p, as the table's interpolation is.
TEST(TabulatedCreep, ReproducesTheFitItWasSampledFrom) {
    const LeePienkowskiCreep fit;
    TabulatedCreep table;
    table.time = {1e3, 1e4, 1e5, 1e6};
    table.pressure = {2e6, 10e6, 20e6};
    for (double t : table.time) {
        table.strain.emplace_back();
        for (double p : table.pressure) table.strain.back().push_back(calcCreepStrain(fit, t, p));
    }
    ASSERT_NO_THROW(table.validate());
    for (double t : {1e3, 3.3e3, 2e5, 1e6, 5e6, 3e7})       // inside and past the last time
        for (double p : {2e6, 4.5e6, 13e6, 20e6, 31e6}) {   // inside and past the last pressure
            const double expected = calcCreepStrain(fit, t, p);
            EXPECT_NEAR(calcCreepStrain(table, t, p), expected, 1e-12 * expected) << t << " s, " << p << " Pa";
        }
    // Below the table: proportional to t / t_0 and to p / p_0; nothing without time or load.
    EXPECT_NEAR(calcCreepStrain(table, 250, 10e6), 0.25 * calcCreepStrain(fit, 1e3, 10e6), 1e-15);
    EXPECT_NEAR(calcCreepStrain(table, 1e4, 1e6), 0.5 * calcCreepStrain(fit, 1e4, 2e6), 1e-15);
    EXPECT_EQ(calcCreepStrain(table, 0, 10e6), 0.0);
    EXPECT_EQ(calcCreepStrain(table, 1e4, 0), 0.0);
}

TEST(TabulatedCreep, ValidateNamesTheBadEntry) {
    TabulatedCreep t;
    t.time = {1e3, 1e4};
    t.pressure = {5e6};
    t.strain = {{0.001}, {0.002}};
    EXPECT_NO_THROW(t.validate());
    t.time = {1e4, 1e3};
    EXPECT_THROW(t.validate(), std::invalid_argument);
    t.time = {1e3, 1e4};
    t.strain = {{0.001}, {0.002, 0.003}};
    EXPECT_THROW(t.validate(), std::invalid_argument);
    t.strain = {{0.001}, {-0.002}};
    EXPECT_THROW(t.validate(), std::invalid_argument);
}

}  // namespace kneewear
