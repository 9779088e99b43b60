#include "io/study.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/input_error.h"
#include "common/test_helpers.h"
#include "io/study_inputs.h"
#include "machine/knee_study.h"

namespace kneewear {

using testing::expectInputError;
using testing::kTmp;
using testing::writeTestFile;
namespace {


const char* kMinimal = "[implant]\nfemoral = \"f.stl\"\ninsert = \"i.stl\"\nbacking = \"b.stl\"\n[waveforms]\nfile = \"w.csv\"\n";


}  // namespace

TEST(Study, TheDefaultStudyFileEqualsTheBuiltInDefaults) {
    // Every field of rigs/amti/default.toml is a default: a minimal study
    // naming only the files reads the same settings.
    const Study full = readStudy(KNEEWEAR_SOURCE_DIR "/rigs/amti/default.toml");
    const Study minimal = readStudy(writeTestFile("minimal.toml", kMinimal));
    EXPECT_EQ(full.material.law, minimal.material.law);
    EXPECT_EQ(full.laws.wearFactor, minimal.laws.wearFactor);
    EXPECT_EQ(full.wearFactorSd, minimal.wearFactorSd);
    EXPECT_EQ(full.evolution.method, minimal.evolution.method);
    EXPECT_EQ(full.evolution.threshold, minimal.evolution.threshold);
    EXPECT_EQ(full.totalCycles, minimal.totalCycles);
    EXPECT_EQ(full.framesPerCycle, minimal.framesPerCycle);
    EXPECT_EQ(full.detectionThreshold, minimal.detectionThreshold);
    EXPECT_EQ((full.femoralPose.p() - minimal.femoralPose.p()).norm(), 0);
    // Units converted at the edge: k in m^3/(N m), threshold a fraction, depth in m.
    EXPECT_DOUBLE_EQ(full.laws.wearFactor, 2.59e-16);
    EXPECT_DOUBLE_EQ(full.evolution.threshold, 0.005);
    EXPECT_DOUBLE_EQ(full.detectionThreshold, 1e-5);
    EXPECT_DOUBLE_EQ(full.femoralPose.p()[2], 0.045);
    EXPECT_EQ(full.waveformsFile, KNEEWEAR_SOURCE_DIR "/rigs/amti/default_waveforms.csv");
}

TEST(Study, RigSpecificTablesAreKeptForTheRigAndFingerprinted) {
    // [waveforms.columns] and [station] belong to the rig: kept as written,
    // and part of describeStudy (the checkpoint fingerprint).
    const Study iso = readStudy(KNEEWEAR_SOURCE_DIR "/rigs/iso14243/default.toml");
    EXPECT_EQ(iso.rig, "iso14243-1");
    EXPECT_EQ(iso.columns.at("ap_force").column, "ap_force_N");
    EXPECT_EQ(iso.station.at("restraint_edition"), "2009");
    const std::string described = describeStudy(iso);
    EXPECT_NE(described.find("ap_stiffness_N_per_mm"), std::string::npos);
    EXPECT_NE(described.find("ie_torque_Nm"), std::string::npos);
    const Study stiffer = readStudy(writeTestFile(
        "stiffer.toml", std::string(kMinimal) + "[station]\nap_stiffness_N_per_mm = 30.0\n"));
    EXPECT_NE(describeStudy(stiffer), describeStudy(readStudy(writeTestFile("plain.toml", kMinimal))));
    const std::string notTable = writeTestFile("station.toml", std::string("station = 3\n") + kMinimal);
    expectInputError([&] { readStudy(notTable); }, {"station.toml", "'station'", "table"});
}

TEST(Study, JsonReadsLikeToml) {
    const Study t = readStudy(writeTestFile("a.toml", std::string(kMinimal) + "[wear]\nfactor_mm3_per_Nm = 1.3e-7\ncreep = false\n"));
    const Study j = readStudy(writeTestFile("a.json",
                                         R"({"implant": {"femoral": "f.stl", "insert": "i.stl", "backing": "b.stl"},
                                             "waveforms": {"file": "w.csv"},
                                             "wear": {"factor_mm3_per_Nm": 1.3e-7, "creep": false}})"));
    EXPECT_EQ(t.laws.wearFactor, j.laws.wearFactor);
    EXPECT_FALSE(j.laws.creepEnabled);
    EXPECT_EQ(t.femoralMesh, j.femoralMesh);
}

TEST(Study, BadFieldsNameTheFieldAndTheFile) {
    const std::string typo = writeTestFile("typo.toml", std::string(kMinimal) + "[wear]\nfactor_mm3_per_N = 1e-7\n");
    expectInputError([&] { readStudy(typo); }, {"typo.toml", "unknown field 'wear.factor_mm3_per_N'", "factor_mm3_per_Nm"});
    // The round-1 solver's switch is gone: a study that names it hears why.
    const std::string jacobian = writeTestFile("jacobian.toml", std::string(kMinimal) + "[run]\nequilibrium_jacobian = \"differences\"\n");
    expectInputError([&] { readStudy(jacobian); }, {"jacobian.toml", "run.equilibrium_jacobian", "no longer read"});
    const std::string type = writeTestFile("type.toml", std::string(kMinimal) + "[run]\ncycles_Mc = \"five\"\n");
    expectInputError([&] { readStudy(type); }, {"type.toml", "run.cycles_Mc", "number"});
    const std::string range = writeTestFile("range.toml", std::string(kMinimal) + "[material]\npoissons_ratio = 0.5\n");
    expectInputError([&] { readStudy(range); }, {"range.toml", "material.poissons_ratio", "outside"});
    const std::string choice = writeTestFile("choice.toml", std::string(kMinimal) + "[evolution]\nmethod = \"adaptive\"\n");
    expectInputError([&] { readStudy(choice); }, {"choice.toml", "evolution.method", "\"variable\""});
    const std::string syntax = writeTestFile("syntax.toml", "[implant\n");
    expectInputError([&] { readStudy(syntax); }, {"syntax.toml", "TOML"});
    // The implant's files are required by the rigs that read them, not by
    // every study (a pin-on-disc machine makes its own geometry).
    const std::string missing = writeTestFile("missing.toml", "rig = \"amti\"\n[waveforms]\nfile = \"w.csv\"\n");
    const Study noImplant = readStudy(missing);
    expectInputError([&] { loadKneeImplant(noImplant); }, {"missing.toml", "implant.femoral", "required by rig 'amti'"});
    const Study machineOnly = readStudy(writeTestFile("machine.toml", "rig = \"pin-on-disc\"\n[station]\nload_N = 100.0\n"));
    EXPECT_TRUE(machineOnly.femoralMesh.empty() && machineOnly.waveformsFile.empty());
    const std::string top = writeTestFile("top.toml", std::string("rgi = \"amti\"\n") + kMinimal);
    expectInputError([&] { readStudy(top); }, {"top.toml", "unknown field 'rgi'"});
    // Issue 11: 12.7 frames were truncated to 12, silently.
    const std::string frames = writeTestFile("frames.toml", std::string(kMinimal) + "[run]\nframes_per_cycle = 12.7\n");
    expectInputError([&] { readStudy(frames); }, {"frames.toml", "run.frames_per_cycle", "12.7", "not a whole number"});
    EXPECT_EQ(readStudy(writeTestFile("twelve.toml", std::string(kMinimal) + "[run]\nframes_per_cycle = 12.0\n"))
                  .framesPerCycle, 12);
    // A directory or a device is not a study (it read as an empty one).
    expectInputError([] { readStudy("/dev/null"); }, {"/dev/null", "not a regular file"});
    expectInputError([] { readStudy(kTmp); }, {kTmp, "not a regular file"});
}

TEST(Study, TheStudyAsRunEchoesOnlyWhatTheRunUses) {
    // With a backing, no "thickness_mm": 0.0; with a thickness, no backing.
    const std::string backed = describeStudy(readStudy(writeTestFile("backed.toml", kMinimal)));
    EXPECT_EQ(backed.find("\"thickness_mm\""), std::string::npos) << backed;
    EXPECT_NE(backed.find("b.stl"), std::string::npos) << backed;
    const std::string uniform = describeStudy(readStudy(writeTestFile(
        "uniform.toml", "[implant]\nfemoral = \"f.stl\"\ninsert = \"i.stl\"\nthickness_mm = 6.5\n[waveforms]\nfile = \"w.csv\"\n")));
    EXPECT_NE(uniform.find("\"thickness_mm\":6.5"), std::string::npos) << uniform;
    EXPECT_EQ(uniform.find("backing"), std::string::npos) << uniform;
    EXPECT_EQ(uniform.find("min_thickness_mm"), std::string::npos) << uniform;  // applies to a backing only
}

// Issue 11: a resume noticed a renamed waveform file but not an edited one.
TEST(Study, TheRunFingerprintChangesWithAnInputFilesContents) {
    writeTestFile("f.stl", "solid f\nendsolid f\n");
    writeTestFile("i.stl", "solid i\nendsolid i\n");
    writeTestFile("b.stl", "solid b\nendsolid b\n");
    writeTestFile("w.csv", "time_s,axial_N\n0,100\n");
    const std::string path = writeTestFile("fingerprinted.toml", kMinimal);
    const std::string before = describeRunFingerprint(readStudy(path));
    EXPECT_EQ(describeRunFingerprint(readStudy(path)), before);
    writeTestFile("w.csv", "time_s,axial_N\n0,200\n");  // the same path, doubled load
    const std::string after = describeRunFingerprint(readStudy(path));
    EXPECT_NE(after, before);
    EXPECT_EQ(after.find("waveforms.file"), before.find("waveforms.file"));
}

}  // namespace kneewear

namespace kneewear {

// Issue 15: `--set SECTION.FIELD=VALUE`, typed and checked like the file.
TEST(Study, OverridesAreReadAsIfTheFileSaidSo) {
    const std::string file = writeTestFile("base.toml", kMinimal);
    const Study s = readStudy(file, {"run.cycles_Mc=0.5", "run.frames_per_cycle=12", "wear.creep=false",
                                     "implant.side=right", "waveforms.file=other.csv",
                                     "station.ap={ control = \"load\" }", "wear.factor_mm3_per_Nm=3.1e-7"});
    EXPECT_EQ(s.totalCycles, 5e5);
    EXPECT_EQ(s.framesPerCycle, 12);
    EXPECT_FALSE(s.laws.creepEnabled);
    EXPECT_EQ(s.side, "right");
    // A bare string is a path, resolved against the study's folder as in the file.
    EXPECT_EQ(s.waveformsFile, (std::filesystem::path(file).parent_path() / "other.csv").string());
    EXPECT_EQ(s.station["ap"]["control"], "load");
    EXPECT_NEAR(s.laws.wearFactor, 3.1e-16, 1e-30);
    // The effective study is what the run records, with the overrides.
    const std::string described = describeStudy(s);
    EXPECT_NE(described.find("\"cycles_Mc\":0.5"), std::string::npos) << described;
    EXPECT_NE(described.find("\"overrides\":[\"run.cycles_Mc=0.5\""), std::string::npos) << described;
    EXPECT_EQ(describeStudy(readStudy(file)).find("overrides"), std::string::npos);  // none: as before

    // Checked like the file: the field, the value and what was expected.
    expectInputError([&] { readStudy(file, {"run.cycles=0.5"}); }, {"base.toml", "unknown field 'run.cycles'"});
    expectInputError([&] { readStudy(file, {"run.cycles_Mc=lots"}); }, {"base.toml", "run.cycles_Mc"});
    expectInputError([&] { readStudy(file, {"run.frames_per_cycle=12.5"}); }, {"run.frames_per_cycle", "12.5"});
    expectInputError([&] { readStudy(file, {"run"}); }, {"--set run", "no '='"});
    const std::string named = writeTestFile("named.toml", std::string("rig = \"amti\"\n") + kMinimal);
    expectInputError([&] { readStudy(named, {"rig.name=x"}); }, {"--set rig.name=x", "'rig' is a value, not a table"});
    expectInputError([&] { readStudy(file, {"run..x=1"}); }, {"an empty field name"});
}

// Issue 36.17: a table given to --set merges into the file's table: the
// fields it does not name keep the file's values.
TEST(Study, ATableOverrideMergesIntoTheFilesTable) {
    const std::string file = writeTestFile("merge.toml", std::string(kMinimal) + "[evolution]\nmethod = \"fixed\"\n");
    const Study s = readStudy(file, {"evolution={interval_Mc=0.05}"});
    EXPECT_EQ(s.evolution.method, EvolutionRule::Method::Fixed);
    EXPECT_DOUBLE_EQ(s.evolution.interval, 5e4);
    EXPECT_EQ(readStudy(file, {"evolution.interval_Mc=0.05"}).evolution.method, EvolutionRule::Method::Fixed);
}

// Issue 36.19: a fixed-step study needing more than 100,000 simulations is
// refused as input, naming the count.
TEST(Study, AFixedStepStudyOfTooManySimulationsIsRefused) {
    const std::string file = writeTestFile("tiny_steps.toml", kMinimal);
    expectInputError([&] { readStudy(file, {"evolution.method=\"fixed\"", "evolution.interval_Mc=1e-9"}); },
                     {"tiny_steps.toml", "'evolution.interval_Mc' = 1e-09 makes 5e+09 simulations", "at most 100000"});
    EXPECT_NO_THROW(readStudy(file, {"evolution.method=\"fixed\"", "evolution.interval_Mc=5e-5"}));
    // Variable steps are bounded as they run (DamageDriver), not here.
    EXPECT_NO_THROW(readStudy(file, {"evolution.interval_Mc=1e-9"}));
}

// Issue 36.21: NaN, a pose 1e300 mm away and a layer of 1e-300 mm are
// input errors (exit 2) naming the field, and NaN prints as nan, not null.
TEST(Study, ImpossibleGeometryIsAnInputError) {
    const std::string file = writeTestFile("geometry.toml", kMinimal);
    expectInputError([&] { readStudy(file, {"implant.femoral_pose={ translation_mm = [0.0, 0.0, 1e300] }"}); },
                     {"geometry.toml", "implant.femoral_pose.translation_mm", "1e+300", "outside [-1000, 1000]"});
    expectInputError([&] { readStudy(file, {"implant.insert_pose={ rotation_deg = [nan, 0.0, 0.0] }"}); },
                     {"implant.insert_pose.rotation_deg", "[nan, 0, 0]"});
    expectInputError([&] { readStudy(file, {"implant.thickness_mm=1e-300"}); },
                     {"implant.thickness_mm", "thinner than any insert"});
    expectInputError([&] { readStudy(file, {"material.youngs_modulus_MPa=nan"}); },
                     {"material.youngs_modulus_MPa' = nan is outside"});
    EXPECT_NO_THROW(readStudy(file, {"implant.femoral_pose={ translation_mm = [0.0, 0.0, 45.0] }"}));
}

}  // namespace kneewear
