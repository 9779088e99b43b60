// Scans as points (scan_points.h): a triangle is sampled n^2 times, evenly
// (the samples' mean is its centroid); text rows and PLY points are read in
// their unit, with the file and line named for a bad row.
#include "measure/scan_points.h"

#include <gtest/gtest.h>

#include "common/test_helpers.h"

namespace kneewear {
namespace {

using testing::expectInputError;
using testing::writeTestFile;

TEST(ScanPoints, ATriangleIsSampledEvenlyAtTheSpacing) {
    const std::vector<SimTK::Vec3> v = {{0, 0, 0}, {1e-3, 0, 0}, {0, 1e-3, 0}};
    const std::vector<SimTK::Vec3> p = sampleTriangles(v, {{0, 1, 2}}, 0.25e-3);
    const int n = 6;  // ceil(sqrt(2) mm / 0.25 mm)
    ASSERT_EQ(static_cast<int>(p.size()), n * n);
    SimTK::Vec3 mean(0);
    for (const SimTK::Vec3& q : p) {
        EXPECT_GT(q[0], 0);
        EXPECT_GT(q[1], 0);
        EXPECT_LT(q[0] + q[1], 1e-3);
        mean += q / static_cast<double>(p.size());
    }
    EXPECT_NEAR((mean - SimTK::Vec3(1e-3 / 3, 1e-3 / 3, 0)).norm(), 0, 1e-15);
}

TEST(ScanPoints, TextRowsAndPlyPointsAreReadInTheirUnit) {
    const std::string csv = writeTestFile("cmm.csv", "# CMM export\nx_mm,y_mm,z_mm,deviation\n1,2,3,0.1\n4;5;6\n\n7\t8\t9\n");
    const ScanPoints s = loadScanPoints(csv, LengthUnit::Millimetre, 1e-3);
    ASSERT_EQ(s.points.size(), 3u);
    EXPECT_FALSE(s.fromMesh);
    EXPECT_NEAR((s.points[1] - SimTK::Vec3(4e-3, 5e-3, 6e-3)).norm(), 0, 1e-18);
    const std::string ply = writeTestFile("points.ply",
                                          "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                          "property float z\nend_header\n0.01 0 0\n0 0.02 0\n0 0 0.03\n");
    const ScanPoints q = loadScanPoints(ply, LengthUnit::Metre, 1e-3);
    ASSERT_EQ(q.points.size(), 3u);
    EXPECT_NEAR(q.points[2][2], 0.03, 1e-7);
    expectInputError([&] { loadScanPoints(writeTestFile("bad.xyz", "1 2 3\n4 five 6\n"), LengthUnit::Millimetre, 1e-3); },
                     {"bad.xyz:2", "not a row of three numbers"});
    expectInputError([&] { loadScanPoints(writeTestFile("scan.vtp", "<VTKFile/>"), LengthUnit::Millimetre, 1e-3); },
                     {"scan.vtp", "not a scan format", ".xyz"});
}

}  // namespace
}  // namespace kneewear
