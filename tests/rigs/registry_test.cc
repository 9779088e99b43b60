// Rigs as plugins: a third machine defined only in this file - a ball-on-
// plate reciprocating wear tester - is registered and run through the public
// API (registry, Study, QuasiStaticEquilibrium, DamageDriver), with no change
// to plugin/. Its wear volume has a closed form, Archard (E4):
//     V = k N F s,   s = 4 A per cycle of x(t) = A sin(2 pi t / T),
// with the n frames' sampled sliding distance sum_i |v_i| T/n in place of 4 A.
#include "registry.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdlib>
#include <filesystem>

#include <algorithm>
#include <cmath>
#include <functional>

#include "common/test_helpers.h"
#include "driver/damage_driver.h"
#include "io/study_section.h"
#include "machine/quasi_static_equilibrium.h"
#include "machine/waveform_axis.h"
#include "mesh/layer_thickness.h"
#include "mesh/mesh_generators.h"
#include "units/units.h"

namespace kneewear {
namespace {

using testing::expectInputError;

constexpr double kAmplitude = 5e-3, kBallRadius = 0.015;  // m

PeriodicSpline sampleCycle(const std::function<double(double)>& f) {
    std::vector<double> t, y;
    for (int i = 0; i < 100; ++i) {
        t.push_back(i / 100.0);
        y.push_back(f(t.back()));
    }
    return PeriodicSpline(t, y, 1.0);
}

// Ground -> Slider x (reciprocating motion) -> Slider z (load) -> ball; the
// plate (the worn layer) is fixed to ground.
class BallOnPlateRig : public Rig {
public:
    explicit BallOnPlateRig(double load) : m_load(load) {
        const SimTK::Body::Rigid body(SimTK::MassProperties(1, SimTK::Vec3(0), SimTK::UnitInertia(1)));
        SimTK::MobilizedBody::Slider x(m_matter.updGround(), SimTK::Transform(), body, SimTK::Transform());
        WaveformMotion(x, sampleCycle([](double t) { return kAmplitude * std::sin(2 * SimTK::Pi * t); }));
        const SimTK::Transform X_z(SimTK::Rotation(SimTK::UnitVec3(0, 0, 1), SimTK::XAxis));
        m_z = SimTK::MobilizedBody::Slider(x, SimTK::Transform(X_z.R(), SimTK::Vec3(0, 0, kBallRadius)), body, X_z);
        const PeriodicSpline down = sampleCycle([load](double) { return -load; });
        WaveformMobilityForce(m_forces, m_z, 0, down);
        SurfaceMesh plate = makeRectangleMesh(0.04, 0.02, 80, 40);
        ElasticFoundationParameters params;
        params.thickness = makeUniformThickness(plate, 0.006);
        params.damage = m_damage;
        m_contact = std::make_unique<ElasticFoundationContact>(m_forces, m_z, makeIcosphereMesh(kBallRadius, 5),
                                                               m_matter.updGround(), std::move(plate), std::move(params));
        m_system.realizeTopology();
        EquilibriumSettings settings;
        settings.owner = "BallOnPlateRig";
        settings.calcForceScale = [load](const SimTK::State&) { return load; };
        settings.seatAxis = 0;
        m_equilibrium = std::make_unique<QuasiStaticEquilibrium>(
            m_system, *m_contact,
            std::vector<EquilibriumAxis>{{m_z, "z", false, 0.05, [down](const SimTK::State& s) { return down.calcValue(s.getTime()); }}},
            settings);
    }
    std::string getName() const override { return "ball-on-plate"; }
    const ElasticFoundationContact& getContact() const override { return *m_contact; }
    DamageField& updDamageField() override { return *m_damage; }
    double getCycleDuration() const override { return 1.0; }
    SimTK::State findStaticPose() override { return m_equilibrium->findStaticPose(); }
    std::vector<SimTK::State> simulateCycle(const SimTK::State& start, int n) override {
        return m_equilibrium->simulateCycle(start, n, 1.0);
    }
    std::vector<FrameOutput> calcFrameOutputs(const SimTK::State& s) const override {
        return {{"load_N", m_load}, {"z_mm", m_z.getOneQ(s, 0) * 1e3}};
    }

private:
    double m_load;
    SimTK::MultibodySystem m_system;
    SimTK::SimbodyMatterSubsystem m_matter{m_system};
    SimTK::GeneralForceSubsystem m_forces{m_system};
    SimTK::MobilizedBody::Slider m_z;
    std::shared_ptr<DamageField> m_damage = std::make_shared<DamageField>(80 * 40 * 2);
    std::unique_ptr<ElasticFoundationContact> m_contact;
    std::unique_ptr<QuasiStaticEquilibrium> m_equilibrium;
};

void registerBallOnPlate() {
    for (const RigType& t : getRigTypes())
        if (t.name == "ball-on-plate") return;
    addRigType({"ball-on-plate", "Reciprocating ball-on-plate wear tester (test only)", "",
                [](const Study& study, std::vector<std::string>*) -> std::unique_ptr<Rig> {
                    StudySection station(study.station, "station", study.source);
                    const double load = station.number("load_N", 100, 1e-3, 1e5);
                    station.rejectUnknown();
                    return std::make_unique<BallOnPlateRig>(load);
                },
                {"station", "wear", "evolution", "run"}});
}

}  // namespace

TEST(RigRegistry, BuiltInRigsAreListedWithDescriptionsAndExamples) {
    std::vector<std::string> names;
    for (const RigType& t : getRigTypes()) {
        names.push_back(t.name);
        EXPECT_FALSE(t.description.empty()) << t.name;
        if (!t.exampleStudy.empty()) {
            EXPECT_EQ(readStudy(t.exampleStudy).rig, t.name);
        }
    }
    EXPECT_NE(std::find(names.begin(), names.end(), "amti"), names.end());
    EXPECT_NE(std::find(names.begin(), names.end(), "iso14243-1"), names.end());
}

TEST(RigRegistry, AThirdRigDefinedInATestRunsThroughThePublicApi) {
    registerBallOnPlate();
    Study study;
    study.source = "ball-on-plate test study";
    study.rig = "ball-on-plate";
    study.station = {{"load_N", 200.0}};
    const std::unique_ptr<Rig> rig = makeRig(study);
    ASSERT_EQ(rig->getName(), "ball-on-plate");

    DriverSettings settings;
    settings.laws.wearFactor = wearFactorSiFromMm3PerNm(2.59e-7);
    settings.laws.creepEnabled = false;
    settings.evolution.method = EvolutionRule::Method::None;
    settings.totalCycles = 1e6;
    settings.framesPerCycle = 40;
    double slidingDistance = 0;  // sum_i |v_i| T / n of the ball over one cycle
    const DriverResult result = DamageDriver(*rig, settings).run(false, [&](const StepRecord&, const SimulationView& v) {
        for (const SimTK::State& s : v.frames)
            slidingDistance += std::abs(kAmplitude * 2 * SimTK::Pi * std::cos(2 * SimTK::Pi * s.getTime())) / 40;
        EXPECT_EQ(rig->calcFrameOutputs(v.frames[0]).size(), 2u);
    });
    EXPECT_NEAR(slidingDistance / (4 * kAmplitude), 1, 0.01);  // sampled vs exact 4 A
    const double expected = settings.laws.wearFactor * settings.totalCycles * 200.0 * slidingDistance;
    // The contact carries the load to 1e-4; the slip is the ball's speed
    // (no rotation) up to the faceted sphere's contact normal.
    EXPECT_NEAR(result.steps.back().measures.back().wearVolume / expected, 1, 0.01);
}

// A machine that makes its own geometry reads no [implant]: a study giving
// one is refused, not silently ignored (readStudy itself requires nothing).
TEST(RigRegistry, ATableTheRigDoesNotReadIsAClearError) {
    registerBallOnPlate();
    const Study study = readStudy(testing::writeTestFile(
        "ball.toml", "rig = \"ball-on-plate\"\n[station]\nload_N = 50.0\n[implant]\nfemoral = \"f.stl\"\n"));
    expectInputError([&] { makeRig(study); },
                     {"ball.toml", "table [implant] is not read by rig 'ball-on-plate'", "[station], [wear]"});
    EXPECT_FALSE(readsTable(findRigType(study), "implant"));
    EXPECT_TRUE(readsTable(findRigType(study), "station"));
    Study knee;
    knee.rig = "amti";  // the knee stations read every table
    EXPECT_TRUE(readsTable(findRigType(knee), "implant"));
    EXPECT_EQ(makeRig(readStudy(testing::writeTestFile("ball_ok.toml", "rig = \"ball-on-plate\"\n[station]\nload_N = 50.0\n")))
                  ->getName(),
              "ball-on-plate");
}

TEST(RigRegistry, AnUnknownRigOrStationFieldIsAClearError) {
    registerBallOnPlate();
    Study study;
    study.source = "s.toml";
    study.rig = "stanmore";
    expectInputError([&] { makeRig(study); },
                     {"s.toml", "'rig'", "stanmore", "amti", "iso14243-1", "ball-on-plate", "--plugin PATH"});
    study.rig = "ball-on-plate";
    study.station = {{"lod_N", 1.0}};
    expectInputError([&] { makeRig(study); }, {"s.toml", "station.lod_N", "load_N"});
    EXPECT_THROW(addRigType({"amti", "again", "",
                             [](const Study&, std::vector<std::string>*) { return std::unique_ptr<Rig>(); }, {}}),
                 std::invalid_argument);
}

// Plug-ins the command must refuse, each naming the file (exit 2 in the
// command): another kneewear version, no rig registered, not a plug-in, missing.
TEST(RigRegistry, BadPluginsAreRefusedNamingTheFile) {
    expectInputError([] { loadRigPlugin(KNEEWEAR_TEST_PLUGIN_OTHER_VERSION); },
                     {KNEEWEAR_TEST_PLUGIN_OTHER_VERSION, "was built against kneewear 0.0.1-other, this is kneewear "});
    expectInputError([] { loadRigPlugin(KNEEWEAR_TEST_PLUGIN_REGISTERS_NOTHING); },
                     {KNEEWEAR_TEST_PLUGIN_REGISTERS_NOTHING, "registered no rig"});
    const std::string notALibrary = testing::writeTestFile("not_a_library.so", "text");
    expectInputError([&] { loadRigPlugin(notALibrary); }, {notALibrary, "cannot be loaded as a rig plug-in"});
    expectInputError([] { findRigPlugin("libmissing.so", testing::getTestDirectory()); },
                     {"libmissing.so", "rig plug-in not found", testing::getTestDirectory()});
    EXPECT_EQ(findRigPlugin("not_a_library.so", testing::getTestDirectory()), notALibrary);
}

// Issue 36.3: what a plug-in's entry points do wrong is an InputError naming
// the file, whatever it throws.
TEST(RigRegistry, APluginsEntryPointFailuresNameTheFile) {
    expectInputError([] { loadRigPlugin(KNEEWEAR_TEST_PLUGIN_NULL_VERSION); },
                     {KNEEWEAR_TEST_PLUGIN_NULL_VERSION, "kneewear_rig_plugin_version() returned no text (NULL)"});
    expectInputError([] { loadRigPlugin(KNEEWEAR_TEST_PLUGIN_THROWS_INT); },
                     {KNEEWEAR_TEST_PLUGIN_THROWS_INT, "registration threw something that is not a std::exception"});
}

// Issue 36.2 and 36.14: a plug-in that anyone but its owner could replace,
// or that is not a regular file, is refused before it is opened.
TEST(RigRegistry, APluginOthersCouldChangeOrThatIsNotAFileIsRefused) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::path(testing::getTestDirectory()) / "plugin_permissions";
    fs::remove_all(dir);
    fs::create_directories(dir);
    fs::permissions(dir, fs::perms::owner_all);
    const fs::path lib = dir / "libother_version.so";
    fs::copy_file(KNEEWEAR_TEST_PLUGIN_OTHER_VERSION, lib);
    fs::permissions(lib, fs::perms::owner_all);
    // Private: loaded, and refused only for its version.
    expectInputError([&] { loadRigPlugin(lib.string()); }, {lib.string(), "was built against kneewear 0.0.1-other"});
    fs::permissions(lib, fs::perms::group_write, fs::perm_options::add);
    expectInputError([&] { loadRigPlugin(lib.string()); },
                     {lib.string(), "the plug-in is writable by its group", "chmod go-w"});
    fs::permissions(lib, fs::perms::owner_all);
    fs::permissions(dir, fs::perms::others_write, fs::perm_options::add);
    expectInputError([&] { loadRigPlugin(lib.string()); },
                     {lib.string(), "the folder holding the plug-in", "is writable by others"});
    fs::permissions(dir, fs::perms::owner_all);
    const fs::path fifo = dir / "libfifo.so";
    ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
    expectInputError([&] { loadRigPlugin(fifo.string()); }, {fifo.string(), "is not a regular file"});
}

// Issue 36.2: a study's `plugins` loads nothing without the user's consent,
// and each entry is checked before any is loaded.
TEST(RigRegistry, AStudysPluginsNeedConsentUnlessOnThePluginPath) {
    namespace fs = std::filesystem;
    Study study;
    study.source = testing::writeTestFile("consent_study.toml", "rig = \"amti\"\n");
    study.plugins = {KNEEWEAR_TEST_PLUGIN_REGISTERS_NOTHING};
    expectInputError([&] { checkStudyPluginConsent(study, false); },
                     {"consent_study.toml", "field 'plugins' names the rig plug-in", "--allow-plugins"});
    EXPECT_NO_THROW(checkStudyPluginConsent(study, true));
    const std::string folder = fs::path(KNEEWEAR_TEST_PLUGIN_REGISTERS_NOTHING).parent_path().string();
    setenv("KNEEWEAR_PLUGIN_PATH", folder.c_str(), 1);
    EXPECT_TRUE(isOnPluginPath(KNEEWEAR_TEST_PLUGIN_REGISTERS_NOTHING));
    EXPECT_NO_THROW(checkStudyPluginConsent(study, false));
    unsetenv("KNEEWEAR_PLUGIN_PATH");
    EXPECT_FALSE(isOnPluginPath(KNEEWEAR_TEST_PLUGIN_REGISTERS_NOTHING));
}

}  // namespace kneewear
