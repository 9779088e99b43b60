// A known dent measured (scan_measure.h): a rigid sphere's cap pressed into a
// flat plate, R = 20 mm, h = 0.2 mm, scanned every 0.1 mm and tilted and
// lifted off the plate's frame. Its measured volume is the cap's,
// V = pi h^2 (3R - h) / 3 (a spherical cap's volume), and its depth h, within
// 1 %; its area the cap's footprint pi (2 R h - h^2) within 5 % (whole
// elements at the rim); the registration says the plate does not fix its
// slide.
#include "measure/scan_measure.h"

#include <gtest/gtest.h>

#include "measure/scan_points.h"
#include "mesh/mesh_generators.h"

namespace kneewear {
namespace {

TEST(ScanMeasure, ASphericalDentMeasuresToTheCapsClosedForm) {
    const double R = 0.02, h = 0.2e-3, size = 0.016, step = 0.25e-3;
    const SurfaceMesh plate = makeRectangleMesh(size, size, static_cast<int>(std::round(size / step)),
                                                static_cast<int>(std::round(size / step)));
    const ContactRegions regions = ContactRegions::splitByPlane(plate, SimTK::Vec3(0), SimTK::UnitVec3(0, 1, 0), "a", "b");
    // The dented plate, scanned: the sphere's centre at (0, 0, R - h).
    std::vector<SimTK::Vec3> scan = sampleTriangles(plate.vertices, plate.triangles, 0.1e-3);
    const SimTK::Transform X_SR(SimTK::Rotation(0.01, SimTK::XAxis), SimTK::Vec3(0, 0, 0.5e-3));  // a scan off the frame
    for (SimTK::Vec3& p : scan) {
        const double r2 = p[0] * p[0] + p[1] * p[1];
        if (r2 < R * R) p[2] = std::min(0.0, (R - h) - std::sqrt(R * R - r2));
        p = X_SR * p;
    }
    ScanMeasureOptions options;
    options.detectionThreshold = 1e-6;
    const ScanMeasure m = measureScan(plate, regions, scan, options);
    const double volume = SimTK::Pi * h * h * (3 * R - h) / 3, area = SimTK::Pi * (2 * R * h - h * h);
    EXPECT_NEAR(m.measures.back().damageVolume, volume, 0.01 * volume);
    EXPECT_NEAR(m.measures.back().damageDepth, h, 0.01 * h);
    // The area counts whole elements: those the rim crosses make it +-(rim length x half an element), 4 % here.
    EXPECT_NEAR(m.measures.back().damageArea, area, 0.05 * area);
    // The dent straddles y = 0: half in each region.
    EXPECT_NEAR(m.measures[0].damageVolume, volume / 2, 0.01 * volume);
    EXPECT_EQ(m.elementsWithData.back(), plate.getNumElements());
    EXPECT_FALSE(m.registration.warnings.empty());  // the plate's slide
}

}  // namespace
}  // namespace kneewear
