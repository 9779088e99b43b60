#include "mesh/layer_thickness.h"

#include <gtest/gtest.h>

#include "common/input_error.h"
#include "common/test_helpers.h"
#include "mesh/closed_solid.h"
#include "mesh/implant_geometry.h"
#include "mesh/mesh_generators.h"

namespace kneewear {
namespace {

// A plane backing "underside.stl", x by y (m), at height z (m).
SurfaceMesh makeFlatBacking(double x, double y, double z) {
    const SurfaceMesh plane = makeRectangleMesh(x, y, 2, 2);
    std::vector<SimTK::Vec3> v = plane.vertices;
    for (SimTK::Vec3& p : v) p[2] = z;
    return buildSurfaceMesh(v, plane.triangles, "underside.stl");
}

}  // namespace

TEST(LayerThickness, UniformAndInvalid) {
    const SurfaceMesh layer = makeRectangleMesh(0.01, 0.01, 3, 3);
    const std::vector<double> h = makeUniformThickness(layer, 0.006);
    ASSERT_EQ(h.size(), 18u);
    for (double v : h) EXPECT_EQ(v, 0.006);
    for (double bad : {0.0, -0.001, SimTK::NaN, SimTK::Infinity})
        EXPECT_THROW(makeUniformThickness(layer, bad), InputError) << bad;
}

TEST(LayerThickness, DistanceToInclinedBacking) {
    // Backing plane z = -h0 - s x under a flat layer: h(x) = h0 + s x exactly
    // at each centroid (the ray runs straight down the inward normal).
    const double h0 = 0.008, slope = 0.1;
    const SurfaceMesh layer = makeRectangleMesh(0.04, 0.02, 40, 10);
    SurfaceMesh backing = makeRectangleMesh(0.05, 0.03, 5, 3);
    std::vector<SimTK::Vec3> v = backing.vertices;
    for (SimTK::Vec3& p : v) p[2] = -h0 - slope * p[0];
    backing = buildSurfaceMesh(v, backing.triangles, "backing");
    const std::vector<double> h = calcThicknessToBacking(layer, backing);
    for (int e = 0; e < layer.getNumElements(); ++e)
        EXPECT_NEAR(h[e], h0 + slope * layer.centroids[e][0], 1e-15);
}

TEST(LayerThickness, MissIsAnErrorUnlessFallbackGiven) {
    const SurfaceMesh layer = makeRectangleMesh(0.04, 0.02, 8, 4);
    const SurfaceMesh backing = makeFlatBacking(0.02, 0.03, -0.006);  // covers only |x| < 10 mm
    try {
        calcThicknessToBacking(layer, backing);
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("32 of 64 elements"), std::string::npos) << what;
        EXPECT_NE(what.find("underside.stl"), std::string::npos) << what;
        EXPECT_NE(what.find("fallback"), std::string::npos) << what;
    }
    BackingThicknessOptions options;
    options.fallbackThickness = 0.007;
    const std::vector<double> h = calcThicknessToBacking(layer, backing, options);
    for (int e = 0; e < layer.getNumElements(); ++e)
        EXPECT_NEAR(h[e], std::abs(layer.centroids[e][0]) < 0.01 ? 0.006 : 0.007, 1e-15);
    options.fallbackThickness = -1;
    EXPECT_THROW(calcThicknessToBacking(layer, backing, options), InputError);
}

// Issue 38: an element thicker than the whole insert is tall (a ray along
// a tilted normal, here a 60 deg flank over a plane 6 mm below) is warned of.
TEST(LayerThickness, AThicknessBeyondTheInsertsHeightIsWarnedOf) {
    const std::vector<SimTK::Vec3> v = {{0, 0, 0}, {0.001, 0, 0}, {0, 0.001, 0.0017}};  // normal tilted ~60 deg
    const SurfaceMesh flank = buildSurfaceMesh(v, {{0, 1, 2}}, "flank.stl");
    std::vector<std::string> warnings;
    calcThicknessToBacking(flank, makeFlatBacking(0.05, 0.05, -0.006), {}, &warnings);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("than 1.25 times the insert's height along z (7.7 mm)"), std::string::npos) << warnings[0];
    warnings.clear();
    calcThicknessToBacking(makeRectangleMesh(0.01, 0.01, 2, 2), makeFlatBacking(0.05, 0.05, -0.006), {}, &warnings);
    EXPECT_TRUE(warnings.empty());
}

// Issue 36.21: a layer wound inside out (normals into the insert) is named
// as such, not as rays that miss the backing.
TEST(LayerThickness, ALayerWoundInsideOutIsNamed) {
    const SurfaceMesh up = makeRectangleMesh(0.04, 0.02, 8, 4);
    std::vector<std::array<int, 3>> flipped = up.triangles;
    for (auto& t : flipped) std::swap(t[1], t[2]);
    const SurfaceMesh layer = buildSurfaceMesh(up.vertices, flipped, "inside_out.stl");
    const SurfaceMesh backing = makeFlatBacking(0.05, 0.03, -0.006);
    testing::expectInputError([&] { calcThicknessToBacking(layer, backing); },
                              {"inside_out.stl: normals point away from the femur: 64 of the 64"});
    EXPECT_NO_THROW(calcThicknessToBacking(up, backing));
}

}  // namespace kneewear

namespace kneewear {

// Issue 12: the closed insert solid as backing gave 3,618 of 15,042 elements
// a thickness under 0.01 mm (rays stopped on the solid's own top faces).
TEST(LayerThickness, ClosedInsertSolidGivesTheThicknessOfItsUnderside) {
    const ImplantMeshes m = makeCruciateRetainingImplant({});
    const std::vector<double> open = calcThicknessToBacking(m.insertSurface, m.insertBacking);
    // The solid swept from the articular surface straight down to z = 0.
    std::vector<SimTK::Vec3> inner = m.insertSurface.vertices;
    for (SimTK::Vec3& p : inner) p[2] = 0;
    const SurfaceMesh solid = makeClosedSolid(m.insertSurface, inner);
    ASSERT_TRUE(isClosedSurface(solid));
    EXPECT_FALSE(isClosedSurface(m.insertBacking));
    std::vector<std::string> warnings;
    const std::vector<double> closed = calcThicknessToBacking(m.insertSurface, solid, {}, &warnings);
    ASSERT_EQ(closed.size(), open.size());
    // Where the inward ray ends inside the solid's footprint both agree; a
    // ray from the steep rim that leaves through a side wall is shorter.
    const CruciateRetainingImplantSpec spec;
    int inside = 0;
    for (size_t e = 0; e < open.size(); ++e) {
        const SimTK::Vec3 end = m.insertSurface.centroids[e] - open[e] * SimTK::Vec3(m.insertSurface.normals[e]);
        if (std::abs(end[0]) > spec.insertLength / 2 - 1e-4 || std::abs(end[1]) > spec.insertWidth / 2 - 1e-4) {
            EXPECT_LE(closed[e], open[e] + 1e-12) << e;
            continue;
        }
        ++inside;
        EXPECT_NEAR(closed[e], open[e], 1e-12) << e;
    }
    EXPECT_GT(inside, 0.75 * open.size());  // 79 %: the dishes' rims are steep
}

TEST(LayerThickness, FloorAndImplausiblyThinElementsAreReported) {
    // Backing z = -6 mm under x < 15 mm, z = -0.2 mm beyond (a backing that
    // nearly cuts the layer): a quarter of the elements are implausibly thin.
    const SurfaceMesh layer = makeRectangleMesh(0.04, 0.02, 40, 10);
    SurfaceMesh backing = makeRectangleMesh(0.05, 0.03, 100, 30);
    std::vector<SimTK::Vec3> v = backing.vertices;
    for (SimTK::Vec3& p : v) p[2] = p[0] < 0.0101 ? -0.006 : -0.0002;
    backing = buildSurfaceMesh(v, backing.triangles, "stepped.stl");
    std::vector<std::string> warnings;
    calcThicknessToBacking(layer, backing, {}, &warnings);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("under a tenth of the median thickness 6 mm"), std::string::npos) << warnings[0];
    BackingThicknessOptions floor;
    floor.minThickness = 0.001;
    warnings.clear();
    const std::vector<double> h = calcThicknessToBacking(layer, backing, floor, &warnings);
    int raised = 0;
    for (int e = 0; e < layer.getNumElements(); ++e) {
        EXPECT_GE(h[e], 0.001);
        raised += layer.centroids[e][0] > 0.0105;  // beyond the backing's slope from -6 to -0.2 mm
    }
    ASSERT_FALSE(warnings.empty());
    EXPECT_NE(warnings[0].find(std::to_string(raised) + " of 800 elements were thinner than the minimum thickness 1 mm"),
              std::string::npos)
        << warnings[0];
}

}  // namespace kneewear
