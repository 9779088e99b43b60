// The knee implant's zero-pose gap (plugin/machine/knee_implant.h): along
// G's z, for plates in closed form, per region, and seated by a study.
#include "machine/knee_implant.h"

#include <gtest/gtest.h>

#include <cmath>

#include "io/study.h"
#include "io/study_inputs.h"
#include "machine/knee_study.h"
#include "mesh/mesh_generators.h"

namespace kneewear {
namespace {

// A 40 x 20 mm femoral plate h above a 40 x 20 mm insert plate, the femur
// tilted by `roll` about x (its low edge, at y = -10 mm, is h - 10 mm
// sin(roll) above), the insert split at y = 0 into "a" (y < 0) and "b".
KneeImplant makePlates(double h, double roll) {
    KneeImplant k;
    k.femoralInF = makeRectangleMesh(0.04, 0.02, 8, 4);
    k.insertInI = makeRectangleMesh(0.04, 0.02, 20, 10);
    k.X_GF0 = SimTK::Transform(SimTK::Rotation(roll, SimTK::XAxis), SimTK::Vec3(0, 0, h));
    k.regions = ContactRegions::splitByPlane(k.insertInI, SimTK::Vec3(0), SimTK::UnitVec3(0, 1, 0), "a", "b");
    return k;
}

TEST(KneeImplant, TheZeroPoseGapOfPlatesIsTheirDistance) {
    const ZeroPoseGap flat = calcZeroPoseGap(makePlates(0.003, 0));
    EXPECT_NEAR(flat.least, 0.003, 1e-15);
    for (double g : flat.perRegion) EXPECT_NEAR(g, 0.003, 1e-15);
    EXPECT_EQ(flat.numOverInsert, 45);  // the femoral plate's 9 x 5 vertices
    // Tilted: the -y edge is lowest, 10 mm sin(roll) below the centre line;
    // over "b" the lowest vertex is one of the centre line's neighbours (5 mm).
    const double roll = 0.05;
    const ZeroPoseGap tilted = calcZeroPoseGap(makePlates(0.003, roll));
    EXPECT_NEAR(tilted.perRegion[0], 0.003 - 0.01 * std::sin(roll), 1e-12);
    EXPECT_GE(tilted.perRegion[1], 0.003 - 1e-12);
    EXPECT_LE(tilted.perRegion[1], 0.003 + 0.005 * std::sin(roll) + 1e-12);
    EXPECT_EQ(tilted.least, tilted.perRegion[0]);
    // Overlap reads negative.
    EXPECT_NEAR(calcZeroPoseGap(makePlates(-0.002, 0)).least, -0.002, 1e-15);
    // A femur beside the insert faces nothing.
    KneeImplant beside = makePlates(0.003, 0);
    beside.X_GF0.updP()[0] = 0.1;
    EXPECT_THROW(calcZeroPoseGap(beside), std::invalid_argument);
}

// Issue 38.2: femoral_pose.seat = true places the femur where the surfaces
// just touch at the zero pose, from above or from an overlap alike, keeping
// x, y and rotation; the default study's explicit 45 mm is that height
// within its 2.4 um overlap.
TEST(KneeImplant, ASeatedFemurJustTouchesTheInsert) {
    const std::string study = KNEEWEAR_SOURCE_DIR "/rigs/amti/default.toml";
    const KneeImplant given = loadKneeImplant(readStudy(study));
    const double overlap = -calcZeroPoseGap(given).least;
    EXPECT_GT(overlap, 0);
    EXPECT_LT(overlap, 1e-5);
    for (const char* z : {"60.0", "41.25"}) {
        SCOPED_TRACE(z);
        const KneeImplant seated = loadKneeImplant(
            readStudy(study, {std::string("implant.femoral_pose={ seat = true, translation_mm = [0.0, 0.0, ") + z + "] }"}));
        EXPECT_NEAR(calcZeroPoseGap(seated).least, 0, 1e-12);
        EXPECT_NEAR(seated.X_GF0.p()[2], given.X_GF0.p()[2] + overlap, 1e-9);
    }
    const KneeImplant moved = loadKneeImplant(readStudy(study, {"implant.femoral_pose={ seat = true, translation_mm = [0.5, 0.0, 50.0] }"}));
    EXPECT_EQ(moved.X_GF0.p()[0], 0.0005);  // x kept, only the height found
    EXPECT_NEAR(calcZeroPoseGap(moved).least, 0, 1e-12);
    EXPECT_NE(describeStudy(readStudy(study, {"implant.femoral_pose={ seat = true }"})).find("\"seat\":true"),
              std::string::npos);
    EXPECT_EQ(describeStudy(readStudy(study)).find("seat"), std::string::npos);
}

}  // namespace
}  // namespace kneewear
