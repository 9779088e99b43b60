#include "mesh/surface_mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>

#include "common/input_error.h"
#include "common/test_helpers.h"
#include "mesh/mesh_generators.h"
#include "mesh/mesh_writer.h"

namespace kneewear {

using testing::expectInputError;
using testing::kTmp;
using testing::writeTestFile;
namespace {


// A 60 mm x 40 mm curved patch, like an insert's articular surface.
SurfaceMesh makePatch() {
    SurfaceMesh flat = makeRectangleMesh(0.06, 0.04, 12, 8);
    std::vector<SimTK::Vec3> v = flat.vertices;
    for (SimTK::Vec3& p : v) p[2] = (p[0] * p[0] + p[1] * p[1]) / (2 * 0.058);
    return buildSurfaceMesh(v, flat.triangles, "patch");
}

}  // namespace

TEST(SurfaceMesh, GeometryOfOneTriangle) {
    const SurfaceMesh m = buildSurfaceMesh({{0, 0, 0}, {2, 0, 0}, {0, 1, 0}}, {{0, 1, 2}}, "tri");
    ASSERT_EQ(m.getNumElements(), 1);
    EXPECT_DOUBLE_EQ(m.areas[0], 1.0);
    EXPECT_NEAR((m.centroids[0] - SimTK::Vec3(2.0 / 3, 1.0 / 3, 0)).norm(), 0, 1e-15);
    EXPECT_NEAR((SimTK::Vec3(m.normals[0]) - SimTK::Vec3(0, 0, 1)).norm(), 0, 1e-15);
    MeshBuildOptions flip;
    flip.flipNormals = true;
    const SurfaceMesh f = buildSurfaceMesh({{0, 0, 0}, {2, 0, 0}, {0, 1, 0}}, {{0, 1, 2}}, "tri", flip);
    EXPECT_NEAR(f.normals[0][2], -1, 1e-15);
}

TEST(SurfaceMesh, WeldsSoupAndDropsDegenerates) {
    // Two triangles of a unit square as a soup (6 vertices), plus a zero-area
    // triangle and one with a repeated vertex.
    std::vector<SimTK::Vec3> v = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 0, 0}, {1, 1, 0},
                                  {0, 1, 0}, {2, 0, 0}, {3, 0, 0}, {4, 0, 0}};
    MeshBuildLog log;
    const SurfaceMesh m =
        buildSurfaceMesh(v, {{0, 1, 2}, {3, 4, 5}, {6, 7, 8}, {0, 0, 1}}, "soup", {}, &log);
    EXPECT_EQ(m.getNumElements(), 2);
    EXPECT_EQ(m.vertices.size(), 7u);  // 4 square corners + 3 collinear points
    EXPECT_EQ(log.numWeldedVertices, 2);
    EXPECT_EQ(log.numDegenerateDropped, 2);
    EXPECT_EQ(log.numInconsistentEdges, 0);
    EXPECT_DOUBLE_EQ(m.calcTotalArea(), 1.0);
    ASSERT_FALSE(log.warnings.empty());
    EXPECT_NE(log.warnings[0].find("2 degenerate"), std::string::npos);
}

TEST(SurfaceMesh, DetectsInconsistentOrientation) {
    std::vector<SimTK::Vec3> v = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    MeshBuildLog log;
    buildSurfaceMesh(v, {{0, 1, 2}, {0, 2, 3}}, "ok", {}, &log);
    EXPECT_EQ(log.numInconsistentEdges, 0);
    buildSurfaceMesh(v, {{0, 1, 2}, {0, 3, 2}}, "bad", {}, &log);  // second one wound backwards
    EXPECT_EQ(log.numInconsistentEdges, 1);
    bool warned = false;
    for (const std::string& w : log.warnings) warned |= w.find("inconsistent") != std::string::npos;
    EXPECT_TRUE(warned);
}

// Issue 36.16: coincident duplicate triangles (either winding, vertices
// welded from separate copies) are an input error, not doubled area.
TEST(SurfaceMesh, DuplicateTrianglesAreRefused) {
    std::vector<SimTK::Vec3> v = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {1, 0, 0}, {1, 1, 0}};
    testing::expectInputError([&] { buildSurfaceMesh(v, {{0, 1, 2}, {0, 2, 3}, {0, 4, 5}}, "doubled.stl"); },
                              {"doubled.stl", "holds 1 duplicate triangle(s)", "repeats triangle 0"});
    testing::expectInputError([&] { buildSurfaceMesh(v, {{0, 1, 2}, {0, 2, 3}, {0, 2, 1}, {3, 2, 0}}, "flipped.stl"); },
                              {"flipped.stl", "holds 2 duplicate triangle(s)"});
    EXPECT_EQ(buildSurfaceMesh(v, {{0, 1, 2}, {0, 2, 3}}, "single.stl").getNumElements(), 2);
}

TEST(SurfaceMesh, SameElementsFromStlObjPly) {
    const SurfaceMesh patch = makePatch();
    const struct {
        MeshFormat format;
        const char* name;
    } files[] = {{MeshFormat::StlAscii, "patch_ascii.stl"},
                 {MeshFormat::StlBinary, "patch_binary.stl"},
                 {MeshFormat::Obj, "patch.obj"},
                 {MeshFormat::Ply, "patch.ply"}};
    for (const auto& f : files) {
        const std::string path = kTmp + "/" + f.name;
        writeSurfaceMesh(patch, path, f.format, LengthUnit::Millimetre);
        MeshBuildLog log;
        const SurfaceMesh m = loadSurfaceMesh(path, {LengthUnit::Millimetre, {1e-9, false}}, &log);
        SCOPED_TRACE(f.name);
        ASSERT_EQ(m.getNumElements(), patch.getNumElements());
        ASSERT_EQ(m.vertices.size(), patch.vertices.size());  // STL soups are welded back
        // assimp stores coordinates as float32 (binary STL does too): ~1e-7
        // relative, a few nanometres on a 60 mm part.
        for (int e = 0; e < m.getNumElements(); ++e) {
            EXPECT_NEAR((m.centroids[e] - patch.centroids[e]).norm(), 0, 1e-8);
            EXPECT_NEAR(m.areas[e] / patch.areas[e], 1, 1e-5);
            EXPECT_NEAR((SimTK::Vec3(m.normals[e]) - SimTK::Vec3(patch.normals[e])).norm(), 0, 1e-6);
        }
    }
}

TEST(SurfaceMesh, ConvertsUnitAndWarnsWhenExtentLooksWrong) {
    const SurfaceMesh patch = makePatch();  // 60 mm across
    const std::string path = kTmp + "/patch_metres.obj";
    writeSurfaceMesh(patch, path, MeshFormat::Obj, LengthUnit::Metre);
    MeshBuildLog log;
    const SurfaceMesh m = loadSurfaceMesh(path, {LengthUnit::Metre, {}}, &log);
    EXPECT_NEAR(m.calcExtent(), 0.06, 1e-8);  // float32 inside assimp
    EXPECT_TRUE(log.warnings.empty());
    // 60 m (file in mm declared as m) and 0.06 mm (file in m declared as mm)
    // are three orders of magnitude off: errors naming the file and the fix.
    const std::string mmPath = kTmp + "/patch_mm.obj";
    writeSurfaceMesh(patch, mmPath, MeshFormat::Obj, LengthUnit::Millimetre);
    expectInputError([&] { loadSurfaceMesh(mmPath, {LengthUnit::Metre, {}}); },
                     {mmPath, "three orders of magnitude", "\"mm\""});
    try {  // in mm the extent is said once, not twice ("extent 0.06 mm (0.06 mm)")
        loadSurfaceMesh(path, {LengthUnit::Millimetre, {}});
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find(path), std::string::npos) << what;
        EXPECT_NE(what.find("three orders of magnitude"), std::string::npos) << what;
        EXPECT_NE(what.find("\"m\""), std::string::npos) << what;
        EXPECT_EQ(what.find(" mm ("), std::string::npos) << what;
    }
    // A 2 mm part is merely unusual: a warning, not an error.
    const SurfaceMesh small = makeRectangleMesh(0.002, 0.002, 2, 2);
    const std::string smallPath = kTmp + "/small.obj";
    writeSurfaceMesh(small, smallPath, MeshFormat::Obj, LengthUnit::Millimetre);
    loadSurfaceMesh(smallPath, {LengthUnit::Millimetre, {}}, &log);
    ASSERT_EQ(log.warnings.size(), 1u);
    EXPECT_NE(log.warnings[0].find("looks unusual"), std::string::npos);
}

TEST(SurfaceMesh, BadFilesGiveClearErrors) {
    expectInputError([] { loadSurfaceMesh(kTmp + "/does_not_exist.stl", {}); },
                     {"does_not_exist.stl", "does not exist"});
    const std::string garbage = kTmp + "/garbage.stl";
    std::ofstream(garbage) << "this is not a mesh\n";
    expectInputError([&] { loadSurfaceMesh(garbage, {}); }, {garbage, "STL"});
    const std::string points = kTmp + "/points.obj";
    std::ofstream(points) << "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    expectInputError([&] { loadSurfaceMesh(points, {}); }, {points, "triangle mesh"});
    const std::string lines = kTmp + "/lines.obj";
    std::ofstream(lines) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nl 2 3\n";
    expectInputError([&] { loadSurfaceMesh(lines, {}); }, {lines, "no triangles"});
    const std::string nan = kTmp + "/nan.obj";
    std::ofstream(nan) << "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n";
    expectInputError([&] { loadSurfaceMesh(nan, {}); }, {nan + ":2", "not finite"});
    // A binary STL cut short: the sizes, not assimp's "storage representation".
    const std::string whole = kTmp + "/whole_binary.stl", cut = kTmp + "/truncated_binary.stl";
    writeSurfaceMesh(makeRectangleMesh(0.01, 0.01, 2, 2), whole, MeshFormat::StlBinary, LengthUnit::Millimetre);
    std::string bytes;
    {
        std::ifstream in(whole, std::ios::binary);
        bytes.assign(std::istreambuf_iterator<char>(in), {});
    }
    ASSERT_EQ(bytes.size(), 84u + 50 * 8);
    std::ofstream(cut, std::ios::binary) << bytes.substr(0, 84 + 50 * 5 + 7);
    expectInputError([&] { loadSurfaceMesh(cut, {}); }, {cut, "declares 8 triangles (484 bytes) but has 341 bytes", "truncated"});
    std::ofstream(cut, std::ios::binary) << bytes.substr(0, 40);
    expectInputError([&] { loadSurfaceMesh(cut, {}); }, {cut, "40 bytes, too short for a binary STL"});
    expectInputError([] { loadSurfaceMesh(kTmp, {}); }, {kTmp, "not a regular file"});
    // Found by fuzzing: a coordinate of 1e30 overflowed the weld grid's keys.
    const std::string far = kTmp + "/far.obj";
    std::ofstream(far) << "v 0 0 0\nv 1e30 0 0\nv 0 1 0\nf 1 2 3\n";
    expectInputError([&] { loadSurfaceMesh(far, {}); }, {far, "vertex 1", "more than 1000 m"});
    const std::string flat = kTmp + "/degenerate.obj";
    std::ofstream(flat) << "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n";
    expectInputError([&] { loadSurfaceMesh(flat, {}); }, {flat, "no usable triangles"});
    expectInputError([] { buildSurfaceMesh({{0, 0, 0}}, {{0, 1, 2}}, "idx"); },
                     {"idx", "refers to vertex"});
}

TEST(SurfaceMesh, TransformMovesGeometry) {
    const SurfaceMesh m = makeRectangleMesh(0.01, 0.01, 2, 2);
    const SimTK::Transform X(SimTK::Rotation(SimTK::Pi / 2, SimTK::XAxis), SimTK::Vec3(0, 0, 0.5));
    const SurfaceMesh t = transformSurfaceMesh(m, X);
    for (int e = 0; e < m.getNumElements(); ++e) {
        EXPECT_NEAR((t.centroids[e] - X * m.centroids[e]).norm(), 0, 1e-15);
        EXPECT_NEAR(t.normals[e][1], -1, 1e-15);  // +z turned about x by 90 deg
        EXPECT_DOUBLE_EQ(t.areas[e], m.areas[e]);
    }
}

}  // namespace kneewear
