// A station driven by the femur's pose in the insert (waveforms.femur_in_insert,
// machine/knee_study.h readKneeWaveforms): a cycle run from its machine
// columns is written as the relative pose it produced, in either sequence;
// run from that table, the station replays its own motion and finds the
// same free axes, and the measured outputs are the first run's kinematics.
// That is the forward-kinematics round trip through the whole rig.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <iomanip>
#include <sstream>

#include "amti/amti_study.h"
#include "common/test_helpers.h"
#include "iso14243/iso14243_study.h"
#include "machine/relative_kinematics.h"

namespace kneewear {
namespace {

using testing::expectInputError;

const std::string kSource = KNEEWEAR_SOURCE_DIR;
constexpr int kFrames = 50;

struct LoadColumn {
    std::string name;                         // CSV column and study key
    std::function<double(double)> valueAt;    // in the column's unit, anatomical
};

// The frames' kinematics as the femur's pose in the insert (deg, mm) in a
// CSV with the loads, and the study that reads it.
Study writeRelativeStudy(const std::string& rig, const KneeImplant& implant, const std::vector<KneeKinematics>& frames,
                         const std::vector<LoadColumn>& loads, const std::string& sequence) {
    const RelativePoseSequence seq = parseRelativePoseSequence(sequence);
    std::ostringstream csv;
    csv << std::setprecision(17) << "time_s,rx_deg,ry_deg,rz_deg,tx_mm,ty_mm,tz_mm";
    for (const LoadColumn& l : loads) csv << ',' << l.name;
    csv << '\n';
    for (int i = 0; i < kFrames; ++i) {
        const double t = 1.0 * i / kFrames;
        const RelativePose p = calcRelativePose(seq, calcX_IF(frames[i], implant.calcX_FI0()) * implant.X_FC);
        csv << t;
        for (int c = 0; c < 3; ++c) csv << ',' << p.angles[c] * 180 / SimTK::Pi;
        for (int c = 0; c < 3; ++c) csv << ',' << p.translation[c] * 1e3;
        for (const LoadColumn& l : loads) csv << ',' << l.valueAt(t);
        csv << '\n';
    }
    const std::string file = testing::writeTestFile("fluoroscopy.csv", csv.str());
    std::vector<std::string> overrides = {"waveforms.file=" + file,
                                          "waveforms.femur_in_insert={sequence=\"" + sequence + "\"}"};
    std::string columns = "waveforms.columns={time=\"time_s\"";
    for (const LoadColumn& l : loads) columns += ", " + l.name.substr(0, l.name.rfind('_')) + "=\"" + l.name + "\"";
    overrides.push_back(columns + "}");
    return readStudy(kSource + "/rigs/" + rig + "/default.toml", overrides);
}

template <class Station>
std::vector<KneeKinematics> calcCycleKinematics(Station& station, std::vector<SimTK::State>* frames = nullptr) {
    std::vector<SimTK::State> cycle = station.simulateCycle(station.findStaticPose(), kFrames);
    std::vector<KneeKinematics> out;
    for (SimTK::State& f : cycle) {
        station.getContact().getLayerBody().getMatterSubsystem().getSystem().realize(f, SimTK::Stage::Velocity);
        out.push_back(station.calcKinematics(f));
    }
    if (frames) *frames = cycle;
    return out;
}

// Predicted against replayed kinematics: within the solver's tolerance
// (1e-4 deg, 0.1 um); the measured outputs at the frames are the first run's.
template <class Station>
void expectReplayed(const std::vector<KneeKinematics>& first, Station&& replayed) {
    std::vector<SimTK::State> frames;
    const std::vector<KneeKinematics> second = calcCycleKinematics(replayed, &frames);
    const double deg = SimTK::Pi / 180;
    for (int i = 0; i < kFrames; ++i) {
        const KneeKinematics &a = first[i], &b = second[i];
        EXPECT_NEAR(a.flexion, b.flexion, 1e-4 * deg) << "frame " << i;
        EXPECT_NEAR(a.varusValgus, b.varusValgus, 1e-4 * deg) << "frame " << i;
        EXPECT_NEAR(a.internalExternal, b.internalExternal, 1e-4 * deg) << "frame " << i;
        EXPECT_NEAR(a.anteriorPosterior, b.anteriorPosterior, 1e-7) << "frame " << i;
        EXPECT_NEAR(a.medialLateral, b.medialLateral, 1e-7) << "frame " << i;
        EXPECT_NEAR(a.superiorInferior, b.superiorInferior, 1e-7) << "frame " << i;
        replayed.getContact().getLayerBody().getMatterSubsystem().getSystem().realize(frames[i], SimTK::Stage::Velocity);
        const std::vector<FrameOutput> out = replayed.calcFrameOutputs(frames[i]);
        const std::vector<FrameOutput> expected = getFrameOutputs(a, replayed.getSpec().getAnatomicalSign());
        for (const FrameOutput& e : expected) {
            const auto it = std::find_if(out.begin(), out.end(), [&](const FrameOutput& o) { return o.name == "measured_" + e.name; });
            ASSERT_NE(it, out.end()) << e.name;
            EXPECT_NEAR(it->value, e.value, 1e-9) << e.name << " at frame " << i;
        }
    }
}

TEST(StationRelativeKinematics, AmtiStationReplaysItsOwnMotionFromTheRelativePose) {
    const Study machine = readStudy(kSource + "/rigs/amti/default.toml");
    AmtiStation first(makeAmtiStationSpec(machine));
    const std::vector<KneeKinematics> k = calcCycleKinematics(first);
    const PeriodicSpline axial = *first.getSpec().axes[static_cast<int>(AmtiAxis::Si)].waveform;
    const std::vector<LoadColumn> loads = {{"axial_N", [&](double t) { return axial.calcValue(t); }}};
    for (const char* sequence : {"grood_suntay", "xyz"}) {
        SCOPED_TRACE(sequence);
        AmtiStationSpec spec = makeAmtiStationSpec(writeRelativeStudy("amti", first.getSpec(), k, loads, sequence));
        ASSERT_TRUE(spec.measuredKinematics);
        expectReplayed(k, AmtiStation(std::move(spec)));
    }
}

TEST(StationRelativeKinematics, ForceControlledStationTakesOnlyFlexionAndFindsTheRest) {
    const Study machine = readStudy(kSource + "/rigs/iso14243/default.toml");
    Iso14243Station first(makeIso14243StationSpec(machine));
    const std::vector<KneeKinematics> k = calcCycleKinematics(first);
    const Iso14243StationSpec& s = first.getSpec();
    const double sign = s.getAnatomicalSign();
    const std::vector<LoadColumn> loads = {{"axial_N", [&](double t) { return s.axialForce.calcValue(t); }},
                                           {"ap_force_N", [&](double t) { return s.apForce.calcValue(t); }},
                                           {"ie_torque_Nm", [&](double t) { return sign * s.ieTorque.calcValue(t); }}};
    expectReplayed(k, Iso14243Station(makeIso14243StationSpec(writeRelativeStudy("iso14243", s, k, loads, "grood_suntay"))));
}

TEST(StationRelativeKinematics, AMotionGivenBothWaysIsRefused) {
    const Study machine = readStudy(kSource + "/rigs/amti/default.toml",
                                    {"waveforms.femur_in_insert={sequence=\"xyz\"}"});
    expectInputError([&] { makeAmtiStationSpec(machine); },
                     {"waveforms.columns.flexion", "waveforms.femur_in_insert", "Drop one"});
    const Study unknown = readStudy(kSource + "/rigs/amti/default.toml",
                                    {"waveforms.columns={time=\"time_s\", axial=\"axial_N\"}",
                                     "waveforms.femur_in_insert={columns={flexion=\"flexion_deg\"}}"});
    expectInputError([&] { makeAmtiStationSpec(unknown); },
                     {"unknown field 'waveforms.femur_in_insert.columns.flexion'", "rx, ry, rz, tx, ty, tz"});
}

}  // namespace
}  // namespace kneewear
