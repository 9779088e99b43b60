// What rigs read from a study: waveform columns by the rig's declared
// inputs, the compressive-load check, the implant in SI.
#include "io/study_inputs.h"
#include "machine/knee_study.h"

#include <gtest/gtest.h>

#include <fstream>

#include <algorithm>
#include <cmath>
#include <functional>

#include "common/test_helpers.h"

namespace kneewear {

using testing::expectInputError;
using testing::writeTestFile;

namespace {

const std::vector<WaveformChannel> kInputs = {{"flexion", "flexion_deg", "deg"}, {"axial", "axial_N", "N"}};

// A 10-row cycle (the readers require a sample every tenth of the period)
// of time_s, flexion_deg = 60 t, axial_N = `axial`(t), load = 50 + t.
std::string makeTable(const std::function<double(double)>& axial) {
    std::string table = "time_s,flexion_deg,axial_N,load\n";
    for (int i = 0; i < 10; ++i) {
        const double t = i / 10.0;
        table += std::to_string(t) + "," + std::to_string(60 * t) + "," + std::to_string(axial(t)) + "," +
                 std::to_string(50 + t) + "\n";
    }
    return table;
}

Study makeStudy(const std::string& table) {
    Study s;
    s.source = "inputs.toml";
    s.rig = "test-rig";
    s.waveformsFile = writeTestFile("inputs.csv", table);
    return s;
}

}  // namespace

TEST(StudyInputs, ColumnsDefaultToTheRigsAndCanBeRenamed) {
    Study s = makeStudy(makeTable([](double t) { return 100 + t; }));
    const Waveforms byDefault = readStudyWaveforms(s, kInputs);
    EXPECT_NEAR(byDefault.get("flexion").calcValue(0.5), 30 * SimTK::Pi / 180, 1e-12);  // deg -> rad at the edge
    EXPECT_EQ(byDefault.getColumn("axial"), "axial_N");
    s.columns["axial"].column = "load";
    const Waveforms renamed = readStudyWaveforms(s, kInputs);
    EXPECT_NEAR(renamed.get("axial").calcValue(0.5), 50.5, 1e-12);
    EXPECT_EQ(renamed.getColumn("axial"), "load");
}

TEST(StudyInputs, AColumnTheRigDoesNotReadIsAnError) {
    Study s = makeStudy(makeTable([](double) { return 100; }));
    s.columns["ap"].column = "ap_mm";  // an AMTI input, not this rig's
    expectInputError([&] { readStudyWaveforms(s, kInputs); },
                     {"inputs.toml", "waveforms.columns.ap", "test-rig", "time, flexion, axial"});
}

TEST(StudyInputs, ATensileAxialForceNamesTheColumnAndTime) {
    const Waveforms tensile = readStudyWaveforms(makeStudy(makeTable([](double t) { return t == 0.3 ? -5 : 100; })), kInputs);
    expectInputError([&] { checkCompressive(tensile, "axial"); }, {"inputs.csv", "column 'axial_N'", "compressive"});
    const Waveforms compressive = readStudyWaveforms(makeStudy(makeTable([](double) { return 100; })), kInputs);
    EXPECT_NO_THROW(checkCompressive(compressive, "axial"));
}

// Issue 11: one frame per cycle sampled only the swing load (t = 0) and
// reported a fifteenth of the wear, silently. The frames' mean of each
// channel must be within 10 % of its range of the cycle's mean.
TEST(StudyInputs, TooFewFramesToResolveTheWaveformsAreRefused) {
    // axial = 100 + 1000 sin^2(pi t): mean 600 N, range 1000 N, 100 N at t = 0.
    Study s = makeStudy(makeTable([](double t) { return 100 + 1000 * std::pow(std::sin(SimTK::Pi * t), 2); }));
    s.framesPerCycle = 1;  // mean 100 N: 50 % of the range off
    expectInputError([&] { readStudyWaveforms(s, kInputs); },
                     {"inputs.toml", "run.frames_per_cycle' = 1", "column 'axial_N'", "required within 10 %"});
    // A 0.1 s load pulse between two of 10 frames: their mean is only 5 % of
    // the range off (the pulse is short), but they see none of its variation.
    std::string pulse = "time_s,flexion_deg,axial_N\n";
    for (int i = 0; i < 100; ++i) {
        const double t = i / 100.0;
        pulse += std::to_string(t) + ",0," + std::to_string(100 + 1000 * std::max(0.0, 1 - std::abs(t - 0.35) / 0.05)) + "\n";
    }
    Study p = makeStudy(makeTable([](double) { return 100; }));
    p.waveformsFile = writeTestFile("pulse.csv", pulse);
    p.framesPerCycle = 10;
    expectInputError([&] { readStudyWaveforms(p, kInputs); },
                     {"run.frames_per_cycle' = 10", "column 'axial_N'", "at least 70 %"});
    p.framesPerCycle = 200;
    EXPECT_NO_THROW(readStudyWaveforms(p, kInputs));
    std::vector<std::string> warnings;
    s.framesPerCycle = 50;
    readStudyWaveforms(s, kInputs, &warnings);
    for (const std::string& w : warnings) EXPECT_EQ(w.find("frames_per_cycle"), std::string::npos) << w;
}

// Issue 36.21: a channel beyond what a knee simulator runs (axial in kN
// read as N ten thousand times over, flexion of a fraction of a degree) is
// warned of, naming the column, its span and the plausible one.
TEST(StudyInputs, ImplausibleChannelRangesAreWarnedOf) {
    std::vector<std::string> warnings;
    const auto axial = [](double t) { return 1500 + 500 * std::cos(2 * SimTK::Pi * t); };
    readStudyWaveforms(makeStudy(makeTable(axial)), kInputs, &warnings);
    for (const std::string& w : warnings) EXPECT_EQ(w.find("beyond the plausible"), std::string::npos) << w;
    Study big = makeStudy(makeTable(axial));
    big.columns["axial"] = {"axial_N", "", 20, 0, ""};  // 20-40 kN
    readStudyWaveforms(big, kInputs, &warnings);
    const auto has = [&](const std::string& text) {
        return std::any_of(warnings.begin(), warnings.end(), [&](const std::string& w) { return w.find(text) != std::string::npos; });
    };
    EXPECT_TRUE(has("column 'axial_N' of ")) << warnings.back();
    EXPECT_TRUE(has(" to 40000 N, beyond the plausible 0 to 10000 N")) << warnings.back();
    Study radians = makeStudy(makeTable([](double) { return 1000; }));
    radians.columns["flexion"] = {"flexion_deg", "", 0.01, 0, ""};  // 0 to 0.54 deg
    warnings.clear();
    readStudyWaveforms(radians, kInputs, &warnings);
    EXPECT_TRUE(has("less than 1 deg over a cycle: radians read as degrees?")) << (warnings.empty() ? "" : warnings.back());
}

// Kinematics in one file, loads in another (as a lab exports them): the
// same splines as from the one file, and the second file's contents in the
// run's fingerprint, so a resume after it changed is refused.
TEST(StudyInputs, ColumnsCanComeFromAFileOfTheirOwn) {
    const std::string source = KNEEWEAR_SOURCE_DIR "/rigs/amti/default_waveforms.csv";
    std::ifstream in(source);
    std::string kinematics, loads;
    for (std::string line; std::getline(in, line);) {
        if (line.empty() || line[0] == '#') continue;
        const size_t last = line.rfind(',');
        kinematics += line.substr(0, last) + "\n";
        loads += line.substr(0, line.find(',')) + "," + line.substr(last + 1) + "\n";
    }
    const std::string kinematicsFile = writeTestFile("kinematics.csv", kinematics);
    const std::string loadsFile = writeTestFile("loads.csv", "\"time_s\",\"Fz (N)\"\n" + loads.substr(loads.find('\n') + 1));
    Study one = readStudy(KNEEWEAR_SOURCE_DIR "/rigs/amti/default.toml");
    Study two = one;
    two.waveformsFile = kinematicsFile;
    two.columns["axial"] = {"Fz (N)", "N", 1, 0, loadsFile};
    const std::vector<WaveformChannel> inputs = {
        {"flexion", "flexion_deg", "deg"}, {"ap", "ap_mm", "mm"}, {"ie", "ie_deg", "deg"}, {"axial", "axial_N", "N"}};
    const Waveforms a = readStudyWaveforms(one, inputs), b = readStudyWaveforms(two, inputs);
    for (const char* name : {"flexion", "ap", "ie", "axial"})
        for (double t = 0; t < 1; t += 0.0371) EXPECT_EQ(a.get(name).calcValue(t), b.get(name).calcValue(t)) << name;
    EXPECT_EQ(b.getColumn("axial"), "Fz (N)");
    const std::string before = describeRunFingerprint(two);
    EXPECT_NE(before.find("waveforms.columns.axial.file"), std::string::npos);
    writeTestFile("loads.csv", "time_s,Fz (N)\n0,100\n0.5,200\n1,100\n");
    EXPECT_NE(describeRunFingerprint(two), before);
}

TEST(StudyInputs, TheImplantOfTheDefaultStudyIsInSiWithBothRegions) {
    const KneeImplant implant = loadKneeImplant(readStudy(KNEEWEAR_SOURCE_DIR "/rigs/amti/default.toml"));
    ASSERT_EQ(implant.regions.names.size(), 2u);
    EXPECT_EQ(implant.regions.names[0], "medial");
    EXPECT_EQ(implant.thickness.size(), size_t(implant.insertInI.getNumElements()));
    // About 7 mm of polyethylene under the dwell point (meshes/README.md), in m.
    EXPECT_GT(*std::max_element(implant.thickness.begin(), implant.thickness.end()), 5e-3);
    EXPECT_LT(*std::max_element(implant.thickness.begin(), implant.thickness.end()), 2e-2);
    EXPECT_DOUBLE_EQ(implant.X_GF0.p()[2], 0.045);
}

}  // namespace kneewear

namespace kneewear {

TEST(StudyInputs, InDegreesSetsAngleUnitsAndColumnUnitsMustMatchTheQuantity) {
    // inDegrees=no: flexion is radians unless the study says otherwise.
    std::string rows = "time_s\tflexion_deg\taxial_N\n";
    for (int i = 0; i < 10; ++i) rows += std::to_string(i / 10.0) + "\t" + std::to_string(0.5 * i / 10.0) + "\t100\n";
    Study s;
    s.source = "sto.toml";
    s.rig = "test-rig";
    s.waveformsFile = writeTestFile("knee.sto", "knee\ninDegrees=no\nendheader\n" + rows);
    EXPECT_NEAR(readStudyWaveforms(s, kInputs).get("flexion").calcValue(0.5), 0.25, 1e-12);
    s.columns["flexion"] = {"flexion_deg", "deg", 1, 0, ""};
    EXPECT_NEAR(readStudyWaveforms(s, kInputs).get("flexion").calcValue(0.5), 0.25 * SimTK::Pi / 180, 1e-12);
    s.columns["flexion"] = {"flexion_deg", "mm", 1, 0, ""};
    expectInputError([&] { readStudyWaveforms(s, kInputs); },
                     {"sto.toml", "waveforms.columns.flexion.unit", "\"mm\" is a length unit", "in angle units (default rad)"});
}

}  // namespace kneewear

namespace kneewear {

TEST(StudyInputs, AFittedFlexionAxisPutsTheFemoralFrameOnTheArcCentre) {
    // The default femur's arc centre is its frame's origin: the fitted frame
    // moves it by the fit's error only, and the fit is returned.
    Study fitted = readStudy(KNEEWEAR_SOURCE_DIR "/rigs/amti/default.toml");
    const KneeImplant native = loadKneeImplant(fitted);
    fitted.flexionAxis = Study::FlexionAxisInput{true, {}, 10 * SimTK::Pi / 180, 90 * SimTK::Pi / 180};
    std::optional<FlexionAxisFit> fit;
    const KneeImplant placed = loadKneeImplant(fitted, nullptr, &fit);
    ASSERT_TRUE(fit.has_value());
    EXPECT_LT(fit->rmsResidual, 1e-4);
    double moved = 0;
    for (int e = 0; e < native.femoralInF.getNumElements(); ++e)
        moved = std::max(moved, (placed.femoralInF.centroids[e] - native.femoralInF.centroids[e]).norm());
    EXPECT_LT(moved, 1e-4);  // 0.1 mm: the fit's error times the femur's size
    // A given axis 5 mm posterior: the frame's origin moves there.
    Study given = fitted;
    given.flexionAxis = Study::FlexionAxisInput{false, {SimTK::Vec3(-0.005, 0, 0), SimTK::UnitVec3(0, 1, 0)}, 0, 0};
    const KneeImplant off = loadKneeImplant(given);
    EXPECT_NEAR((off.femoralInF.centroids[0] - native.femoralInF.centroids[0] - SimTK::Vec3(0.005, 0, 0)).norm(), 0, 1e-12);
}

}  // namespace kneewear
