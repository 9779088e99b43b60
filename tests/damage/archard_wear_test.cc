#include "damage/archard_wear.h"

#include <gtest/gtest.h>

#include "units/units.h"

namespace kneewear {

TEST(Archard1953Wear, HandComputedDepthInBothUnitSystems) {
    // k = 2.59e-7 mm^3/(N m), p = 10 MPa over 0.05 m of sliding:
    // paper units: 2.59e-7 * 10 * 0.05 = 1.295e-7 mm; SI: 1.295e-10 m.
    const double k = wearFactorSiFromMm3PerNm(2.59e-7);
    const double depth = calcArchardWearDepth(k, pascalsFromMegapascals(10) * 0.05);
    EXPECT_NEAR(depth, 1.295e-10, 1e-24);
    EXPECT_NEAR(millimetresFromMetres(depth), 2.59e-7 * 10 * 0.05, 1e-21);
    // Linear in k and in the pressure-distance integral.
    EXPECT_DOUBLE_EQ(calcArchardWearDepth(2 * k, 3.0), 2 * calcArchardWearDepth(k, 3.0));
    EXPECT_EQ(calcArchardWearDepth(k, 0), 0);
}

}  // namespace kneewear
