#include "mesh/mesh_generators.h"

#include <gtest/gtest.h>

#include <cmath>

namespace kneewear {
namespace {

// Divergence theorem: for a closed, outward-oriented mesh the volume is
// sum over triangles of (c . n) A / 3.
double calcEnclosedVolume(const SurfaceMesh& m) {
    double v = 0;
    for (int e = 0; e < m.getNumElements(); ++e)
        v += SimTK::dot(m.centroids[e], SimTK::Vec3(m.normals[e])) * m.areas[e] / 3;
    return v;
}

void expectClosedAndConsistent(const SurfaceMesh& m) {
    MeshBuildLog log;
    buildSurfaceMesh(m.vertices, m.triangles, m.source, {}, &log);
    EXPECT_EQ(log.numInconsistentEdges, 0);
    EXPECT_EQ(log.numNonManifoldEdges, 0);
    EXPECT_EQ(log.numWeldedVertices, 0);
    // Closed: every edge is used exactly twice, so V - E + F = 2 (genus 0).
    const int F = m.getNumElements(), V = static_cast<int>(m.vertices.size());
    EXPECT_EQ(V - 3 * F / 2 + F, 2);
}

}  // namespace

TEST(MeshGenerators, RectangleAreaAndNormal) {
    const SurfaceMesh m = makeRectangleMesh(0.04, 0.02, 400, 1);
    EXPECT_EQ(m.getNumElements(), 800);
    EXPECT_NEAR(m.calcTotalArea(), 0.04 * 0.02, 1e-15);
    for (const SimTK::UnitVec3& n : m.normals) EXPECT_DOUBLE_EQ(n[2], 1.0);
}

TEST(MeshGenerators, SlabIsClosedWithItsVolume) {
    const SurfaceMesh m = makeSlabMesh(0.03, 0.02, 0.006, 15, 10);
    expectClosedAndConsistent(m);
    EXPECT_NEAR(calcEnclosedVolume(m), 0.03 * 0.02 * 0.006, 1e-15);
}

TEST(MeshGenerators, IcosphereConvergesToSphere) {
    // Inscribed polyhedron: area and volume approach 4 pi R^2 and 4/3 pi R^3
    // from below, the error falling ~4x per subdivision (h^2).
    const double R = 0.02;
    double previousError = 1;
    for (int level = 1; level <= 5; ++level) {
        const SurfaceMesh m = makeIcosphereMesh(R, level);
        expectClosedAndConsistent(m);
        const double error = 1 - calcEnclosedVolume(m) / (4.0 / 3 * SimTK::Pi * R * R * R);
        EXPECT_GT(error, 0);
        EXPECT_LT(error, previousError / 3.5);
        previousError = error;
        for (const SimTK::Vec3& v : m.vertices) EXPECT_NEAR(v.norm(), R, 1e-15);
    }
}

TEST(MeshGenerators, CylinderIsClosedWithItsVolume) {
    const double R = 0.04, L = 0.03;
    const int n = 720;
    const SurfaceMesh m = makeCylinderMesh(R, L, n, 4);
    expectClosedAndConsistent(m);
    // Inscribed regular n-gon prism: V = (n/2) R^2 sin(2 pi / n) L.
    EXPECT_NEAR(calcEnclosedVolume(m), 0.5 * n * R * R * std::sin(2 * SimTK::Pi / n) * L, 1e-14);
}

}  // namespace kneewear
