// Issue 12: a rotation in a pose turned the machine's axes with the mesh, and
// an implant in its maker's frame could only run after rewriting the meshes.
// Frame invariance: the default implant written in foreign frames (metres,
// CAD axes, rotated, offset) and placed back by the study gives the native
// 5 Mc result, and the native FE verification (kneewear verify fe's pieces).
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "common/test_helpers.h"
#include "fe/fe_verification.h"
#include "io/study.h"
#include "mesh/mesh_writer.h"
#include "mesh/placement.h"
#include "registry.h"
#include "run/study_run.h"

namespace kneewear {
namespace {

constexpr double kLargestElementArea = 0.37e-6;  ///< the default insert's largest triangle (m^2)

using testing::getTestDirectory;

// Writes the native mesh (component frame, mm file) as `name` in metres in
// the file frame M of `placement`: p_M = X_CM^-1 p_C.
std::string writeForeign(const std::string& native, const MeshPlacement& placement, const std::string& path) {
    const SurfaceMesh inC = loadSurfaceMesh(native, {LengthUnit::Millimetre, {}});
    writeSurfaceMesh(transformSurfaceMesh(inC, ~placement.X_CM), path, MeshFormat::StlBinary, LengthUnit::Metre);
    return path;
}

DriverResult runStudy(const Study& study, const std::string& out) {
    std::unique_ptr<Rig> rig = makeRig(study);
    StudyRunOptions options;
    options.overwrite = true;
    options.skipFigures = true;
    std::ostringstream log;
    const StudyRunResult r = runStudyPipeline(study, *rig, out, options, log);
    EXPECT_TRUE(r.isComplete()) << r.stoppedBecause;
    return r.driver;
}

// The default study with its meshes written in foreign frames into `dir`.
Study makeForeignStudy(const std::string& dir) {
    const std::string source = KNEEWEAR_SOURCE_DIR;
    const std::string meshes = source + "/meshes/default/";
    // Femoral: a CAD frame with x posterior, y superior, z to the left, its
    // origin 12.5 mm, -30 mm, 7.25 mm from the flexion axis. Insert: turned
    // by body-fixed XYZ (20, -35, 110) deg about a point off the tray.
    const SimTK::Vec3 femoralOrigin(0.0125, -0.030, 0.00725), insertOrigin(-0.041, 0.017, 0.0905);
    MeshPlacement femoral{LengthUnit::Metre, {}}, insert{LengthUnit::Metre, {}};
    const SimTK::Rotation R_femoral = calcRotationFromAxisNames({"-x", "z", "y"});
    const double deg = SimTK::Pi / 180;
    const SimTK::Rotation R_insert(SimTK::BodyRotationSequence, 20 * deg, SimTK::XAxis, -35 * deg, SimTK::YAxis,
                                   110 * deg, SimTK::ZAxis);
    femoral.X_CM = SimTK::Transform(R_femoral, -(R_femoral * femoralOrigin));
    insert.X_CM = SimTK::Transform(R_insert, -(R_insert * insertOrigin));
    const std::string f = writeForeign(meshes + "femoral_component.stl", femoral, dir + "/femoral_cad.stl");
    const std::string i = writeForeign(meshes + "insert_articular.stl", insert, dir + "/insert_cad.stl");
    const std::string b = writeForeign(meshes + "insert_backing.stl", insert, dir + "/backing_cad.stl");
    const std::string study = dir + "/foreign.toml";
    std::ofstream(study) <<
        "[implant]\nfemoral = \"" + f + "\"\ninsert = \"" + i + "\"\nbacking = \"" + b +
            "\"\nunit = \"m\"\nside = \"left\"\n"
            "femoral_frame = { axes = [\"-x\", \"z\", \"y\"], origin_mm = [12.5, -30.0, 7.25] }\n"
            "insert_frame = { rotation_deg = [20.0, -35.0, 110.0], origin_mm = [-41.0, 17.0, 90.5] }\n"
            "[waveforms]\nfile = \"" + source + "/rigs/amti/default_waveforms.csv\"\n";
    return readStudy(study);
}

TEST(AmtiPlacement, TheDefaultImplantInForeignFramesGivesTheNativeResult) {
    const std::string source = KNEEWEAR_SOURCE_DIR;
    const std::string dir = getTestDirectory();
    // Fixed 0.25 Mc steps: the same 20 simulations, every 5 Mc measure
    // within 1e-4 (measured: 6e-6; the foreign files round the geometry to
    // float metres, ~1e-8 m, against deflections of ~20 um).
    Study nativeStudy = readStudy(source + "/rigs/amti/default.toml"), foreignStudy = makeForeignStudy(dir);
    nativeStudy.evolution.method = foreignStudy.evolution.method = EvolutionRule::Method::Fixed;
    const DriverResult native = runStudy(nativeStudy, dir + "/native_fixed");
    const DriverResult foreign = runStudy(foreignStudy, dir + "/foreign_fixed");
    ASSERT_EQ(foreign.steps.size(), native.steps.size());
    ASSERT_EQ(native.steps.size(), 20u);
    // An area counts the elements deeper than 0.01 mm: round-off may move
    // one across it, so areas agree to two elements' area on the way and to
    // 1e-4 at the end.
    for (size_t k = 0; k < native.steps.size(); ++k) {
        const auto& a = native.steps[k].measures;
        const auto& c = foreign.steps[k].measures;
        ASSERT_EQ(a.size(), c.size());
        for (size_t r = 0; r < a.size(); ++r) {  // medial, lateral, total
            EXPECT_NEAR(c[r].wearVolume / a[r].wearVolume, 1, 1e-4) << k << " " << r;
            EXPECT_NEAR(c[r].damageVolume / a[r].damageVolume, 1, 1e-4) << k << " " << r;
            EXPECT_NEAR(c[r].wearDepth / a[r].wearDepth, 1, 2e-4) << k << " " << r;
            EXPECT_NEAR(c[r].damageDepth / a[r].damageDepth, 1, 1e-4) << k << " " << r;
            EXPECT_NEAR(c[r].damageArea, a[r].damageArea, 2 * kLargestElementArea) << k << " " << r;
        }
    }
    for (size_t r = 0; r < 3; ++r) {
        const DamageMeasures &a = native.steps.back().measures[r], &c = foreign.steps.back().measures[r];
        EXPECT_NEAR(c.damageArea / a.damageArea, 1, 1e-4) << r;
        EXPECT_NEAR(c.wearDepth / a.wearDepth, 1, 1e-4) << r;
    }
}

TEST(AmtiPlacement, VariableStepsInForeignFramesEndAtTheNativeResult) {
    // The default variable steps choose each step from the largest surface
    // change: that round-off moves an element's first contact from one
    // simulation to the next and the step sequences part (measured: 35
    // native, 34 foreign). The 5 Mc result still agrees (measured: volumes
    // within 4e-6, depths 4e-4). The area counts the elements past the
    // 0.01 mm detection depth, so parted sequences move rim elements across
    // it: within 1 % (measured: 6e-4 of the area; 4.3e-3, 2.7 of the largest
    // elements, on the lateral condyle after the trust region became a
    // speed, which changed the round-off; once, in a loaded full suite, more
    // than 6 elements, not reproduced in four reruns).
    const std::string source = KNEEWEAR_SOURCE_DIR;
    const std::string dir = getTestDirectory();
    const Study foreignStudy = makeForeignStudy(dir);
    const DriverResult native = runStudy(readStudy(source + "/rigs/amti/default.toml"), dir + "/native");
    const DriverResult foreign = runStudy(foreignStudy, dir + "/foreign");
    EXPECT_LE(std::abs(static_cast<int>(foreign.steps.size()) - static_cast<int>(native.steps.size())), 2);
    const auto& a = native.steps.back().measures;
    const auto& c = foreign.steps.back().measures;
    for (size_t r = 0; r < a.size(); ++r) {
        EXPECT_NEAR(c[r].wearVolume / a[r].wearVolume, 1, 1e-4) << r;
        EXPECT_NEAR(c[r].damageVolume / a[r].damageVolume, 1, 1e-4) << r;
        EXPECT_NEAR(c[r].damageDepth / a[r].damageDepth, 1, 2e-3) << r;
        EXPECT_NEAR(c[r].damageArea / a[r].damageArea, 1, 1e-2) << r;
    }
}

// kneewear verify fe's steps at the static pose: the foundation, and the FE
// layer (2 layers, the project's linear UHMWPE) from the placed meshes.
std::pair<FoundationField, FeLayerVerification> verifyAtStaticPose(const Study& study) {
    std::unique_ptr<Rig> rig = makeRig(study);
    SimTK::State s = rig->findStaticPose();
    const ElasticFoundationContact& contact = rig->getContact();
    contact.getLayerBody().getMatterSubsystem().getSystem().realize(s, SimTK::Stage::Velocity);
    const FoundationField ef = summarizeFoundation(contact, s);
    const SurfaceMesh& top = contact.getLayerSurface();
    const std::vector<double> depths = calcDepthsToBacking(top, loadPlacedSurfaceMesh(study.backingMesh, study.insertPlacement));
    FeVerificationOptions options;
    options.layers = 2;
    return {ef, verifyFeLayer(top, contact.getParameters().regions, depths, findRigidSurfaceInLayer(contact, s),
                              ef.loads.back().force, options)};
}

TEST(AmtiPlacement, TheDefaultImplantInForeignFramesVerifiesAsNative) {
    // Forces, areas, peak pressures and the subsurface maximum per condyle
    // within 1e-3 (the float-metre files move vertices by ~1e-8 m).
    const std::string source = KNEEWEAR_SOURCE_DIR;
    const auto [efNative, feNative] = verifyAtStaticPose(readStudy(source + "/rigs/amti/default.toml"));
    const auto [efForeign, feForeign] = verifyAtStaticPose(makeForeignStudy(getTestDirectory()));
    for (size_t k = 0; k < 3; ++k) {
        for (const auto& [a, b] : {std::pair{efNative.loads[k], efForeign.loads[k]},
                                   std::pair{feNative.loadMatched.loads[k], feForeign.loadMatched.loads[k]},
                                   std::pair{feNative.samePose.loads[k], feForeign.samePose.loads[k]}}) {
            EXPECT_NEAR(b.force / a.force, 1, 1e-3) << k;
            EXPECT_NEAR(b.contactArea / a.contactArea, 1, 1e-3) << k;
            EXPECT_NEAR(b.peakPressure / a.peakPressure, 1, 1e-3) << k;
        }
        EXPECT_NEAR(feForeign.subsurface[k].vonMises / feNative.subsurface[k].vonMises, 1, 1e-3) << k;
        EXPECT_NEAR(feForeign.subsurface[k].vonMisesDepth, feNative.subsurface[k].vonMisesDepth, 1e-6) << k;
    }
}

}  // namespace
}  // namespace kneewear
