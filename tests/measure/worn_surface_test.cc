// The worn surface's two rules (measure/worn_surface.h) on a flat layer,
// where the closed forms are plain: a uniform depth moves the plane, the
// by-vertex rule takes off exactly the damage volume, the by-element rule
// keeps each element's depth.
#include "measure/worn_surface.h"

#include <gtest/gtest.h>

#include <cmath>

#include "mesh/mesh_generators.h"

namespace kneewear {
namespace {

// The volume between a flat layer at z = 0 (normals +z) and the worn
// surface below it: each element's area times the mean depth of its worn
// vertices, exact for linear triangles over the flat footprint.
double calcVolumeTakenOff(const SurfaceMesh& layer, const SurfaceMesh& worn) {
    double v = 0;
    for (int e = 0; e < worn.getNumElements(); ++e) {
        double z = 0;
        for (const int k : worn.triangles[e]) z += worn.vertices[k][2] / 3;
        v -= layer.areas[e] * z;
    }
    return v;
}

TEST(WornSurface, AUniformDepthMovesTheWholeSurfaceAlongItsInwardNormal) {
    const SurfaceMesh layer = makeRectangleMesh(0.02, 0.01, 20, 10);
    const std::vector<double> depths(layer.getNumElements(), 1e-4);
    for (const SurfaceMesh& worn : {calcWornSurfaceByVertex(layer, depths), calcWornSurfaceByElement(layer, depths)})
        for (const SimTK::Vec3& v : worn.vertices) EXPECT_NEAR(v[2], -1e-4, 1e-15);
}

TEST(WornSurface, ByVertexTakesOffTheDamageVolumeAndRoundsOffThePeak) {
    const SurfaceMesh layer = makeRectangleMesh(0.02, 0.01, 20, 10);
    std::vector<double> depths(layer.getNumElements(), 0.0);
    double volume = 0;
    for (int e = 0; e < layer.getNumElements(); ++e) {
        const SimTK::Vec3& c = layer.centroids[e];
        depths[e] = std::max(0.0, 2e-4 * (1 - (c[0] * c[0] + c[1] * c[1]) / 2.5e-5));  // a scar of 5 mm radius
        volume += layer.areas[e] * depths[e];
    }
    const SurfaceMesh worn = calcWornSurfaceByVertex(layer, depths);
    EXPECT_NEAR(calcVolumeTakenOff(layer, worn), volume, 1e-9 * volume);
    double deepest = 0, deepestElement = 0;
    for (const SimTK::Vec3& v : worn.vertices) deepest = std::max(deepest, -v[2]);
    for (const double d : depths) deepestElement = std::max(deepestElement, d);
    EXPECT_LT(deepest, deepestElement);  // rounded off at the peak
    EXPECT_GT(deepest, 0.9 * deepestElement);
}

TEST(WornSurface, ByElementKeepsEachElementsOwnDepth) {
    const SurfaceMesh layer = makeRectangleMesh(0.02, 0.01, 20, 10);
    std::vector<double> depths(layer.getNumElements(), 0.0);
    depths[7] = 3e-4;
    const SurfaceMesh worn = calcWornSurfaceByElement(layer, depths);
    ASSERT_EQ(worn.getNumElements(), layer.getNumElements());
    for (int e = 0; e < worn.getNumElements(); ++e) EXPECT_NEAR(worn.centroids[e][2], -depths[e], 1e-15) << e;
    EXPECT_THROW(calcWornSurfaceByElement(layer, {1e-4}), std::invalid_argument);
    EXPECT_THROW(parseWornPart("wears"), std::invalid_argument);
}

TEST(WornSurface, ThePartsAreTheStatesWearCreepAndTheirSum) {
    DamageState state(2);
    state.wearDepth = {1e-4, 2e-4};
    state.creepDepth = {5e-5, -1e-5};
    EXPECT_EQ(getWornDepths(state, WornPart::Wear), state.wearDepth);
    EXPECT_EQ(getWornDepths(state, WornPart::Creep), state.creepDepth);
    const std::vector<double> damage = getWornDepths(state, WornPart::Damage);
    EXPECT_DOUBLE_EQ(damage[0], 1.5e-4);
    EXPECT_DOUBLE_EQ(damage[1], 1.9e-4);
}

}  // namespace
}  // namespace kneewear
