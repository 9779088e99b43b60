// Predicted against measured kinematics (run/kinematics_comparison.h): the
// RMS and the largest difference of each column with a measured_ twin.
#include "run/kinematics_comparison.h"

#include <gtest/gtest.h>

#include <cmath>

namespace kneewear {

TEST(KinematicsComparison, EachColumnWithAMeasuredTwinGetsItsRmsAndLargestDifference) {
    WaveformTable frames;
    frames.columns = {"time", "vv_deg", "axial_load_N", "measured_vv_deg", "measured_ml_mm"};
    frames.data = {{0, 0.5}, {1.0, 2.0}, {100, 200}, {0.0, 5.0}, {0.1, 0.2}};
    const nlohmann::json c = compareMeasuredKinematics(frames);
    ASSERT_EQ(c.size(), 1u);  // ml_mm has no predicted column, axial_load_N no measured one
    // Differences 1 and -3: RMS sqrt((1 + 9) / 2), largest 3.
    EXPECT_NEAR(c["vv_deg"]["rms"].get<double>(), std::sqrt(5.0), 1e-15);
    EXPECT_EQ(c["vv_deg"]["max_abs"].get<double>(), 3.0);
    frames.columns = {"time", "vv_deg", "axial_load_N", "vv_deg_measured", "ml_mm"};
    EXPECT_TRUE(compareMeasuredKinematics(frames).is_null());
}

}  // namespace kneewear
