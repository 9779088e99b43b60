// The PLY header check that runs before assimp (ply_header.h).
#include "mesh/ply_header.h"

#include <gtest/gtest.h>

#include "common/test_helpers.h"
#include "mesh/surface_mesh.h"

namespace kneewear {

using testing::expectInputError;
using testing::writeTestFile;

namespace {

const std::string kHeader =
    "ply\nformat ascii 1.0\ncomment a unit square\nelement vertex 4\nproperty float x\nproperty float y\n"
    "property float z\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n";
const std::string kBody = "0 0 0\n10 0 0\n10 10 0\n0 10 0\n3 0 1 2\n3 0 2 3\n";

}  // namespace

TEST(PlyHeader, AValidFileLoads) {
    const std::string path = writeTestFile("square.ply", kHeader + kBody);
    EXPECT_NO_THROW(checkPlyHeader(path));
    EXPECT_EQ(loadSurfaceMesh(path, {LengthUnit::Millimetre, {}}).getNumElements(), 2);
    EXPECT_NO_THROW(checkPlyHeader(writeTestFile("not_ply.obj", "v 0 0 0\n")));  // not PLY: not checked
    expectInputError([&] { checkPlyHeader(writeTestFile("capital.obj", "Ply\n" + kHeader.substr(4) + kBody)); },
                     {"capital.obj", "line 1", "'ply'"});  // assimp would read it as PLY
    expectInputError([&] { checkPlyHeader(writeTestFile("named.ply", "solid x\n")); }, {"named.ply", "line 1"});
}

TEST(PlyHeader, TheFuzzFoundHangIsAnErrorNamingTheLine) {
    // Found by tests/fuzz/fuzz_mesh_loader: assimp 5.2 loops forever on it.
    const std::string path = writeTestFile(
        "hang.ply", "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty floa ty\nproperty flo0 0\n"
                    "10 0 0\n10 10 0\n0 10 0\n3 0 1 2\n3 0 2 3\n");
    expectInputError([&] { loadSurfaceMesh(path, {LengthUnit::Millimetre, {}}); },
                     {"hang.ply", "PLY header line 5", "floa ty", "unknown property type"});
}

TEST(PlyHeader, AControlByteInTheHeaderIsAnError) {
    // Found by tests/fuzz/fuzz_mesh_loader: "end_header" ended by a vertical
    // tab instead of a newline made assimp 5.2 hang (libFuzzer timeout).
    std::string vt = kHeader;
    vt.replace(vt.find("end_header\n"), 11, "end_header\v");
    const std::string path = writeTestFile("vtab.ply", vt + kBody);
    expectInputError([&] { loadSurfaceMesh(path, {LengthUnit::Millimetre, {}}); },
                     {"vtab.ply", "PLY header line 10", "byte 11", "printable ASCII"});
    expectInputError([&] { checkPlyHeader(writeTestFile("extra.ply", kHeader.substr(0, kHeader.size() - 1) + " x\n" + kBody)); },
                     {"extra.ply", "line 10", "is not 'end_header'"});
}

TEST(PlyHeader, CountsBeyondTheFileAndBadLinesAreErrors) {
    std::string huge = kHeader;
    huge.replace(huge.find("vertex 4"), 8, "vertex 400000000");
    expectInputError([&] { checkPlyHeader(writeTestFile("huge.ply", huge + kBody)); },
                     {"huge.ply", "need at least 2400000004 bytes", "the file has 44"});
    expectInputError([&] { checkPlyHeader(writeTestFile("format.ply", "ply\nformat ascii 2.0\nend_header\n")); },
                     {"PLY header line 2", "format ascii"});
    expectInputError([&] { checkPlyHeader(writeTestFile("open.ply", "ply\nformat ascii 1.0\nelement vertex 1\n")); },
                     {"no end_header"});
    expectInputError([&] { checkPlyHeader(writeTestFile("orphan.ply", "ply\nformat ascii 1.0\nproperty float x\nend_header\n")); },
                     {"PLY header line 3", "before any element"});
}

}  // namespace kneewear
