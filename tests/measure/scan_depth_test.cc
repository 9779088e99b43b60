// Depths measured from an aligned scan (scan_depth.h): a known scar comes
// back within 0.005 mm where the scan covers it; a scatter of 5 um SD does
// not become damage at the 0.01 mm threshold (one nearest point per element
// would: 2.3 % of points lie over 2 SD); elements the scan does not cover
// have no data.
#include "measure/scan_depth.h"

#include <gtest/gtest.h>

#include "measure/point_index.h"
#include "scan_test_fixture.h"

namespace kneewear {
namespace {

TEST(ScanDepth, AKnownScarComesBackAndScatterIsNoDamage) {
    const SurfaceMesh reference = testing::loadDefaultInsert();
    const double depth = 0.3e-3, noiseSd = 5e-6, threshold = 1e-5;
    const std::vector<SimTK::Vec3> scan = testing::makeWornScan(reference, depth, 0.25e-3, noiseSd, SimTK::Transform());
    const ScanDepths d = calcScanDepths(reference, scan);
    double worst = 0, deepest = 0;
    int falseDamage = 0, nearestFalseDamage = 0, missing = 0;
    const PointIndex index(scan);
    for (int e = 0; e < reference.getNumElements(); ++e) {
        if (!d.hasData[e]) {
            ++missing;
            continue;
        }
        const double truth = testing::calcElementScarDepth(reference, e, depth);
        worst = std::max(worst, std::abs(d.depth[e] - truth));
        deepest = std::max(deepest, d.depth[e]);
        if (truth == 0 && d.depth[e] > threshold) ++falseDamage;
        // One scan point per element, the nearest: its scatter alone.
        const SimTK::Vec3& p = scan[index.findNearest(reference.centroids[e]).first];
        if (truth == 0 && ~reference.normals[e] * (reference.centroids[e] - p) > threshold) ++nearestFalseDamage;
    }
    EXPECT_LT(missing, reference.getNumElements() / 100);  // the rim's elements only
    EXPECT_LT(worst, 5e-6);
    EXPECT_NEAR(deepest, depth, 5e-6);
    EXPECT_EQ(falseDamage, 0);
    EXPECT_GT(nearestFalseDamage, 0);
}

TEST(ScanDepth, ElementsTheScanDoesNotCoverHaveNoData) {
    const SurfaceMesh reference = testing::loadDefaultInsert();
    std::vector<SimTK::Vec3> half;  // the medial half (y < 0) only
    for (const SimTK::Vec3& p : testing::makeWornScan(reference, 0, 0.25e-3, 0, SimTK::Transform()))
        if (p[1] < 0) half.push_back(p);
    const ScanDepths d = calcScanDepths(reference, half);
    for (int e = 0; e < reference.getNumElements(); ++e) {
        const double y = reference.centroids[e][1];
        if (y > 1e-3) {
            EXPECT_FALSE(d.hasData[e]) << "element " << e << " at y " << y;
        }
        if (y < -1e-3 && d.hasData[e]) {
            EXPECT_NEAR(d.depth[e], 0, 1e-6);
        }
    }
}

}  // namespace
}  // namespace kneewear
