#include "mesh/layer_thickness.h"

#include <gtest/gtest.h>

#include "common/input_error.h"
#include "mesh/mesh_generators.h"

namespace kneewear {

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
    SurfaceMesh backing = makeRectangleMesh(0.02, 0.03, 2, 2);  // covers only |x| < 10 mm
    std::vector<SimTK::Vec3> v = backing.vertices;
    for (SimTK::Vec3& p : v) p[2] = -0.006;
    backing = buildSurfaceMesh(v, backing.triangles, "underside.stl");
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

}  // namespace kneewear
