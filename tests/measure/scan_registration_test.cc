// Registration of a scan onto its reference (scan_registration.h): a worn,
// scattered scan in a frame of its own comes back onto the reference on its
// unworn regions; without leaving the scars out it would not; a surface that
// does not fix every direction is warned of.
#include "measure/scan_registration.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "mesh/mesh_generators.h"
#include "scan_test_fixture.h"

namespace kneewear {
namespace {

const double kDeg = SimTK::Pi / 180;

// How far the reference's surface lies off itself (m, RMS along its normals)
// when moved by the error between two alignments. The dished condyles are
// nearly surfaces of revolution about one medial-lateral axis, so a turn
// about it slides the surface along itself: that error is not one of depth.
double calcSurfaceError(const SurfaceMesh& reference, const SimTK::Transform& a, const SimTK::Transform& b) {
    const SimTK::Transform d = a * ~b;
    double sum = 0;
    for (int e = 0; e < reference.getNumElements(); ++e) {
        const double off = ~reference.normals[e] * (d * reference.centroids[e] - reference.centroids[e]);
        sum += off * off / reference.getNumElements();
    }
    return std::sqrt(sum);
}

const SimTK::Transform kX_RS(SimTK::Rotation(SimTK::BodyRotationSequence, 4 * kDeg, SimTK::XAxis, -3 * kDeg,
                                             SimTK::YAxis, 6 * kDeg, SimTK::ZAxis),
                             SimTK::Vec3(0.003, -0.002, 0.0015));

TEST(ScanRegistration, AWornScatteredScanInAFrameOfItsOwnComesBack) {
    const SurfaceMesh reference = testing::loadDefaultInsert();
    const std::vector<SimTK::Vec3> scan = testing::makeWornScan(reference, 0.3e-3, 0.25e-3, 5e-6, kX_RS);
    const ScanRegistration r = registerScan(reference, scan);
    EXPECT_LT(calcSurfaceError(reference, r.X_RS, kX_RS), 1e-6) << r.start;  // a tenth of the detection threshold
    // The scatter is 5 um SD along z, a little less along tilted normals, and trimmed.
    EXPECT_GT(r.rmsUnworn, 3e-6);
    EXPECT_LT(r.rmsUnworn, 5e-6);
    EXPECT_GT(r.numDeep, 0);
    // The generated insert is symmetric under a half turn about z: said, and the scan as it came kept.
    ASSERT_EQ(r.warnings.size(), 1u);
    EXPECT_NE(r.warnings[0].find("fits nearly as well from another start"), std::string::npos) << r.warnings[0];
    EXPECT_NE(r.warnings[0].find("turned 180 deg"), std::string::npos) << r.warnings[0];
    EXPECT_GT(r.conditionNumber, 1e3);  // that near-symmetry, reported
    EXPECT_LT(r.conditionNumber, 1e6);
}

TEST(ScanRegistration, TheScarsLeftInWouldPullTheAlignment) {
    const SurfaceMesh reference = testing::loadDefaultInsert();
    const std::vector<SimTK::Vec3> scan = testing::makeWornScan(reference, 0.3e-3, 0.25e-3, 0, kX_RS);
    RegistrationOptions everything;
    everything.depthThreshold = 1;  // no point is deep
    everything.clipSds = 1e9;
    const double kept = calcSurfaceError(reference, registerScan(reference, scan).X_RS, kX_RS);
    const double pulled = calcSurfaceError(reference, registerScan(reference, scan, everything).X_RS, kX_RS);
    EXPECT_LT(kept, 0.1e-6);
    EXPECT_GT(pulled, 5e-6);  // the scars drag the surface down into them
}

TEST(ScanRegistration, AFlatSurfaceDoesNotFixTheAlignmentAndSaysSo) {
    // A 40 mm square plate: nothing fixes the slide in its plane or the turn about its normal.
    const SurfaceMesh plate = makeRectangleMesh(0.04, 0.04, 40, 40);
    const ScanRegistration r = registerScan(plate, sampleTriangles(plate.vertices, plate.triangles, 0.5e-3));
    EXPECT_GT(r.conditionNumber, 1e6);
    EXPECT_TRUE(std::any_of(r.warnings.begin(), r.warnings.end(),
                            [](const std::string& w) { return w.find("barely fix the alignment") != std::string::npos; }));
}

TEST(ScanRegistration, AScanOfSomethingElseIsRefused) {
    const SurfaceMesh reference = testing::loadDefaultInsert();
    std::vector<SimTK::Vec3> far;
    for (int i = 0; i < 500; ++i) far.emplace_back(1 + 1e-3 * i, 1, 1);  // a line a metre away, 0.5 m long
    EXPECT_THROW(registerScan(reference, far), std::invalid_argument);
}

}  // namespace
}  // namespace kneewear
