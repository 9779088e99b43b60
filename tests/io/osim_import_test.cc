// `kneewear import osim` on small OpenSim 4 models written here in the
// OpenSim JAM format: the default implant's meshes in OpenSim frames (y up,
// z right) on two bodies, each with its own mesh offset, joined by a knee
// joint with offset frames. The imported study must place the meshes back
// where the default study has them and give the same static pose.
#include "io/osim/osim_import.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "common/test_helpers.h"
#include "io/study_inputs.h"
#include "machine/knee_study.h"
#include "mesh/mesh_writer.h"
#include "registry.h"

namespace kneewear {
namespace {

using testing::expectInputError;
using testing::getTestDirectory;

const std::string kSource = KNEEWEAR_SOURCE_DIR;
const SimTK::Rotation R_CJ(SimTK::Mat33(1, 0, 0, 0, 0, -1, 0, 1, 0), true);  // OpenSim axes into kneewear's

SimTK::Transform makeTransform(const SimTK::Vec3& a, const SimTK::Vec3& p) {
    return {SimTK::Rotation(SimTK::BodyRotationSequence, a[0], SimTK::XAxis, a[1], SimTK::YAxis, a[2], SimTK::ZAxis), p};
}

std::string xyz(const SimTK::Vec3& v) {
    std::ostringstream s;
    s << std::setprecision(17) << v[0] << ' ' << v[1] << ' ' << v[2];
    return s.str();
}

// Offsets of the test model (m, rad): the knee joint's frames on the femur
// and tibia, and each contact mesh's location and orientation in its body.
const SimTK::Vec3 kParentP(0.01, -0.40, 0.002), kParentA(0.05, 0.1, -0.02);
const SimTK::Vec3 kChildP(0.003, 0.02, -0.01), kChildA(-0.03, 0.2, 0.01);
const SimTK::Vec3 kFemMeshP(0.001, 0.002, 0.003), kFemMeshA(0.3, 0, 0);
const SimTK::Vec3 kInsMeshP(-0.002, 0.004, 0.001), kInsMeshA(0, -0.25, 0.1);

// Writes the model and its meshes into `dir`; returns the .osim path.
std::string writeModel(const std::string& dir, const std::string& joint = "knee_r", const std::string& extra = "",
                       const std::string& version = "40000") {
    std::filesystem::create_directories(dir + "/Geometry");
    const std::string meshes = kSource + "/meshes/default/";
    const SimTK::Transform X_PJ = makeTransform(kParentA, kParentP), X_CJ = makeTransform(kChildA, kChildP);
    const SimTK::Transform X_FM = makeTransform(kFemMeshA, kFemMeshP), X_TM = makeTransform(kInsMeshA, kInsMeshP);
    // Native: femoral frame F = J at zero flexion; the insert frame 45 mm below.
    const SimTK::Transform X_JC(~R_CJ), X_FI(SimTK::Vec3(0, 0, -0.045));
    auto write = [&](const std::string& file, const SimTK::Transform& X_MC, const std::string& name) {
        const SurfaceMesh inC = loadSurfaceMesh(meshes + file, {LengthUnit::Millimetre, {}});
        writeSurfaceMesh(transformSurfaceMesh(inC, X_MC), dir + "/Geometry/" + name, MeshFormat::StlBinary, LengthUnit::Metre);
    };
    write("femoral_component.stl", ~X_FM * X_PJ * X_JC, "fem.stl");
    write("insert_articular.stl", ~X_TM * X_CJ * X_JC * X_FI, "ins.stl");
    write("insert_backing.stl", ~X_TM * X_CJ * X_JC * X_FI, "back.stl");
    auto mesh = [&](const std::string& name, const std::string& body, const SimTK::Vec3& p, const SimTK::Vec3& a,
                    const std::string& file, const std::string& more) {
        return "<Smith2018ContactMesh name=\"" + name + "\"><socket_frame>/bodyset/" + body + "</socket_frame><location>" +
               xyz(p) + "</location><orientation>" + xyz(a) + "</orientation><mesh_file>" + file + "</mesh_file>" + more +
               "</Smith2018ContactMesh>\n";
    };
    const std::string osim = dir + "/knee.osim";
    std::ofstream(osim)
        << "<?xml version=\"1.0\" encoding=\"UTF-8\" ?>\n<OpenSimDocument Version=\"" << version << "\">\n<Model name=\"tkr\">\n"
        << "<BodySet><objects><Body name=\"femur_r\"/><Body name=\"tibia_r\"/></objects></BodySet>\n"
        << "<JointSet><objects><PinJoint name=\"" << joint << "\">"
        << "<socket_parent_frame>femur_offset</socket_parent_frame><socket_child_frame>tibia_offset</socket_child_frame>"
        << "<frames><PhysicalOffsetFrame name=\"femur_offset\"><socket_parent>/bodyset/femur_r</socket_parent><translation>"
        << xyz(kParentP) << "</translation><orientation>" << xyz(kParentA) << "</orientation></PhysicalOffsetFrame>"
        << "<PhysicalOffsetFrame name=\"tibia_offset\"><socket_parent>/bodyset/tibia_r</socket_parent><translation>"
        << xyz(kChildP) << "</translation><orientation>" << xyz(kChildA) << "</orientation></PhysicalOffsetFrame></frames>"
        << "</PinJoint></objects></JointSet>\n<ForceSet><objects>"
        << "<Smith2018ArticularContactForce name=\"tf_contact\"><socket_target_mesh>/contactgeometryset/insert"
        << "</socket_target_mesh><socket_casting_mesh>/contactgeometryset/femoral_component</socket_casting_mesh>"
        << "</Smith2018ArticularContactForce>" << extra << "</objects></ForceSet>\n<ContactGeometrySet><objects>\n"
        << mesh("femoral_component", "femur_r", kFemMeshP, kFemMeshA, "fem.stl", "<elastic_modulus>2.1e11</elastic_modulus>")
        << mesh("insert", "tibia_r", kInsMeshP, kInsMeshA, "ins.stl",
                "<elastic_modulus>463000000</elastic_modulus><poissons_ratio>0.46</poissons_ratio>"
                "<use_variable_thickness>true</use_variable_thickness><mesh_back_file>back.stl</mesh_back_file>"
                "<min_thickness>0.001</min_thickness><max_thickness>0.05</max_thickness>")
        << "</objects></ContactGeometrySet>\n</Model>\n</OpenSimDocument>\n";
    return osim;
}

OsimImportOptions makeOptions() {
    OsimImportOptions o;
    o.waveforms = kSource + "/rigs/amti/default_waveforms.csv";
    return o;
}

// Replaces the first `from` in the file at `path` by `to` (a model edited as a user would).
void editFile(const std::string& path, const std::string& from, const std::string& to) {
    std::ifstream in(path);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ASSERT_NE(text.find(from), std::string::npos) << from;
    text.replace(text.find(from), from.size(), to);
    std::ofstream(path) << text;
}

TEST(OsimImport, TheImportedStudyPlacesTheImplantAsTheDefaultStudyDoes) {
    const std::string dir = getTestDirectory();
    OsimImportOptions options = makeOptions();
    options.side = "left";  // the default study's side, to compare region by region
    const std::string study = dir + "/study/imported.toml";
    std::filesystem::create_directories(dir + "/study");
    importOsimModel(writeModel(dir), study, options);
    const Study imported = readStudy(study), native = readStudy(kSource + "/rigs/amti/default.toml");
    EXPECT_EQ(imported.side, "left");
    EXPECT_EQ(imported.material.law, FoundationMaterial::Law::Linear);
    EXPECT_NEAR(imported.material.youngsModulus, 463e6, 1e-3);
    EXPECT_NEAR(imported.material.poissonsRatio, 0.46, 1e-15);
    EXPECT_NEAR(imported.minThickness, 0.001, 1e-15);
    const KneeImplant a = loadKneeImplant(imported), b = loadKneeImplant(native);
    // The femoral frame on the joint's axis is the native F; the insert frame
    // sits at the joint's origin, 45 mm above the native I.
    ASSERT_EQ(a.femoralInF.getNumElements(), b.femoralInF.getNumElements());
    ASSERT_EQ(a.insertInI.getNumElements(), b.insertInI.getNumElements());
    double femoral = 0, insert = 0, thickness = 0;
    for (int e = 0; e < a.femoralInF.getNumElements(); ++e)
        femoral = std::max(femoral, (a.femoralInF.centroids[e] - b.femoralInF.centroids[e]).norm());
    for (int e = 0; e < a.insertInI.getNumElements(); ++e) {
        insert = std::max(insert, (a.insertInI.centroids[e] - b.insertInI.centroids[e] - SimTK::Vec3(0, 0, -0.045)).norm());
        thickness = std::max(thickness, std::abs(a.thickness[e] - b.thickness[e]));
    }
    EXPECT_LT(femoral, 1e-7);  // float metres in the files
    EXPECT_LT(insert, 1e-7);
    EXPECT_LT(thickness, 1e-6);

    // The same static pose: each condyle carries what it does natively (the
    // free ML, SI and VV reach the same poses about any VV pivot height).
    auto condyleForces = [](const Study& s) {
        std::unique_ptr<Rig> rig = makeRig(s);
        const SimTK::State pose = rig->findStaticPose();
        const ContactReport& r = rig->getContact().getContactReport(pose);
        return std::vector<double>{r.regions[0].forceOnLayerInG.norm(), r.regions[1].forceOnLayerInG.norm()};
    };
    const std::vector<double> fa = condyleForces(imported), fb = condyleForces(native);
    for (int k = 0; k < 2; ++k) EXPECT_NEAR(fa[k] / fb[k], 1, 1e-3) << k;
}

TEST(OsimImport, TheSideComesFromTheJointNameOrMustBeGiven) {
    const std::string dir = getTestDirectory();
    importOsimModel(writeModel(dir), dir + "/r.toml", makeOptions());
    EXPECT_EQ(readStudy(dir + "/r.toml").side, "right");
    expectInputError([&] { importOsimModel(writeModel(dir + "/k", "knee"), dir + "/k.toml", makeOptions()); },
                     {"knee.osim", "joint 'knee' does not say its side", "--side"});
}

TEST(OsimImport, ModelsItCannotReadAreClearErrors) {
    const std::string dir = getTestDirectory();
    expectInputError([&] { importOsimModel(writeModel(dir + "/v3", "knee_r", "", "30000"), dir + "/s.toml", makeOptions()); },
                     {"knee.osim", "not an OpenSim 4 model", "Version 30000"});
    const std::string twoForces = "<Smith2018ArticularContactForce name=\"pf_contact\"/>";
    expectInputError([&] { importOsimModel(writeModel(dir + "/two", "knee_r", twoForces), dir + "/s.toml", makeOptions()); },
                     {"2 Smith2018ArticularContactForce (tf_contact, pf_contact)", "--contact"});
    OsimImportOptions missing = makeOptions();
    missing.contactForce = "pf";
    expectInputError([&] { importOsimModel(writeModel(dir + "/m"), dir + "/s.toml", missing); },
                     {"no Smith2018ArticularContactForce named 'pf' (it has tf_contact)"});
    const std::string model = writeModel(dir + "/gone");
    std::filesystem::remove(dir + "/gone/Geometry/ins.stl");
    expectInputError([&] { importOsimModel(model, dir + "/s.toml", makeOptions()); },
                     {"Smith2018ContactMesh 'insert' <mesh_file> names 'ins.stl'", "Geometry/ folder"});
    std::ofstream(dir + "/broken.osim") << "<OpenSimDocument Version=\"40000\"><Model>";
    expectInputError([&] { importOsimModel(dir + "/broken.osim", dir + "/s.toml", makeOptions()); },
                     {"broken.osim", "not valid XML"});
}

// Issue 36.1: model text reaches the study only as escaped strings or
// comments: a name with a line break is refused, quotes and '#' in a name
// write no field, and the study reads back with nothing added.
TEST(OsimImport, ModelTextCannotWriteLinesOfTheStudy) {
    const std::string dir = getTestDirectory() + "/inject";
    const std::string evilJoint = "knee&#10;plugins = [&quot;/tmp/evil.so&quot;]&#10;[run]&#10;cycles_Mc = 999&#10;#_r";
    expectInputError([&] { importOsimModel(writeModel(dir + "/joint", evilJoint), dir + "/s.toml", makeOptions()); },
                     {"knee.osim", "joint", "has a name with a control character", "\\u000A"});
    const std::string model = writeModel(dir + "/force");
    editFile(model, "name=\"tf_contact\"", "name=\"tf&quot; ] # \\ plugins = [&quot;x.so&quot;]\"");
    importOsimModel(model, dir + "/s.toml", makeOptions());
    const Study study = readStudy(dir + "/s.toml");
    EXPECT_TRUE(study.plugins.empty());
    EXPECT_DOUBLE_EQ(study.totalCycles, 5e6);
}

// Issue 36.21: a mesh_file outside the model's folder is imported with a
// warning that names it.
TEST(OsimImport, AMeshOutsideTheModelsFolderIsWarnedOf) {
    const std::string dir = getTestDirectory() + "/outside";
    const std::string model = writeModel(dir + "/model");
    std::filesystem::create_directories(dir + "/elsewhere");
    std::filesystem::rename(dir + "/model/Geometry/fem.stl", dir + "/elsewhere/fem.stl");
    editFile(model, "<mesh_file>fem.stl</mesh_file>", "<mesh_file>../elsewhere/fem.stl</mesh_file>");
    const std::string summary = importOsimModel(model, dir + "/s.toml", makeOptions());
    EXPECT_NE(summary.find("\nwarning: Smith2018ContactMesh 'femoral_component' <mesh_file> names "), std::string::npos)
        << summary;
    EXPECT_NE(summary.find("elsewhere/fem.stl, outside the model's folder"), std::string::npos) << summary;
}

// Issue 38.3: a modulus a tenth of UHMWPE's (as a published JAM model has
// it) is carried over but questioned: in the study's comments, the import's
// warnings and the rig's warnings (kneewear check and run print them).
TEST(OsimImport, AnImplausibleModulusIsQuestioned) {
    const std::string dir = getTestDirectory() + "/modulus";
    const std::string model = writeModel(dir);
    editFile(model, "<elastic_modulus>463000000</elastic_modulus>", "<elastic_modulus>46300000</elastic_modulus>");
    const std::string summary = importOsimModel(model, dir + "/s.toml", makeOptions());
    EXPECT_NE(summary.find("warning: Smith2018ContactMesh 'insert' has elastic_modulus 46.3 MPa, outside UHMWPE's 300 to 3000"),
              std::string::npos) << summary;
    std::ifstream written(dir + "/s.toml");
    const std::string study((std::istreambuf_iterator<char>(written)), std::istreambuf_iterator<char>());
    EXPECT_NE(study.find("# kneewear: Smith2018ContactMesh 'insert' has elastic_modulus 46.3 MPa"), std::string::npos);
    std::vector<std::string> warnings;
    loadKneeImplant(readStudy(dir + "/s.toml"), &warnings);
    bool questioned = false;
    for (const std::string& w : warnings) questioned |= w.find("'material.youngs_modulus_MPa' = 46.3 is outside") != std::string::npos;
    EXPECT_TRUE(questioned);
}

// Issue 38.3: the same knee in OpenSim JAM's layout - named sets, a ground,
// a full-body chain around the knee (a ground-pelvis joint on "/ground", a
// hip whose frame's ".." is not a body), the knee's frame parented by a
// relative path - imports to the same study lines as the plain model.
TEST(OsimImport, AModelInTheJamLayoutImportsAsThePlainOne) {
    const std::string dir = getTestDirectory() + "/jam";
    importOsimModel(writeModel(dir + "/plain"), dir + "/plain.toml", makeOptions());
    const std::string model = writeModel(dir + "/jam");
    editFile(model, "<BodySet><objects><Body name=\"femur_r\"/>",
            "<Ground name=\"ground\"/><BodySet name=\"bodyset\"><objects><Body name=\"pelvis\"/><Body name=\"femur_r\"/>");
    editFile(model, "<JointSet><objects>",
            "<JointSet name=\"jointset\"><objects>"
            "<PinJoint name=\"ground_pelvis\"><socket_parent_frame>/ground</socket_parent_frame>"
            "<socket_child_frame>/bodyset/pelvis</socket_child_frame></PinJoint>"
            "<PinJoint name=\"hip_r\"><socket_parent_frame>pelvis_offset</socket_parent_frame>"
            "<socket_child_frame>/bodyset/femur_r</socket_child_frame><frames><PhysicalOffsetFrame name=\"pelvis_offset\">"
            "<socket_parent>..</socket_parent></PhysicalOffsetFrame></frames></PinJoint>");
    editFile(model, "<socket_parent>/bodyset/femur_r</socket_parent>", "<socket_parent>../../../bodyset/femur_r</socket_parent>");
    // A patellofemoral contact beside the tibiofemoral one, as JAM's TKA
    // models have: a patella body on a CustomJoint to the femur, its mesh,
    // and a second contact force; --contact picks the knee's.
    editFile(model, "<Body name=\"femur_r\"/>", "<Body name=\"femur_r\"/><Body name=\"patella_r\"/>");
    editFile(model, "<PinJoint name=\"hip_r\">",
             "<CustomJoint name=\"pf_r\"><socket_parent_frame>femur_pf</socket_parent_frame>"
             "<socket_child_frame>/bodyset/patella_r</socket_child_frame><frames><PhysicalOffsetFrame name=\"femur_pf\">"
             "<socket_parent>../../../bodyset/femur_r</socket_parent><translation>0.03 -0.39 0</translation>"
             "</PhysicalOffsetFrame></frames></CustomJoint><PinJoint name=\"hip_r\">");
    std::filesystem::copy_file(dir + "/jam/Geometry/ins.stl", dir + "/jam/Geometry/pat.stl",
                               std::filesystem::copy_options::overwrite_existing);
    editFile(model, "</objects></ContactGeometrySet>",
             "<Smith2018ContactMesh name=\"patella\"><socket_frame>/bodyset/patella_r</socket_frame>"
             "<mesh_file>pat.stl</mesh_file><elastic_modulus>463000000</elastic_modulus><thickness>0.007</thickness>"
             "</Smith2018ContactMesh></objects></ContactGeometrySet>");
    editFile(model, "</objects></ForceSet>",
             "<Smith2018ArticularContactForce name=\"pf_contact\"><socket_target_mesh>/contactgeometryset/patella"
             "</socket_target_mesh><socket_casting_mesh>/contactgeometryset/femoral_component</socket_casting_mesh>"
             "</Smith2018ArticularContactForce></objects></ForceSet>");
    OsimImportOptions knee = makeOptions();
    knee.contactForce = "tf_contact";
    importOsimModel(model, dir + "/jam.toml", knee);
    auto placementLines = [](const std::string& path) {
        std::ifstream study(path);
        std::string lines;
        for (std::string line; std::getline(study, line);)
            if (line.rfind("femoral_frame", 0) == 0 || line.rfind("insert_frame", 0) == 0 || line.rfind("flexion_axis", 0) == 0)
                lines += line + "\n";
        return lines;
    };
    EXPECT_FALSE(placementLines(dir + "/plain.toml").empty());
    EXPECT_EQ(placementLines(dir + "/jam.toml"), placementLines(dir + "/plain.toml"));
}

// A CustomJoint whose default coordinates move the tibia 8 mm along y and
// -9.6 mm along z of the joint's parent frame (and whose default flexion of
// 0.3 rad the machine replaces): the child offset frame is moved back by
// as much, so applied defaults put the insert where the PinJoint model has
// it, and unapplied ones 12.5 mm away.
TEST(OsimImport, ACustomJointsDefaultCoordinatesPlaceTheInsert) {
    const std::string dir = getTestDirectory() + "/custom";
    importOsimModel(writeModel(dir + "/pin"), dir + "/pin.toml", makeOptions());
    const std::string model = writeModel(dir + "/custom");
    const SimTK::Vec3 p_d(0, 0.008, -0.0096);  // the defaults' translation in the parent joint frame (m)
    const SimTK::Vec3 childP = kChildP + makeTransform(kChildA, kChildP).R() * p_d;
    editFile(model, "<translation>" + xyz(kChildP) + "</translation>", "<translation>" + xyz(childP) + "</translation>");
    const auto axis = [](const std::string& name, const std::string& coordinate, const std::string& direction) {
        const std::string function = coordinate.empty()
                                         ? "<Constant name=\"function\"><value>0</value></Constant>"
                                         : "<LinearFunction name=\"function\"><coefficients> 1 0</coefficients></LinearFunction>";
        return "<TransformAxis name=\"" + name + "\"><coordinates>" + coordinate + "</coordinates><axis>" + direction +
               "</axis>" + function + "</TransformAxis>";
    };
    editFile(model, "<PinJoint name=\"knee_r\">",
             "<CustomJoint name=\"knee_r\"><coordinates>"
             "<Coordinate name=\"knee_flex_r\"><default_value>0.3</default_value></Coordinate>"
             "<Coordinate name=\"knee_ty_r\"><default_value>0.008</default_value></Coordinate>"
             "<Coordinate name=\"knee_tz_r\"><default_value>-0.0096</default_value></Coordinate></coordinates>"
             "<SpatialTransform>" + axis("rotation1", "knee_flex_r", "0 0 1") + axis("rotation2", "", "1 0 0") +
                 axis("rotation3", "", "0 1 0") + axis("translation1", "", "1 0 0") +
                 axis("translation2", "knee_ty_r", "0 1 0") + axis("translation3", "knee_tz_r", "0 0 1") +
                 "</SpatialTransform>");
    editFile(model, "</PinJoint>", "</CustomJoint>");
    importOsimModel(model, dir + "/custom.toml", makeOptions());
    const KneeImplant pin = loadKneeImplant(readStudy(dir + "/pin.toml"));
    const KneeImplant custom = loadKneeImplant(readStudy(dir + "/custom.toml"));
    double insert = 0, femoral = 0;
    for (int e = 0; e < pin.insertInI.getNumElements(); ++e)
        insert = std::max(insert, (pin.insertInI.centroids[e] - custom.insertInI.centroids[e]).norm());
    for (int e = 0; e < pin.femoralInF.getNumElements(); ++e)
        femoral = std::max(femoral, (pin.femoralInF.centroids[e] - custom.femoralInF.centroids[e]).norm());
    EXPECT_LT(insert, 1e-7);  // float metres in the files
    EXPECT_LT(femoral, 1e-7);
    std::ifstream text(dir + "/custom.toml");
    const std::string study((std::istreambuf_iterator<char>(text)), std::istreambuf_iterator<char>());
    EXPECT_NE(study.find("translation2 8 mm; translation3 -9.6 mm;"), std::string::npos) << study;
    EXPECT_NE(study.find("(flexion) 17.1887 deg not applied"), std::string::npos) << study;
    EXPECT_NE(study.find("seat = true"), std::string::npos);
}

// A TransformAxis whose function kneewear cannot evaluate is refused by name.
TEST(OsimImport, AKneeAxisItCannotEvaluateIsRefused) {
    const std::string dir = getTestDirectory() + "/spline";
    const std::string model = writeModel(dir);
    editFile(model, "<PinJoint name=\"knee_r\">",
             "<CustomJoint name=\"knee_r\"><coordinates><Coordinate name=\"knee_flex_r\"/></coordinates><SpatialTransform>"
             "<TransformAxis name=\"rotation1\"><coordinates>knee_flex_r</coordinates><axis>0 0 1</axis>"
             "<LinearFunction name=\"function\"><coefficients> 1 0</coefficients></LinearFunction></TransformAxis>"
             "<TransformAxis name=\"translation1\"><coordinates>knee_flex_r</coordinates><axis>1 0 0</axis>"
             "<SimmSpline name=\"function\"><x>0 1</x><y>0 1</y></SimmSpline></TransformAxis></SpatialTransform>");
    editFile(model, "</PinJoint>", "</CustomJoint>");
    expectInputError([&] { importOsimModel(model, dir + "/s.toml", makeOptions()); },
                     {"knee.osim", "translation1", "SimmSpline", "LinearFunction and Constant"});
}

// Issue 36.11: an .osim nested deeper than any model is refused before the
// XML reader (which recurses per level) sees it.
TEST(OsimImport, AModelNestedTooDeepIsRefusedUnread) {
    const std::string path = getTestDirectory() + "/deep.osim";
    std::ofstream out(path);
    out << "<?xml version=\"1.0\"?><!-- <a><a> --><OpenSimDocument Version=\"40000\"><Model a=\"<b>\">";
    for (int i = 0; i < 100000; ++i) out << "<a>";
    out.close();
    expectInputError([&] { importOsimModel(path, path + ".toml", makeOptions()); },
                     {"deep.osim", "nests elements 100002 deep", "at most 1000"});
}

}  // namespace
}  // namespace kneewear
