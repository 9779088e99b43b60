// The sweep runner's contract, with a stand-in for `kneewear run` (a shell
// script whose behaviour the variant's --set values choose): every end of a
// variant is recorded and never stops the others, a rerun skips done
// variants and resumes unfinished ones, a folder keeps its design, the Slurm
// files carry no user string, and both executors give the same results.csv.
#include "sweep/sweep_runner.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/test_helpers.h"

namespace kneewear {
namespace {

namespace fs = std::filesystem;
using testing::expectInputError;
using testing::getTestDirectory;
using testing::writeTestFile;

const std::string kStudy = std::string(KNEEWEAR_SOURCE_DIR) + "/rigs/amti/default.toml";

// Records its call in DIR/calls.log, then fails, hangs, crashes or writes a
// summary whose wear volume is 2 x the variant's x.
const char* kFakeKneewear = R"(#!/bin/sh
out=""; resume=overwrite; sets=""
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out="$2"; shift ;;
    --set) sets="$sets $2"; shift ;;
    --resume) resume=resume ;;
  esac
  shift
done
mkdir -p "$out"
echo "$(basename "$out") $resume" >> "$out/../../calls.log"
case "$sets" in
  *behaviour=fail*) echo "kneewear: 0.000 / 5.000 Mc, simulation 1"; echo "kneewear: error: a deliberate failure"; exit 1 ;;
  *behaviour=hang*) sleep 30 ;;
  *behaviour=crash*) kill -SEGV $$ ;;
esac
x=$(echo "$sets" | sed -n 's/.*x=\([0-9.]*\).*/\1/p')
echo "{\"complete\": true, \"simulations\": 3, \"total\": {\"wear_volume_mm3\": $(awk "BEGIN { print 2 * $x }"), \"wear_depth_mm\": 0.1}}" > "$out/summary.json"
)";

// getTestDirectory()/name, emptied (an earlier run of the test leaves its folders).
std::string makeEmptyFolder(const std::string& name) {
    const std::string dir = getTestDirectory() + "/" + name;
    fs::remove_all(dir);
    return dir;
}

std::string writeFake() {
    const std::string path = writeTestFile("fake_kneewear", kFakeKneewear);
    fs::permissions(path, fs::perms::owner_all);
    return path;
}

SweepSpec makeSpec(const std::string& extra = "") {
    return readSweep(writeTestFile("sweep.toml", "study = \"" + kStudy + "\"\ndesign = \"list\"\ntime_limit_s = 1\n" + extra + R"(
[[variables]]
name = "behaviour"
cases = [{ label = "ok", set = ["behaviour=ok"] }, { label = "fail", set = ["behaviour=fail"] },
         { label = "hang", set = ["behaviour=hang"] }, { label = "crash", set = ["behaviour=crash"] },
         { label = "ok, again", set = ["behaviour=ok"] }]
[[variables]]
field = "x"
values = [1.5, 2.0, 3.0, 4.0, 5.25]
)"));
}

std::string readFile(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// results.csv without its wall-time column (the last).
std::string dropWallTimes(const std::string& csv) {
    std::istringstream in(csv);
    std::string out;
    for (std::string line; std::getline(in, line);) out += line.substr(0, line.rfind(',')) + "\n";
    return out;
}

int countLines(const std::string& path, const std::string& part) {
    std::istringstream in(readFile(path));
    int n = 0;
    for (std::string line; std::getline(in, line);) n += line.find(part) != std::string::npos;
    return n;
}

TEST(SweepRunner, EveryEndIsRecordedAndNoneStopsTheOthers) {
    const std::string fake = writeFake(), dir = makeEmptyFolder("out");
    const SweepFolder folder(dir, makeSpec());
    EXPECT_EQ(runSweepLocally(folder, folder.getVariants(), 2, {fake}), 3);
    const std::vector<SweepVariant>& v = folder.getVariants();
    EXPECT_EQ(folder.findStatus(v[0]).state, VariantState::Complete);
    EXPECT_EQ(folder.findStatus(v[1]).message, "kneewear: error: a deliberate failure");
    EXPECT_EQ(folder.findStatus(v[2]).message, "timed out after 1 s");
    EXPECT_GE(folder.findStatus(v[2]).wallSeconds, 1.0);
    EXPECT_LT(folder.findStatus(v[2]).wallSeconds, 10.0);  // killed, not waited for
    EXPECT_EQ(folder.findStatus(v[3]).message, "killed by signal 11 (Segmentation fault)");
    EXPECT_EQ(folder.findStatus(v[4]).state, VariantState::Complete);

    const std::string csv = readFile(collectSweep(folder));
    std::istringstream lines(dropWallTimes(csv));
    std::string header, row;
    std::getline(lines, header);
    EXPECT_EQ(header, "variant,behaviour,x,status,simulations,total.wear_depth_mm,total.wear_volume_mm3,message");
    EXPECT_NE(csv.find(",message,wall_s\n"), std::string::npos);
    std::getline(lines, row);
    EXPECT_EQ(row, "v0001,ok,1.5,complete,3,0.1,3,");
    std::getline(lines, row);
    EXPECT_EQ(row, "v0002,fail,2.0,failed,,,,kneewear: error: a deliberate failure");
    for (int k = 0; k < 3; ++k) std::getline(lines, row);
    EXPECT_EQ(row, "v0005,\"ok, again\",5.25,complete,3,0.1,10.5,");
    EXPECT_NE(describeSweepStatus(folder).find("5 variants: 2 complete, 3 failed, 0 unfinished"), std::string::npos);
}

TEST(SweepRunner, ARerunSkipsDoneVariantsResumesUnfinishedOnesAndRetriesFailedOnesOnRequest) {
    const std::string fake = writeFake(), dir = makeEmptyFolder("out");
    {
        const SweepFolder folder(dir, makeSpec());
        runSweepLocally(folder, folder.getVariants(), 2, {fake});
    }
    const SweepFolder folder(dir, makeSpec());  // reopened with the same design
    EXPECT_TRUE(folder.findVariantsToRun(false).empty());
    ASSERT_EQ(folder.findVariantsToRun(true).size(), 3u);
    // v0005 stopped without its marker (killed with its executor) after a checkpoint.
    fs::remove(dir + "/status/v0005.json");
    std::ofstream(dir + "/variants/v0005/checkpoint.json") << "{}";
    EXPECT_EQ(folder.findStatus(folder.getVariants()[4]).state, VariantState::Unfinished);
    const std::vector<SweepVariant> todo = folder.findVariantsToRun(false);
    ASSERT_EQ(todo.size(), 1u);
    EXPECT_EQ(runSweepLocally(folder, todo, 2, {fake}), 0);
    EXPECT_EQ(countLines(dir + "/calls.log", "v0005 resume"), 1);
    EXPECT_EQ(countLines(dir + "/calls.log", "v0001"), 1);  // never run twice
    EXPECT_EQ(runSweepLocally(folder, folder.findVariantsToRun(true), 2, {fake}), 3);
    EXPECT_EQ(countLines(dir + "/calls.log", "v0002"), 2);
}

TEST(SweepRunner, AFolderKeepsItsDesign) {
    const std::string dir = makeEmptyFolder("out");
    SweepFolder(dir, makeSpec());
    SweepSpec other = makeSpec();
    other.variables[1].cases[3].overrides = {"x=4.5"};
    expectInputError([&] { SweepFolder(dir, other); }, {"holds a different design (variant v0004 differs"});
    expectInputError([&] { SweepFolder(getTestDirectory() + "/none"); }, {"is not a sweep folder"});
}

TEST(SweepRunner, SlurmFilesCarryNoUserStringAndGiveTheLocalResults) {
    const std::string fake = writeFake();
    const std::string odd = makeEmptyFolder("odd dir; $(touch pwned) 'q\"");
    const SweepFolder slurm(odd, makeSpec("[slurm]\nvariants_per_task = 2\nthrottle = 2\ntime_per_task_min = 5.5\n"));
    const SlurmSubmission sub = prepareSlurmSubmission(slurm, slurm.getVariants(), {fake}, true);
    EXPECT_EQ(sub.number, 1);
    EXPECT_EQ(sub.tasks, 3);
    const std::string script = readFile(odd + "/slurm/task.sh");
    EXPECT_EQ(script.find("odd"), std::string::npos) << script;
    EXPECT_EQ(script.find(fake), std::string::npos) << script;
    const std::vector<std::string> expected = {"--parsable", "--job-name=kneewear-sweep", "--chdir=" + fs::absolute(odd).string(),
                                               "--array=0-2%2", "--time=6", "--cpus-per-task=1",
                                               "--output=slurm/task_1_%a.out", "slurm/task.sh", "1"};
    EXPECT_EQ(std::vector<std::string>(sub.sbatch.begin() + 1, sub.sbatch.end()), expected);
    EXPECT_EQ(fs::read_symlink(odd + "/slurm/kneewear"), fs::absolute(fake));
    // The array's tasks, run as Slurm would run them, against the local pool.
    int failed = 0;
    for (int task = 0; task < sub.tasks; ++task) failed += runSlurmTask(slurm, 1, task, fake);
    EXPECT_EQ(failed, 3);
    EXPECT_FALSE(fs::exists(getTestDirectory() + "/pwned"));
    const SweepFolder local(makeEmptyFolder("local"), makeSpec());
    runSweepLocally(local, local.getVariants(), 2, {fake});
    EXPECT_EQ(dropWallTimes(readFile(collectSweep(slurm))), dropWallTimes(readFile(collectSweep(local))));
    // A second submission takes only what is still to run.
    const SlurmSubmission again = prepareSlurmSubmission(slurm, slurm.findVariantsToRun(true), {fake}, true);
    EXPECT_EQ(again.number, 2);
    EXPECT_EQ(again.tasks, 2);
}

}  // namespace
}  // namespace kneewear
