// `kneewear bench cycle`: cost of one simulated cycle of a rig's example
// study (static pose + 50 quasi-static frames), its contact evaluations per
// frame, and the cost of one contact evaluation, with peak memory, on one
// thread and on all processors side by side. A knee station (the AMTI, the
// ISO 14243-1 or a plug-in's) runs on the default implant geometry with
// inserts of about 4k, 16k and 64k elements, or on named implant variants
// at their own sizes; any other rig on its example study as it is.
#include <stdlib.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <memory>
#include <sstream>
#include <nlohmann/json.hpp>

#include "cli/bench_timing.h"
#include "cli/commands.h"
#include "common/input_error.h"
#include "common/fork_join.h"
#include "common/installation.h"
#include "common/peak_memory.h"
#include "registry.h"

namespace kneewear::cli {
namespace {

// One cycle (static pose + frames) and one contact evaluation at the frame of
// peak load, on `threads` threads per evaluation.
struct CycleTiming {
    double cycleSeconds = 0, staticSeconds = 0, evaluationSeconds = 0, inContact = 0;
    double evaluationsPerFrame = 0;  ///< contact evaluations of the cycle's frames, per frame
    double searchedAfresh = 0;       ///< share of the frames' layer subtrees searched afresh (not from candidates)
    int elements = 0;                ///< insert elements
};

CycleTiming timeCycle(Study study, int threads, int frames, double secondsPerCase) {
    study.threads = threads;
    const std::unique_ptr<Rig> rig = makeRig(study);
    CycleTiming t;
    auto start = std::chrono::steady_clock::now();
    const SimTK::State pose = rig->findStaticPose();
    t.staticSeconds = getSeconds(start);
    const ElasticFoundationContact& contact = rig->getContact();
    const long before = contact.getNumEvaluations();
    const long searchesBefore = contact.getNumSubtreeSearches(), reusesBefore = contact.getNumSubtreeReuses();
    start = std::chrono::steady_clock::now();
    const std::vector<SimTK::State> cycle = rig->simulateCycle(pose, frames);
    t.cycleSeconds = getSeconds(start) + t.staticSeconds;
    t.evaluationsPerFrame = double(contact.getNumEvaluations() - before) / frames;
    const double searches = contact.getNumSubtreeSearches() - searchesBefore;
    t.searchedAfresh = searches / std::max(1.0, searches + contact.getNumSubtreeReuses() - reusesBefore);
    for (const SimTK::State& s : cycle) t.inContact += contact.getContactReport(s).total.numInContact;
    t.inContact /= frames;
    t.elements = contact.getNumElements();

    // q[0] is a coordinate of the stations' first mobilizer (flexion): nudging
    // it moves the femur against the insert.
    t.evaluationSeconds = 1e-6 * timeEvaluation(contact.getForceSubsystem().getMultibodySystem(), cycle[frames * 13 / 100],
                                                0, {0, 2e-7}, secondsPerCase);
    return t;
}

// Mean cost (us) of handing an empty section to `threads` threads and back,
// with kneewear's pool and with Simbody's ParallelExecutor.
struct HandOffTiming {
    double poolMicroseconds = 0, simbodyMicroseconds = 0;
};

HandOffTiming timeHandOff(int threads) {
    constexpr int kSections = 20000;
    std::atomic<int> sink{0};
    ForkJoinPool pool(threads);
    auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < kSections; ++i) pool.run([&](int part) { sink += part; });
    HandOffTiming t;
    t.poolMicroseconds = getSeconds(start) * 1e6 / kSections;

    struct Empty : SimTK::ParallelExecutor::Task {
        std::atomic<int>& sink;
        explicit Empty(std::atomic<int>& s) : sink(s) {}
        void execute(int part) override { sink += part; }
    } task(sink);
    SimTK::ParallelExecutor executor(threads);
    executor.execute(task, threads);  // starts its threads
    start = std::chrono::steady_clock::now();
    for (int i = 0; i < kSections; ++i) executor.execute(task, threads);
    t.simbodyMicroseconds = getSeconds(start) * 1e6 / kSections;
    return t;
}

}  // namespace

std::vector<std::string> getCycleBenchRigNames() {
    std::vector<std::string> names;
    for (const RigType& t : getRigTypes())
        if (!t.exampleStudy.empty()) names.push_back(t.name);
    return names;
}

int runCycleBench(bool json, double secondsPerCase, const std::vector<std::string>& variants, const std::string& rig,
                  const std::vector<std::string>& plugins, std::ostream& out) {
    for (const std::string& path : plugins) loadRigPlugin(path);
    if (const std::vector<std::string> names = getCycleBenchRigNames();
        std::find(names.begin(), names.end(), rig) == names.end()) {
        std::string known;
        for (const std::string& n : names) known += (known.empty() ? "" : ", ") + n;
        throw InputError("--rig", "'" + rig + "' is not a rig with an example study",
                         "Name one of: " + known + " (a plug-in's rig after --plugin LIB)");
    }
    Study named;
    named.rig = rig;
    const RigType& type = findRigType(named);
    const std::string studyPath = type.exampleStudy;
    // Implant variants are knee geometries: a rig that reads no [implant] is
    // timed on its example study as it is.
    const bool knee = readsTable(type, "implant") && readsTable(type, "waveforms");
    if (!knee && !variants.empty())
        throw InputError("--variant", "'" + variants.front() + "' is an implant geometry; rig '" + rig + "' reads no [implant]",
                         "Leave out --variant: the rig's example study is timed as it is");
    const int frames = 50;
    const int threads = std::max(2, ForkJoinPool::getNumProcessors());
    const HandOffTiming handOff = timeHandOff(threads);
    if (json)
        out << nlohmann::json{{"threads", threads},
                              {"hand_off_us_kneewear_pool", handOff.poolMicroseconds},
                              {"hand_off_us_simbody_parallel_executor", handOff.simbodyMicroseconds}}
                   .dump()
            << '\n';
    else
        out << "hand-off of an empty section to " << threads << " threads and back: ForkJoinPool "
            << std::setprecision(3) << handOff.poolMicroseconds << " us, SimTK::ParallelExecutor " << handOff.simbodyMicroseconds
            << " us\n";
    if (!json)
        out << "kneewear bench cycle: " << rig << " station (" << studyPath << "), "
            << (!knee ? "its example study" : variants.empty() ? "default implant geometry" : "implant variants") << ", " << frames
            << " quasi-static frames; one evaluation = set q + realize(Dynamics); 1 vs " << threads
            << " threads per evaluation\n"
            << std::setw(16) << "variant" << std::setw(10) << "elements" << std::setw(12) << "in_contact" << std::setw(12) << "cycle_s_1"
            << std::setw(12) << "cycle_s_" + std::to_string(threads) << std::setw(12) << "static_s"
            << std::setw(12) << "eval_us_1" << std::setw(12) << "eval_us_" + std::to_string(threads)
            << std::setw(10) << "speedup" << std::setw(16) << "us_per_contact" << std::setw(14)
            << "peak_rss_MB" << std::setw(11) << "evals_fr" << std::setw(10) << "afresh" << '\n';
    // Each case is the example study with the meshes of the default geometry
    // refined in place, or of a variant, placed as a study places them
    // (flexion axis found from the femoral component), through files in a
    // temporary folder.
    std::string folder = (std::filesystem::temp_directory_path() / "kneewear-bench-cycle-XXXXXX").string();
    if (!mkdtemp(folder.data())) throw std::runtime_error("bench cycle: cannot make a temporary folder " + folder);
    const std::unique_ptr<std::string, void (*)(std::string*)> removeFolder(
        &folder, [](std::string* f) { std::filesystem::remove_all(*f); });
    std::vector<std::pair<std::string, CruciateRetainingImplantSpec>> implants;
    if (knee && variants.empty())
        for (const int cellsMl : {56, 110, 220}) {
            CruciateRetainingImplantSpec implant;
            implant.insertCellsMl = cellsMl;
            implant.insertCellsAp = cellsMl * 2 / 3;
            implants.emplace_back("default", implant);
        }
    for (const std::string& name : variants) implants.emplace_back(name, makeImplantVariant(name));
    std::vector<std::pair<std::string, Study>> cases;
    if (!knee) cases.emplace_back("example", readStudy(studyPath));
    for (size_t i = 0; i < implants.size(); ++i) {
        const std::string dir = folder + "/" + std::to_string(i);
        std::ostringstream quiet;
        writeImplant(implants[i].second, dir, true, quiet);  // its own temporary folder
        cases.emplace_back(implants[i].first, readStudy(studyPath, {"implant.femoral=\"" + dir + "/femoral_component.stl\"",
                                                                    "implant.insert=\"" + dir + "/insert_articular.stl\"",
                                                                    "implant.backing=\"" + dir + "/insert_backing.stl\""}));
    }
    for (const auto& [variant, study] : cases) {
        const CycleTiming one = timeCycle(study, 1, frames, secondsPerCase);
        const CycleTiming many = timeCycle(study, threads, frames, secondsPerCase);
        const double peakMb = getPeakMemoryMegabytes();
        const int elements = one.elements;
        const double speedup = one.evaluationSeconds / many.evaluationSeconds;
        if (json) {
            out << nlohmann::json{{"rig", rig},
                                  {"variant", variant},
                                  {"elements", elements},
                                  {"in_contact_mean", one.inContact},
                                  {"threads", threads},
                                  {"cycle_seconds_1_thread", one.cycleSeconds},
                                  {"cycle_seconds_threads", many.cycleSeconds},
                                  {"static_seconds", one.staticSeconds},
                                  {"evaluation_us_1_thread", one.evaluationSeconds * 1e6},
                                  {"evaluation_us_threads", many.evaluationSeconds * 1e6},
                                  {"evaluation_speedup", speedup},
                                  {"us_per_element_in_contact", one.evaluationSeconds * 1e6 / one.inContact},
                                  {"peak_rss_MB", peakMb},
                                  {"evaluations_per_frame", one.evaluationsPerFrame},
                                  {"subtrees_searched_afresh_share", one.searchedAfresh}}
                       .dump()
                << '\n';
        } else {
            out << std::fixed << std::setw(16) << variant << std::setw(10) << elements << std::setw(12) << std::setprecision(0) << one.inContact
                << std::setw(12) << std::setprecision(3) << one.cycleSeconds << std::setw(12) << many.cycleSeconds
                << std::setw(12) << one.staticSeconds << std::setw(12) << std::setprecision(0)
                << one.evaluationSeconds * 1e6 << std::setw(12) << many.evaluationSeconds * 1e6 << std::setw(10)
                << std::setprecision(2) << speedup << std::setw(16) << std::setprecision(3)
                << one.evaluationSeconds * 1e6 / one.inContact << std::setw(14) << std::setprecision(1) << peakMb
                << std::setw(11) << one.evaluationsPerFrame << std::setw(10) << std::setprecision(2)
                << one.searchedAfresh << '\n';
        }
    }
    return 0;
}

}  // namespace kneewear::cli
