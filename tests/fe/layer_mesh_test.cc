// The extruded layer (layer_mesh.h): on the default insert, the wedges fill
// the solid between the articular surface and the backing: their volume is
// the columns' sum over elements of A_e n_z,e H_e (H_e the height straight
// down from the centroid) within 0.5 %; a surface overhanging its backing is
// named.
#include "fe/layer_mesh.h"

#include <gtest/gtest.h>

#include "fe/wedge_element.h"
#include "mesh/placement.h"
#include "mesh/surface_mesh.h"

namespace kneewear {
namespace {

const std::string kMeshes = std::string(KNEEWEAR_SOURCE_DIR) + "/meshes/default/";

TEST(LayerMesh, TheDefaultInsertsLayerIsFilledByItsWedges) {
    const SurfaceMesh top = loadSurfaceMesh(kMeshes + "insert_articular.stl", {});
    const SurfaceMesh backing = loadSurfaceMesh(kMeshes + "insert_backing.stl", {});
    const LayerMesh mesh = extrudeLayer(top, calcDepthsToBacking(top, backing), 6);
    ASSERT_EQ(mesh.wedges.size(), 6u * top.getNumElements());
    EXPECT_EQ(mesh.nodes.size(), 7u * top.vertices.size());
    double wedges = 0, columns = 0;
    for (const auto& w : mesh.wedges) {
        WedgeNodes x;
        for (int n = 0; n < 6; ++n) x[n] = mesh.nodes[w[n]];
        wedges += calcWedgeVolume(x);
    }
    SurfaceMesh points = top;
    points.vertices = top.centroids;
    const std::vector<double> H = calcDepthsToBacking(points, backing);
    for (int e = 0; e < top.getNumElements(); ++e) columns += top.areas[e] * top.normals[e][2] * H[e];
    EXPECT_NEAR(wedges, columns, 0.005 * columns);
}

TEST(LayerMesh, ASurfaceOverhangingItsBackingIsNamed) {
    const SurfaceMesh top = loadSurfaceMesh(kMeshes + "insert_articular.stl", {});
    const SurfaceMesh shifted = transformSurfaceMesh(top, SimTK::Transform(SimTK::Vec3(0.05, 0, 0)));  // 50 mm anterior
    try {
        calcDepthsToBacking(shifted, loadSurfaceMesh(kMeshes + "insert_backing.stl", {}));
        FAIL() << "an overhang extruded";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("misses the backing"), std::string::npos) << e.what();
    }
    EXPECT_THROW(extrudeLayer(top, std::vector<double>(top.vertices.size(), 0.0), 2), std::invalid_argument);
}

}  // namespace
}  // namespace kneewear
