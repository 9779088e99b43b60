#include "mesh/closed_solid.h"

#include <gtest/gtest.h>

#include <map>
#include <stdexcept>

#include "common/simbody.h"
#include "mesh/implant_geometry.h"
#include "mesh/mesh_generators.h"

namespace kneewear {
namespace {

// Closed and consistently oriented: every directed edge once, its reverse once.
void expectClosed(const SurfaceMesh& m) {
    std::map<std::pair<int, int>, int> uses;
    for (const auto& t : m.triangles)
        for (int k = 0; k < 3; ++k) ++uses[{t[k], t[(k + 1) % 3]}];
    for (const auto& [edge, count] : uses) {
        ASSERT_EQ(count, 1) << edge.first << "-" << edge.second;
        ASSERT_EQ(uses.count({edge.second, edge.first}), 1u) << "open edge " << edge.first << "-" << edge.second;
    }
}

// Simbody's own check of a closed mesh: its constructor throws otherwise.
void expectSimbodyAccepts(const SurfaceMesh& m) {
    SimTK::PolygonalMesh poly;
    for (const SimTK::Vec3& v : m.vertices) poly.addVertex(v);
    for (const auto& t : m.triangles) poly.addFace(SimTK::Array_<int>(t.begin(), t.end()));
    EXPECT_NO_THROW(SimTK::ContactGeometry::TriangleMesh{poly});
}

}  // namespace

TEST(ClosedSolid, PlateClosesIntoABoxOfExactVolumeAndArea) {
    const double a = 0.03, b = 0.02, h = 0.006;
    const SurfaceMesh top = makeRectangleMesh(a, b, 12, 8);
    std::vector<SimTK::Vec3> inner;
    for (const SimTK::Vec3& v : top.vertices) inner.push_back(v - SimTK::Vec3(0, 0, h));
    const SurfaceMesh box = makeClosedSolid(top, inner);
    expectClosed(box);
    expectSimbodyAccepts(box);
    EXPECT_NEAR(calcEnclosedVolume(box), a * b * h, 1e-15);
    EXPECT_NEAR(box.calcTotalArea(), 2 * a * b + 2 * (a + b) * h, 1e-15);
    // 2 (12 + 8) boundary edges, two wall triangles each.
    EXPECT_EQ(box.getNumElements(), 2 * top.getNumElements() + 2 * 2 * (12 + 8));
}

TEST(ClosedSolid, InsertOverItsBackingPlaneEnclosesTheColumnsUnderItsFacets) {
    // Projected straight down to z = 0, the solid is a union of triangular
    // prisms with planar tops: V = sum A_xy (z0 + z1 + z2) / 3, exactly.
    CruciateRetainingImplantSpec spec;
    spec.insertCellsMl = 30;
    spec.insertCellsAp = 20;
    const SurfaceMesh top = makeCruciateRetainingImplant(spec).insertSurface;
    std::vector<SimTK::Vec3> inner;
    for (const SimTK::Vec3& v : top.vertices) inner.push_back(SimTK::Vec3(v[0], v[1], 0));
    double exact = 0;
    for (int t = 0; t < top.getNumElements(); ++t) {
        const auto& tri = top.triangles[t];
        exact += top.areas[t] * top.normals[t][2] *
                 (top.vertices[tri[0]][2] + top.vertices[tri[1]][2] + top.vertices[tri[2]][2]) / 3;
    }
    const SurfaceMesh insert = makeClosedSolid(top, inner);
    expectClosed(insert);
    expectSimbodyAccepts(insert);
    EXPECT_NEAR(calcEnclosedVolume(insert) / exact, 1, 1e-12);
}

TEST(ClosedSolid, FemoralShellAlongVertexNormalsIsClosedAndThinShellSized) {
    // Offset t inwards along the vertex normals: for t much smaller than the
    // radii, V = A t (1 - t H) to first order, H the mean curvature (< 1/22 mm).
    const SurfaceMesh femoral = makeCruciateRetainingImplant(CruciateRetainingImplantSpec()).femoral;
    const double t = 0.002;
    const std::vector<SimTK::UnitVec3> n = calcVertexNormals(femoral);
    std::vector<SimTK::Vec3> inner;
    for (size_t v = 0; v < n.size(); ++v) inner.push_back(femoral.vertices[v] - t * SimTK::Vec3(n[v]));
    const SurfaceMesh shell = makeClosedSolid(femoral, inner);
    expectClosed(shell);
    expectSimbodyAccepts(shell);
    const double V = calcEnclosedVolume(shell), At = femoral.calcTotalArea() * t;
    EXPECT_LT(V, At);
    EXPECT_GT(V, At * (1 - t / 0.022));
}

TEST(ClosedSolid, VertexNormalsOfAPlaneAreItsNormal) {
    for (const SimTK::UnitVec3& n : calcVertexNormals(makeRectangleMesh(0.01, 0.01, 3, 3)))
        EXPECT_NEAR((SimTK::Vec3(n) - SimTK::Vec3(0, 0, 1)).norm(), 0, 1e-15);
}

TEST(ClosedSolid, BadInnerVerticesAreErrors) {
    const SurfaceMesh top = makeRectangleMesh(0.01, 0.01, 2, 2);
    EXPECT_THROW(makeClosedSolid(top, std::vector<SimTK::Vec3>(3, SimTK::Vec3(0))), std::invalid_argument);
    try {
        makeClosedSolid(top, top.vertices);  // no offset: the walls would have no height
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("boundary vertex"), std::string::npos) << e.what();
    }
}

}  // namespace kneewear
