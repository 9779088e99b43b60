#include "mesh/placement.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "common/test_helpers.h"
#include "mesh/implant_geometry.h"
#include "mesh/mesh_writer.h"

namespace kneewear {
namespace {

using testing::getTestDirectory;

TEST(Placement, AxisNamesGiveTheRotationOfTheCadFrame) {
    // A CAD frame with x posterior, y superior, z to the left: C's anterior
    // is -x, its left +z, its superior +y.
    const SimTK::Rotation R_CM = calcRotationFromAxisNames({"-x", "z", "y"});
    EXPECT_NEAR((R_CM * SimTK::Vec3(-1, 0, 0) - SimTK::Vec3(1, 0, 0)).norm(), 0, 1e-15);  // -x_M is anterior
    EXPECT_NEAR((R_CM * SimTK::Vec3(0, 1, 0) - SimTK::Vec3(0, 0, 1)).norm(), 0, 1e-15);   // y_M is superior
    EXPECT_NEAR((R_CM * SimTK::Vec3(0, 0, 1) - SimTK::Vec3(0, 1, 0)).norm(), 0, 1e-15);   // z_M is left
    EXPECT_NEAR((calcRotationFromAxisNames({"x", "y", "z"}).asMat33() - SimTK::Mat33(1)).norm(), 0, 0);
    // Left-handed, repeated or unknown axes are refused.
    EXPECT_THROW(calcRotationFromAxisNames({"-x", "z", "-y"}), std::invalid_argument);
    EXPECT_THROW(calcRotationFromAxisNames({"x", "x", "z"}), std::invalid_argument);
    EXPECT_THROW(calcRotationFromAxisNames({"x", "y", "w"}), std::invalid_argument);
}

TEST(Placement, AMeshWrittenInAForeignFrameIsPlacedBack) {
    // The default insert written in metres in a rotated, offset frame M
    // (p_M = R_CM^T (p_C - p_CM)) and placed back: the same vertices, to the
    // float round-off of an STL file.
    const SurfaceMesh insert = makeCruciateRetainingImplant({}).insertSurface;
    MeshPlacement placement;
    placement.unit = LengthUnit::Metre;
    const SimTK::Rotation R(SimTK::BodyRotationSequence, 0.3, SimTK::XAxis, -1.1, SimTK::YAxis, 2.0, SimTK::ZAxis);
    placement.X_CM = SimTK::Transform(R, SimTK::Vec3(0.11, -0.04, 0.27));
    const std::string path = getTestDirectory() + "/foreign.stl";
    writeSurfaceMesh(transformSurfaceMesh(insert, ~placement.X_CM), path, MeshFormat::StlBinary, LengthUnit::Metre);
    const SurfaceMesh back = loadPlacedSurfaceMesh(path, placement);
    ASSERT_EQ(back.getNumElements(), insert.getNumElements());
    double worst = 0;
    for (int e = 0; e < insert.getNumElements(); ++e) {
        worst = std::max(worst, (back.centroids[e] - insert.centroids[e]).norm());
        EXPECT_GT(SimTK::dot(back.normals[e], insert.normals[e]), 1 - 1e-6);
    }
    EXPECT_LT(worst, 1e-7);  // float: 6e-8 relative of 0.3 m
    EXPECT_GT(worst, 0);     // it went through a file, not a copy
    EXPECT_NEAR(placement.calcPointInC(SimTK::Vec3(0)).norm(), placement.X_CM.p().norm(), 0);
}

}  // namespace
}  // namespace kneewear
