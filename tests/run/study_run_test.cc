// The run pipeline (plugin/run/study_run.h): a run that stops still hands
// over everything it finished, and a resume may change numerical settings
// (recorded as provenance) but nothing that changes what already ran.
#include "run/study_run.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>

#include "amti/amti_study.h"
#include "common/fnv1a.h"
#include "common/test_helpers.h"
#include "io/study.h"
#include "registry.h"

namespace kneewear {
namespace {

using nlohmann::json;
using testing::getTestDirectory;

// The default study, short: 0.75 Mc in fixed 0.25 Mc steps at 12 frames.
Study makeShortStudy(std::vector<std::string> more = {}) {
    std::vector<std::string> overrides = {"run.cycles_Mc=0.75", "evolution.method=fixed", "evolution.interval_Mc=0.25",
                                          "run.frames_per_cycle=12"};
    overrides.insert(overrides.end(), more.begin(), more.end());
    return readStudy(KNEEWEAR_SOURCE_DIR "/rigs/amti/default.toml", overrides);
}

// The AMTI station, whose forward analysis fails from its `failAt`-th cycle on.
class FailingStation : public AmtiStation {
public:
    FailingStation(const Study& study, int failAt) : AmtiStation(makeAmtiStationSpec(study)), m_failAt(failAt) {}
    std::vector<SimTK::State> simulateCycle(const SimTK::State& start, int n) override {
        if (++m_calls >= m_failAt) throw std::runtime_error("AmtiStation: no quasi-static equilibrium at t = 0.3 s");
        return AmtiStation::simulateCycle(start, n);
    }

private:
    int m_failAt, m_calls = 0;
};

json readJson(const std::string& path) { return json::parse(std::ifstream(path)); }

int countLines(const std::string& path) {
    std::ifstream in(path);
    int n = 0;
    for (std::string line; std::getline(in, line);) ++n;
    return n;
}

StudyRunResult runPipeline(const Study& study, Rig& rig, const std::string& out, bool resume) {
    StudyRunOptions options;
    options.resume = resume;
    options.overwrite = !resume;
    options.skipFigures = true;
    std::ostringstream log;
    return runStudyPipeline(study, rig, out, options, log);
}

}  // namespace

TEST(StudyRun, AStoppedRunWritesEverythingItFinishedAndResumesWithNewNumericalSettings) {
    const std::string out = getTestDirectory() + "/run";
    const Study study = makeShortStudy();
    {
        FailingStation station(study, 3);
        const StudyRunResult r = runPipeline(study, station, out, false);
        EXPECT_FALSE(r.isComplete());
        EXPECT_EQ(r.driver.steps.size(), 2u);
        EXPECT_GT(station.getContact().getNumEvaluations(), 0);
        EXPECT_EQ(readJson(out + "/summary.json")["contact_evaluations"], station.getContact().getNumEvaluations());
    }
    // The two finished simulations: summary (incomplete, with the error),
    // evolution table, frames and insert maps.
    const json stopped = readJson(out + "/summary.json");
    EXPECT_EQ(stopped["complete"], false);
    EXPECT_EQ(stopped["simulations"], 2);
    EXPECT_DOUBLE_EQ(stopped["cycles"].get<double>(), 5e5);
    EXPECT_NE(stopped["stopped_because"].get<std::string>().find("no quasi-static equilibrium at t = 0.3 s"),
              std::string::npos);
    EXPECT_GT(stopped["total"]["wear_volume_mm3"].get<double>(), 0);
    EXPECT_EQ(countLines(out + "/evolution.csv"), 1 + 2);
    std::ifstream stoppedTable(out + "/evolution.csv");
    const std::string stoppedRows((std::istreambuf_iterator<char>(stoppedTable)), std::istreambuf_iterator<char>());
    for (const char* f : {"/simulation_001_insert.vtp", "/simulation_002_insert.vtp", "/insert.pvd"})
        EXPECT_TRUE(std::filesystem::exists(out + f)) << f;

    // A study change that alters what already ran is refused, naming the field.
    {
        const Study other = makeShortStudy({"material.poissons_ratio=0.4", "run.frames_per_cycle=16"});
        std::unique_ptr<Rig> rig = makeRig(other);
        testing::expectInputError([&] { runPipeline(other, *rig, out, true); },
                                  {"checkpoint.json", "'study.material.poissons_ratio' was 0.46, is now 0.4"});
    }
    // Numerical settings may change: the run continues from simulation 3
    // with 16 frames and says so.
    const Study resumed = makeShortStudy({"run.frames_per_cycle=16"});
    const long long checkpointed = readJson(out + "/checkpoint.json")["contact_evaluations"];
    EXPECT_GT(checkpointed, 0);
    std::unique_ptr<Rig> rig = makeRig(resumed);
    const StudyRunResult r = runPipeline(resumed, *rig, out, true);
    EXPECT_TRUE(r.isComplete()) << r.stoppedBecause;
    const json done = readJson(out + "/summary.json");
    EXPECT_EQ(done["complete"], true);
    EXPECT_EQ(done["simulations"], 3);
    // Every part's evaluations: the stopped run's committed ones and this rig's (simulation 3).
    EXPECT_EQ(done["contact_evaluations"], checkpointed + rig->getContact().getNumEvaluations());
    EXPECT_EQ(done["run_id"], stopped["run_id"]);
    EXPECT_EQ(done["run_id"].get<std::string>().size(), 16u);
    EXPECT_EQ(countLines(out + "/evolution.csv"), 1 + 3);
    EXPECT_EQ(done["resume_changes"],
              json::parse(R"([{"from_simulation": 3, "changed": {"run.frames_per_cycle": {"was": 12, "now": 16}}}])"));
    EXPECT_EQ(done["fingerprint"]["study"]["run"]["frames_per_cycle"], 16);
    // The first two simulations' records are the stopped run's.
    std::ifstream doneTable(out + "/evolution.csv");
    const std::string doneRows((std::istreambuf_iterator<char>(doneTable)), std::istreambuf_iterator<char>());
    EXPECT_EQ(doneRows.substr(0, stoppedRows.size()), stoppedRows);
    EXPECT_GT(done["total"]["wear_volume_mm3"].get<double>(), stopped["total"]["wear_volume_mm3"].get<double>());
}

// Issue 36.6: a finished run resumed is a no-op that says so, and its
// summary keeps every field (cross-shear, sliding, totals).
TEST(StudyRun, AFinishedRunResumedIsANoOp) {
    const std::string out = getTestDirectory() + "/finished";
    const Study study = makeShortStudy({"run.cycles_Mc=0.5"});
    {
        std::unique_ptr<Rig> rig = makeRig(study);
        ASSERT_TRUE(runPipeline(study, *rig, out, false).isComplete());
    }
    std::ifstream before(out + "/summary.json");
    const std::string summary((std::istreambuf_iterator<char>(before)), std::istreambuf_iterator<char>());
    ASSERT_NE(summary.find("cross_shear"), std::string::npos);
    std::unique_ptr<Rig> rig = makeRig(study);
    const StudyRunResult again = runPipeline(study, *rig, out, true);
    EXPECT_TRUE(again.alreadyComplete);
    EXPECT_EQ(rig->getContact().getNumEvaluations(), 0);
    std::ifstream after(out + "/summary.json");
    EXPECT_EQ(std::string((std::istreambuf_iterator<char>(after)), std::istreambuf_iterator<char>()), summary);
    // A study whose total is below what ran says so, and what to do.
    testing::expectInputError([&] { runPipeline(makeShortStudy({"run.cycles_Mc=0.25"}), *rig, out, true); },
                              {"'run.cycles_Mc' = 0.25 is below the 0.5 Mc", "A run cannot be shortened"});
}

// Issue 36.8: another run's checkpoint in a folder is refused by its run
// id, while a legitimate resume with a changed resumable field goes on.
TEST(StudyRun, AnotherRunsCheckpointIsRefusedByItsRunId) {
    const std::string a = getTestDirectory() + "/a", b = getTestDirectory() + "/b";
    const Study study = makeShortStudy({"run.cycles_Mc=0.5"});
    for (const std::string& out : {a, b}) {
        std::unique_ptr<Rig> rig = makeRig(study);
        ASSERT_TRUE(runPipeline(study, *rig, out, false).isComplete());
    }
    EXPECT_NE(readJson(a + "/summary.json")["run_id"], readJson(b + "/summary.json")["run_id"]);
    std::filesystem::copy_file(b + "/checkpoint.json", a + "/checkpoint.json",
                               std::filesystem::copy_options::overwrite_existing);
    const Study longer = makeShortStudy({"run.cycles_Mc=0.75", "evolution.interval_Mc=0.05"});
    std::unique_ptr<Rig> rig = makeRig(longer);
    testing::expectInputError([&] { runPipeline(longer, *rig, a, true); },
                              {"holds simulation_001.sto of run", "but its checkpoint is run", "two runs' files"});
    const StudyRunResult r = runPipeline(longer, *rig, b, true);  // b's own checkpoint: goes on
    EXPECT_TRUE(r.isComplete()) << r.stoppedBecause;
    EXPECT_EQ(readJson(b + "/summary.json")["resume_changes"][0]["changed"].count("evolution.interval_Mc"), 1u);
}

// Issue 36.20: a checkpoint of another kneewear version resumes only when asked, and says so.
TEST(StudyRun, ACheckpointOfAnotherVersionResumesOnlyWhenAsked) {
    const std::string out = getTestDirectory() + "/version";
    {
        const Study study = makeShortStudy({"run.cycles_Mc=0.25"});
        std::unique_ptr<Rig> rig = makeRig(study);
        ASSERT_TRUE(runPipeline(study, *rig, out, false).isComplete());
    }
    json c = readJson(out + "/checkpoint.json");
    c["kneewear_version"] = "0.0.1";
    c.erase("checksum");
    c["checksum"] = calcFnv1aHex(c.dump());
    std::ofstream(out + "/checkpoint.json") << c.dump();
    const Study more = makeShortStudy({"run.cycles_Mc=0.5"});
    std::unique_ptr<Rig> rig = makeRig(more);
    testing::expectInputError([&] { runPipeline(more, *rig, out, true); },
                              {"was written by kneewear 0.0.1, this is kneewear", "--resume-other-version"});
    StudyRunOptions options;
    options.resume = options.allowOtherVersion = true;
    std::ostringstream log;
    ASSERT_TRUE(runStudyPipeline(more, *rig, out, options, log).isComplete());
    EXPECT_EQ(readJson(out + "/summary.json")["resume_changes"][0]["changed"]["kneewear_version"]["was"], "0.0.1");
}

}  // namespace kneewear
