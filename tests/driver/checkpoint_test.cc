#include "driver/checkpoint.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/fnv1a.h"
#include "common/test_helpers.h"

namespace kneewear {
namespace {

using testing::expectInputError;
using testing::kTmp;
using nlohmann::json;

// Three elements, one region plus the total, 1 Mc in all.
const CheckpointShape kShape{3, 2, 1e6};

Checkpoint makeCheckpoint() {
    Checkpoint c;
    c.fingerprint = "cylinder fixed 0.25 Mc";
    c.wallSeconds = 12.5;
    c.state = DamageState(3);
    c.state.wearDepth = {1.0 / 3 * 1e-4, std::nextafter(2e-4, 1.0), 0};
    c.state.creepDepth = {-1e-9, 5e-5, 0};
    c.state.pressureCycleSum = {1e12 / 7, 0, 3};
    c.state.cycles = 2.5e5;
    c.state.simulations = 1;
    c.steps.push_back({1, 0, 2.5e5, {{1.0 / 3, 2, 3, 4, 5, 6}, {1, 2, 3, 4, 5, 6}}});
    c.probes.push_back({1e5, {{0.1, 0.2, 0.3, 0.4, 0.5, 0.6}, {0.1, 0.2, 0.3, 0.4, 0.5, 0.6}}});
    c.lastCycle = {2, 2, {1e-4 / 3, -0.1, 0, std::nextafter(0.02, 1.0), -7e-5, 0.3}};  // two frames and one period on, two axes
    return c;
}

// Writes the checkpoint edited by `edit`, its checksum recomputed as a
// forger would, and returns the path.
std::string writeForged(const std::string& name, const std::function<void(json&)>& edit) {
    const std::string path = kTmp + "/" + name + ".checkpoint.json";
    writeCheckpoint(path, makeCheckpoint());
    json j = json::parse(std::ifstream(path));
    j.erase("checksum");
    edit(j);
    j["checksum"] = calcFnv1aHex(j.dump());
    std::ofstream(path) << j.dump();
    return path;
}

}  // namespace

TEST(Checkpoint, RoundTripsEveryBit) {
    const std::string path = kTmp + "/round_trip.checkpoint.json";
    const Checkpoint c = makeCheckpoint();
    writeCheckpoint(path, c);
    const Checkpoint r = readCheckpoint(path, kShape);
    EXPECT_EQ(r.fingerprint, c.fingerprint);
    EXPECT_EQ(r.wallSeconds, 12.5);
    EXPECT_EQ(r.state.wearDepth, c.state.wearDepth);  // exact, not near
    EXPECT_EQ(r.state.creepDepth, c.state.creepDepth);
    EXPECT_EQ(r.state.pressureCycleSum, c.state.pressureCycleSum);
    EXPECT_EQ(r.state.cycles, c.state.cycles);
    EXPECT_EQ(r.state.simulations, 1);
    ASSERT_EQ(r.steps.size(), 1u);
    EXPECT_EQ(r.steps[0].measures[0].wearVolume, 1.0 / 3);
    ASSERT_EQ(r.probes.size(), 1u);
    EXPECT_EQ(r.probes[0].measures[0].damageArea, 0.6);
    EXPECT_EQ(r.lastCycle.numFrames, 2);
    EXPECT_EQ(r.lastCycle.numUnknowns, 2);
    EXPECT_EQ(r.lastCycle.q, c.lastCycle.q);  // exact: a resumed cycle starts where the uninterrupted one did
}

// A version-3 checkpoint (no last cycle) resumes with none: its next cycle
// starts from its own extrapolations.
TEST(Checkpoint, VersionThreeReadsWithoutTheLastCycle) {
    const Checkpoint r = readCheckpoint(writeForged("v3", [](json& j) {
                                            j["version"] = 3;
                                            j.erase("last_cycle");
                                        }), kShape);
    EXPECT_EQ(r.lastCycle.numFrames, 0);
    EXPECT_TRUE(r.lastCycle.q.empty());
    EXPECT_EQ(r.state.simulations, 1);
}

TEST(Checkpoint, CorruptionAndMissingFilesAreClearErrors) {
    const std::string path = kTmp + "/corrupt.checkpoint.json";
    writeCheckpoint(path, makeCheckpoint());
    std::stringstream text;
    text << std::ifstream(path).rdbuf();
    std::string body = text.str();
    const size_t at = body.find("250000");
    ASSERT_NE(at, std::string::npos);
    body[at] = '3';  // a flipped digit in the cycle count
    std::ofstream(path) << body;
    expectInputError([&] { readCheckpoint(path, kShape); }, {path, "checksum"});
    std::ofstream(path) << body.substr(0, body.size() / 2);  // truncated
    expectInputError([&] { readCheckpoint(path, kShape); }, {path, "not a valid checkpoint"});
    expectInputError([&] { readCheckpoint(kTmp + "/none.checkpoint.json", kShape); }, {"none.checkpoint.json", "no checkpoint"});
    const std::string dir = kTmp + "/checkpoint_is_a_directory";
    std::filesystem::create_directories(dir);
    expectInputError([&] { readCheckpoint(dir, kShape); }, {dir, "not a regular file"});
}

// Issue 11: forged checkpoints (checksum recomputed) that crashed, allocated
// 24 GB or resumed into nonsense are input errors naming the field.
TEST(Checkpoint, ForgedFieldsAreCheckedBeforeUse) {
    expectInputError([] { readCheckpoint(writeForged("no_steps", [](json& j) {
                                             j["steps"] = json::array();
                                             j["state"]["cycles"] = 1e6;
                                         }), kShape); },
                     {"no_steps.checkpoint.json", "field 'steps'", "state.simulations = 1"});
    expectInputError([] { readCheckpoint(writeForged("huge", [](json& j) { j["elements"] = 2000000000; }), kShape); },
                     {"huge.checkpoint.json", "field 'elements'", "2000000000", "this run's layer has 3"});
    expectInputError([] { readCheckpoint(writeForged("negative", [](json& j) { j["elements"] = -1; }), kShape); },
                     {"negative.checkpoint.json", "field 'elements'", "-1"});
    expectInputError([] { readCheckpoint(writeForged("count", [](json& j) { j["state"]["simulations"] = 999; }), kShape); },
                     {"count.checkpoint.json", "field 'steps'", "999"});
    expectInputError([] { readCheckpoint(writeForged("past", [](json& j) { j["state"]["cycles"] = 5e6; }), kShape); },
                     {"past.checkpoint.json", "field 'state.cycles'", "outside [0, 1e+06]"});
    expectInputError([] { readCheckpoint(writeForged("gap", [](json& j) { j["steps"][0]["start_cycles"] = 1e5; }), kShape); },
                     {"gap.checkpoint.json", "field 'steps[0].start_cycles'"});
    expectInputError([] { readCheckpoint(writeForged("nan", [](json& j) { j["state"]["wear_depth_m"][1] = nullptr; }), kShape); },
                     {"nan.checkpoint.json", "field 'state.wear_depth_m[1]'", "null"});
    expectInputError([] { readCheckpoint(writeForged("short", [](json& j) { j["state"]["creep_depth_m"] = {0.0}; }), kShape); },
                     {"short.checkpoint.json", "field 'state.creep_depth_m'", "has 1 entries; expected 3"});
    expectInputError([] { readCheckpoint(writeForged("regions", [](json& j) { j["steps"][0]["measures"].erase(1); }), kShape); },
                     {"regions.checkpoint.json", "field 'steps[0].measures'", "2 regions"});
    expectInputError([] { readCheckpoint(writeForged("v1", [](json& j) { j["version"] = 1; }), kShape); },
                     {"v1.checkpoint.json", "field 'version' = 1", "reads versions 2 to 5"});
    expectInputError([] { readCheckpoint(writeForged("poses", [](json& j) { j["last_cycle"]["frames"] = 50; }), kShape); },
                     {"poses.checkpoint.json", "field 'last_cycle.q_m_or_rad'", "has 6 entries; expected 102"});
    expectInputError([] { readCheckpoint(writeForged("posesnan", [](json& j) { j["last_cycle"]["q_m_or_rad"][4] = "x"; }), kShape); },
                     {"posesnan.checkpoint.json", "field 'last_cycle.q_m_or_rad[4]'"});
    expectInputError([] { readCheckpoint(writeForged("manyaxes", [](json& j) { j["last_cycle"]["unknowns"] = 1 << 30; }), kShape); },
                     {"manyaxes.checkpoint.json", "field 'last_cycle.unknowns'"});
    expectInputError([] { readCheckpoint(writeForged("number", [](json& j) { j["steps"][0]["simulation"] = 2; }), kShape); },
                     {"number.checkpoint.json", "field 'steps[0].simulation'"});
}

// Issue 36.15: a checksum anyone can recompute guards against accidents
// only; every value is bounded by the layer it describes: an element's wear
// and creep by its thickness, measures' depths by the thickest element,
// areas by the layer's, volumes by both.
TEST(Checkpoint, ValuesBeyondTheLayersPhysicsAreRefused) {
    CheckpointShape shape = kShape;
    shape.thickness = {6e-3, 6e-3, 8e-3};
    shape.layerArea = 3e-4;  // m^2
    // Measures of a plausible run (m^3, m, m^2), then one value forged.
    const auto physical = [](json& j) {
        const json m = {{"wear_volume_m3", 1e-9}, {"damage_volume_m3", 2e-9}, {"wear_depth_m", 1e-4},
                        {"damage_depth_m", 2e-4}, {"wear_area_m2", 1e-4}, {"damage_area_m2", 1e-4}};
        for (json* records : {&j["steps"], &j["probes"]})
            for (json& r : *records) r["measures"] = {m, m};
    };
    EXPECT_NO_THROW(readCheckpoint(writeForged("physical", physical), shape));
    expectInputError([&] { readCheckpoint(writeForged("deep", [&](json& j) { physical(j); j["state"]["wear_depth_m"][2] = 1.0; }), shape); },
                     {"deep.checkpoint.json", "field 'state.wear_depth_m[2]'", "deeper than element 2's layer (0.008 m thick)"});
    expectInputError([&] { readCheckpoint(writeForged("risen", [&](json& j) { physical(j); j["state"]["creep_depth_m"][0] = -0.5; }), shape); },
                     {"field 'state.creep_depth_m[0]'", "deeper than element 0's layer"});
    expectInputError([&] { readCheckpoint(writeForged("depth", [&](json& j) { physical(j); j["steps"][0]["measures"][1]["damage_depth_m"] = -1.0; }), shape); },
                     {"field 'steps[0].measures[1].damage_depth_m'", "outside [-0.00808, 0.00808]"});
    expectInputError([&] { readCheckpoint(writeForged("area", [&](json& j) { physical(j); j["probes"][0]["measures"][0]["damage_area_m2"] = 1.0; }), shape); },
                     {"field 'probes[0].measures[0].damage_area_m2'", "outside [0, 0.000303]"});
    expectInputError([&] { readCheckpoint(writeForged("volume", [&](json& j) { physical(j); j["steps"][0]["measures"][0]["wear_volume_m3"] = 1e-3; }), shape); },
                     {"field 'steps[0].measures[0].wear_volume_m3'"});
}

TEST(Checkpoint, FingerprintDifferencesNameTheFields) {
    const std::string a = R"({"study":{"run":{"cycles_Mc":5}},"input_contents_fnv1a":{"waveforms.file":"aa"}})";
    const std::string b = R"({"study":{"run":{"cycles_Mc":5}},"input_contents_fnv1a":{"waveforms.file":"bb"}})";
    const std::string d = describeFingerprintDifference(a, b);
    EXPECT_NE(d.find("'input_contents_fnv1a.waveforms.file' was \"aa\", is now \"bb\""), std::string::npos) << d;
    EXPECT_EQ(d.find("cycles_Mc"), std::string::npos) << d;  // only what differs
    const std::string e = describeFingerprintDifference("old run", "new run");
    EXPECT_NE(e.find("'old run'"), std::string::npos) << e;
    EXPECT_NE(e.find("'new run'"), std::string::npos) << e;
}

TEST(Checkpoint, AResumeMayChangeOnlyTheNumericalSettings) {
    const std::string a =
        R"({"study":{"run":{"cycles_Mc":5,"frames_per_cycle":50,"equilibrium_jacobian":"exact"},"overrides":[],)"
        R"("evolution":{"method":"variable","threshold_percent":0.5},"material":{"poissons_ratio":0.46}}})";
    const std::string b =
        R"({"study":{"run":{"cycles_Mc":10,"frames_per_cycle":100,"equilibrium_jacobian":"exact"},)"
        R"("overrides":["run.cycles_Mc=10"],"evolution":{"method":"fixed","threshold_percent":0.5},)"
        R"("material":{"poissons_ratio":0.46}}})";
    // Nothing else differs (the --set echo does not count).
    EXPECT_EQ(describeFingerprintDifference(a, b), "");
    EXPECT_EQ(nlohmann::json::parse(findResumableChanges(a, b)),
              nlohmann::json::parse(R"({"run.cycles_Mc":{"was":5,"now":10},"run.frames_per_cycle":{"was":50,"now":100},)"
                                    R"("evolution.method":{"was":"variable","now":"fixed"}})"));
    EXPECT_EQ(findResumableChanges(a, a), "{}");
    // A material change is named, the numerical ones are not.
    std::string c = b;
    c.replace(c.find("0.46"), 4, "0.40");
    const std::string d = describeFingerprintDifference(a, c);
    EXPECT_NE(d.find("'study.material.poissons_ratio' was 0.46, is now 0.4"), std::string::npos) << d;
    EXPECT_EQ(d.find("frames_per_cycle"), std::string::npos) << d;
    // Provenance accumulates resume by resume.
    const std::string once = appendResumeChange("[]", 4, findResumableChanges(a, b));
    const nlohmann::json twice = nlohmann::json::parse(appendResumeChange(once, 9, R"({"run.cycles_Mc":{"was":10,"now":12}})"));
    ASSERT_EQ(twice.size(), 2u);
    EXPECT_EQ(twice[0]["from_simulation"], 4);
    EXPECT_EQ(twice[1]["changed"]["run.cycles_Mc"]["now"], 12);
}

}  // namespace kneewear
