// Weighed wear (gravimetric.h): three inserts per weighing give their mean
// and sample SD, the soak correction adds to the loss, mass becomes volume by
// the density; a file with both or neither loss column is refused.
#include "measure/gravimetric.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/test_helpers.h"

namespace kneewear {
namespace {

using testing::expectInputError;
using testing::writeTestFile;

TEST(Gravimetric, MeanAndSdPerWeighingWithTheSoakCorrection) {
    const std::string f = writeTestFile("w.csv", "cycles_Mc,insert,mass_loss_mg,soak_correction_mg\n"
                                                 "1,1,9,1\n1,2,11,1\n1,3,13,1\n2,1,30,0\n");
    const std::vector<WeighedWear> w = readWeighedWear(f, 1000);  // 1 mg is 1 mm^3 at 1000 kg/m^3
    ASSERT_EQ(w.size(), 2u);
    EXPECT_EQ(w[0].cycles, 1e6);
    EXPECT_EQ(w[0].inserts, 3);
    EXPECT_NEAR(w[0].meanVolume, 12e-9, 1e-20);  // (10 + 12 + 14) / 3 mm^3
    EXPECT_NEAR(w[0].sdVolume, 2e-9, 1e-20);     // sample SD of 10, 12, 14
    EXPECT_NEAR(w[1].meanVolume, 30e-9, 1e-20);
    EXPECT_EQ(w[1].sdVolume, 0);
    const std::vector<WeighedWear> v = readWeighedWear(writeTestFile("v.csv", "cycles_Mc,volume_loss_mm3\n0.5,4.2\n"), 943);
    EXPECT_NEAR(v[0].meanVolume, 4.2e-9, 1e-20);
    expectInputError([&] { readWeighedWear(writeTestFile("b.csv", "cycles_Mc,mass_loss_mg,volume_loss_mm3\n1,2,3\n"), 943); },
                     {"b.csv", "both mass_loss_mg and volume_loss_mm3"});
    expectInputError([&] { readWeighedWear(writeTestFile("n.csv", "cycles,mass_loss_mg\n1,2\n"), 943); },
                     {"n.csv", "no column 'cycles_Mc'"});
}

}  // namespace
}  // namespace kneewear
