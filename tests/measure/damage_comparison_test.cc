// Prediction against measurement per region (damage_comparison.h), on a
// plate of four 1 mm^2 elements, two per region, with the numbers worked by
// hand; unscanned elements count for neither.
#include "measure/damage_comparison.h"

#include <gtest/gtest.h>

#include <cmath>

namespace kneewear {
namespace {

// Four right triangles of 2 mm x 1 mm legs (1 mm^2 each), 2 mm apart along
// x: elements 0, 1 at y < 0 (region "a"), 2, 3 at y > 0 ("b").
SurfaceMesh makePlate() {
    std::vector<SimTK::Vec3> v;
    std::vector<std::array<int, 3>> t;
    for (int k = 0; k < 4; ++k) {
        const double x = 2e-3 * k, y = k < 2 ? -1e-3 : 1e-3;
        const int b = static_cast<int>(v.size());
        v.insert(v.end(), {{x, y, 0}, {x + 2e-3, y, 0}, {x, y + (k < 2 ? -1e-3 : 1e-3), 0}});
        t.push_back(k < 2 ? std::array<int, 3>{b, b + 2, b + 1} : std::array<int, 3>{b, b + 1, b + 2});
    }
    return buildSurfaceMesh(v, t, "plate");
}

TEST(DamageComparison, ErrorsMaximaAndDeviationAsWorkedByHand) {
    const SurfaceMesh plate = makePlate();
    const ContactRegions regions = ContactRegions::splitByPlane(plate, SimTK::Vec3(0), SimTK::UnitVec3(0, 1, 0), "a", "b");
    // Depths (m): region a predicted 0.10 and 0.02 mm, measured 0.08 and 0.03;
    // region b predicted 0.2 and 0, measured 0.25 and (unscanned) 0.5.
    const std::vector<double> p = {0.10e-3, 0.02e-3, 0.2e-3, 0}, m = {0.08e-3, 0.03e-3, 0.25e-3, 0.5e-3};
    const std::vector<char> has = {1, 1, 1, 0};
    const std::vector<RegionComparison> c = compareDamage(plate, regions, p, m, has, 0.025e-3);
    ASSERT_EQ(c.size(), 3u);
    EXPECT_NEAR(c[0].predictedDepth, 0.10e-3, 1e-15);
    EXPECT_NEAR(c[0].depthErrorPercent, 25, 1e-9);  // (0.10 - 0.08) / 0.08
    // Over 0.025 mm: predicted one element (1 mm^2), measured two (2 mm^2).
    EXPECT_NEAR(c[0].predictedArea, 1e-6, 1e-15);
    EXPECT_NEAR(c[0].measuredArea, 2e-6, 1e-15);
    EXPECT_NEAR(c[0].areaErrorPercent, -50, 1e-9);
    EXPECT_NEAR(c[0].predictedVolume, 0.12e-9, 1e-20);
    // Both maxima on element 0.
    EXPECT_NEAR(c[0].maximaDistance, 0, 1e-15);
    // Deviations -0.02 and +0.01 mm over equal areas: RMS sqrt((4 + 1) / 2) 0.01 mm.
    EXPECT_NEAR(c[0].deviationRms, std::sqrt(2.5) * 1e-5, 1e-15);
    // Region b: only element 2 is scanned; element 3's 0.5 mm counts for neither.
    EXPECT_EQ(c[1].elementsCompared, 1);
    EXPECT_NEAR(c[1].measuredDepth, 0.25e-3, 1e-15);
    EXPECT_NEAR(c[1].depthErrorPercent, -20, 1e-9);
    // The total's maxima: predicted element 2 (0.2 mm), measured element 2 (0.25 mm).
    EXPECT_EQ(c[2].elementsCompared, 3);
    EXPECT_NEAR((c[2].predictedMaximum - plate.centroids[2]).norm(), 0, 1e-15);
    EXPECT_THROW(compareDamage(plate, regions, p, {0}, has, 0), std::invalid_argument);
}

TEST(DamageComparison, MaximaApartAreTheirCentroidsDistance) {
    const SurfaceMesh plate = makePlate();
    const ContactRegions regions = ContactRegions::splitByPlane(plate, SimTK::Vec3(0), SimTK::UnitVec3(0, 1, 0), "a", "b");
    const std::vector<RegionComparison> c =
        compareDamage(plate, regions, {0.1e-3, 0, 0, 0}, {0, 0.1e-3, 0, 0}, {1, 1, 1, 1}, 1e-5);
    EXPECT_NEAR(c[0].maximaDistance, (plate.centroids[0] - plate.centroids[1]).norm(), 1e-15);
    EXPECT_NEAR(c[0].maximaDistance, 2e-3, 1e-15);  // the rectangles' halves 2 mm apart along x
}

}  // namespace
}  // namespace kneewear
