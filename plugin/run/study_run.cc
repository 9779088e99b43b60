#include "run/study_run.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "common/folder_lock.h"
#include "common/input_error.h"
#include "common/message_text.h"
#include "common/peak_memory.h"
#include "driver/checkpoint.h"
#include "common/installation.h"
#include "io/result_files.h"
#include "run/figures.h"
#include "run/kinematics_comparison.h"

namespace kneewear {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double getSecondsSince(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

// Fails before any long work if DIR cannot hold results.
void checkOutputFolder(const std::string& dir) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    const std::string probe = dir + "/.kneewear_write_test";
    std::ofstream out(probe);
    out << "ok";
    out.close();
    if (ec || !out)
        throw InputError(
            dir, "output folder cannot be created or written" + (ec ? ": " + ec.message() : std::string()),
            "Choose a writable --out folder");
    fs::remove(probe, ec);
}

// The files a run writes into its folder; nothing else there is touched.
bool isRunOutput(const std::string& name) {
    static const std::regex owned(
        R"((simulation_[0-9]{3,}(\.sto|\.csv|_insert\.vtp))|insert\.pvd|summary\.json|evolution\.csv|)"
        R"(checkpoint\.json(\.tmp)?|wear_volume\.png|depth_area\.png|damage_map\.png|kinematics_vs_measured\.png)");
    return std::regex_match(name, owned);
}

std::vector<fs::path> findRunOutputs(const std::string& dir) {
    std::vector<fs::path> found;
    for (const fs::directory_entry& e : fs::directory_iterator(dir))
        if (isRunOutput(e.path().filename().string())) found.push_back(e.path());
    std::sort(found.begin(), found.end());
    return found;
}

void removeFiles(const std::vector<fs::path>& files) {
    for (const fs::path& f : files) {
        std::error_code ec;
        fs::remove(f, ec);
        if (ec) throw InputError(f.string(), "cannot be removed: " + ec.message(), "Check the folder's permissions");
    }
}

// A study input stored under a result's name in the output folder would be
// deleted by --overwrite or rewritten by the run: refused in every mode.
void refuseInputsAmongOutputs(const Study& study, const std::string& dir) {
    std::error_code ec;
    const fs::path folder = fs::weakly_canonical(dir, ec);
    for (const auto& [field, path] : std::initializer_list<std::pair<const char*, const std::string*>>{
             {"implant.femoral", &study.femoralMesh}, {"implant.insert", &study.insertMesh},
             {"implant.backing", &study.backingMesh}, {"waveforms.file", &study.waveformsFile},
             {"(the study)", &study.source}}) {
        if (path->empty()) continue;
        const fs::path input = fs::weakly_canonical(*path, ec);
        if (input.parent_path() == folder && isRunOutput(input.filename().string()))
            throw InputError(study.source.empty() ? "(study)" : study.source,
                             std::string("field '") + field + "' names " + input.string() +
                                 ", a file the run writes in its output folder",
                             "Move or rename the input, or choose another --out");
    }
}

// A folder holding an earlier run is refused unless the run resumes it or
// replaces it (--overwrite), so no stale simulation file sits beside new ones.
void prepareOutputFolder(const std::string& dir, const StudyRunOptions& options) {
    if (options.resume) return;  // the checkpoint owns the folder; stale simulations go as they are redone
    const std::vector<fs::path> earlier = findRunOutputs(dir);
    if (earlier.empty()) return;
    if (!options.overwrite) {
        std::string names;
        for (size_t i = 0; i < earlier.size() && i < 4; ++i) names += (i ? ", " : "") + earlier[i].filename().string();
        if (earlier.size() > 4) names += ", ...";
        throw InputError(dir, "holds " + std::to_string(earlier.size()) + " result files of an earlier run (" + names + ")",
                         "Resume it with --resume, choose another --out, or pass --overwrite to remove those files first");
    }
    removeFiles(earlier);
    std::cerr << "kneewear: --overwrite: removed " << earlier.size() << " result files of an earlier run from " << dir
              << '\n';
}

// Simulation files numbered `first` or later: left by a run killed before
// its checkpoint, or by a longer earlier run; the resumed run rewrites them.
void removeSimulationFilesFrom(const std::string& dir, int first) {
    static const std::regex numbered(R"(simulation_([0-9]{3,})(\.sto|\.csv|_insert\.vtp))");
    std::vector<fs::path> stale;
    std::smatch m;
    for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
        const std::string name = e.path().filename().string();
        if (std::regex_match(name, m, numbered) && std::stoi(m[1].str()) >= first) stale.push_back(e.path());
    }
    removeFiles(stale);
}

nlohmann::json toJson(const DamageMeasures& m, double cycles, double density) {
    return {{"wear_volume_mm3", m.wearVolume * 1e9},
            {"damage_volume_mm3", m.damageVolume * 1e9},
            {"wear_depth_mm", m.wearDepth * 1e3},
            {"damage_depth_mm", m.damageDepth * 1e3},
            {"wear_area_mm2", m.wearArea * 1e6},
            {"damage_area_mm2", m.damageArea * 1e6},
            {"wear_mass_mg", milligramsFromVolume(m.wearVolume, density)},
            {"wear_rate_mm3_per_Mc", cycles > 0 ? m.wearVolume * 1e9 / (cycles / 1e6) : 0.0}};
}

// The rig's frame outputs, then the contact force, area and peak pressure
// per region and in total, at each of one simulation's frames.
void writeSimulationFrames(const std::string& base, const Rig& rig, const SimulationView& view, const std::string& runId) {
    const std::vector<std::string>& names = rig.getContact().getParameters().regions.names;
    std::vector<NamedColumn> cols = {{"time", {}}};
    for (size_t i = 0; i < view.frames.size(); ++i) {
        const std::vector<FrameOutput> outputs = rig.calcFrameOutputs(view.frames[i]);
        const ContactReport& r = view.reports[i];
        std::vector<std::pair<std::string, double>> row = {{"time", view.frames[i].getTime()}};
        for (const FrameOutput& o : outputs) row.emplace_back(o.name, o.value);
        // Force along the layer body's (insert's) z axis as the load cell measures it.
        row.emplace_back("contact_force_total_N", -r.total.forceOnLayerInG[2]);
        for (size_t k = 0; k < names.size(); ++k)
            row.emplace_back("contact_force_" + names[k] + "_N", -r.regions[k].forceOnLayerInG[2]);
        row.emplace_back("contact_area_total_mm2", r.total.contactArea * 1e6);
        row.emplace_back("peak_pressure_MPa", r.total.peakPressure * 1e-6);
        if (i == 0)
            for (size_t c = 1; c < row.size(); ++c) cols.push_back({row[c].first, {}});
        for (size_t c = 0; c < row.size(); ++c) cols[c].second.push_back(row[c].second);
    }
    writeStoAndCsv(base, "kneewear simulation frames", cols, {{"run_id", runId}});
}

void writeInsertVtp(const std::string& path, Rig& rig, const SimulationView& view,
                    const std::vector<CrossShear>& crossShears) {
    const SurfaceMesh& insert = rig.getContact().getLayerSurface();
    const int n = insert.getNumElements();
    std::vector<double> peak(n, 0.0), thicknessMm = rig.getContact().getParameters().thickness;
    for (const ContactReport& r : view.reports)
        for (const ElementContact& c : r.proximity) peak[c.element] = std::max(peak[c.element], c.pressure * 1e-6);
    for (double& h : thicknessMm) h *= 1e3;
    const DamageState& d = rig.updDamageField().getState();
    std::vector<double> wear(d.wearDepth), creep(d.creepDepth), damage(n);
    for (int e = 0; e < n; ++e) {
        damage[e] = d.getDamageDepth(e) * 1e3;
        wear[e] *= 1e3;
        creep[e] *= 1e3;
    }
    // Cross-shear of this simulation's cycle in the wear law's convention; the orientation from the
    // element's e1 (the insert's x projected, calcTangentBasis); 0 where it
    // is undefined (no sliding, or CS = 0.5), which VTK's ASCII reader
    // cannot take as NaN.
    std::vector<double> crossShear(n), orientationDeg(n);
    for (int e = 0; e < n; ++e) {
        const CrossShear& cs = crossShears[e];
        crossShear[e] = cs.ratio;
        orientationDeg[e] = cs.orientationDefined ? cs.orientation * 180 / SimTK::Pi : 0.0;
    }
    std::vector<NamedColumn> cells;
    cells.emplace_back("wear_depth_mm", std::move(wear));
    cells.emplace_back("creep_depth_mm", std::move(creep));
    cells.emplace_back("damage_depth_mm", std::move(damage));
    cells.emplace_back("peak_pressure_MPa", std::move(peak));
    cells.emplace_back("thickness_mm", std::move(thicknessMm));
    cells.emplace_back("cross_shear", std::move(crossShear));
    cells.emplace_back("principal_orientation_deg", std::move(orientationDeg));
    writeVtp(path, insert, cells);
}

void writeEvolutionCsv(const std::string& path, const std::vector<std::string>& regionNames,
                       const std::vector<StepRecord>& steps) {
    std::ostringstream evolution;
    evolution << "simulation,start_cycles,cycles,end_cycles";
    for (const std::string& r : regionNames)
        for (const char* m : {"wear_volume_mm3", "damage_volume_mm3", "wear_depth_mm", "damage_depth_mm",
                              "wear_area_mm2", "damage_area_mm2"})
            evolution << ',' << r << '_' << m;
    evolution << '\n' << std::setprecision(10);
    for (const StepRecord& s : steps) {
        evolution << s.simulation << ',' << s.startCycles << ',' << s.cycles << ',' << s.startCycles + s.cycles;
        for (const DamageMeasures& m : s.measures)
            evolution << ',' << m.wearVolume * 1e9 << ',' << m.damageVolume * 1e9 << ',' << m.wearDepth * 1e3 << ','
                      << m.damageDepth * 1e3 << ',' << m.wearArea * 1e6 << ',' << m.damageArea * 1e6;
        evolution << '\n';
    }
    writeTextFile(path, evolution.str());
}

// Progress on stderr: a bar on a terminal, log lines otherwise. The time
// left is the measured cost per simulation times the simulations the
// evolution rule still needs (estimateRemainingSimulations).
class Progress {
public:
    explicit Progress(const Study& study) : m_study(study), m_tty(isatty(fileno(stderr))) {}
    ~Progress() {
        if (m_tty && m_drawn) std::cerr << '\n';
    }

    void onStart(int simulation, double startCycles) {
        m_simulationStart = Clock::now();
        std::ostringstream line;
        line << std::fixed << std::setprecision(3) << startCycles / 1e6 << " / " << m_study.totalCycles / 1e6
             << " Mc, simulation " << simulation << ": static, forward and inverse analysis ("
             << m_study.framesPerCycle << " frames)";
        if (m_simulationSeconds > 0) line << std::setprecision(1) << ", " << m_simulationSeconds << " s each";
        show(startCycles, line.str());
    }

    void onStep(const StepRecord& step) {
        const double seconds = getSecondsSince(m_simulationStart);
        m_simulationSeconds = m_simulationSeconds > 0 ? 0.5 * (m_simulationSeconds + seconds) : seconds;
        const double done = step.startCycles + step.cycles;
        const int more = estimateRemainingSimulations(m_study.evolution, m_lastCycles, step.cycles,
                                                      m_study.totalCycles - done);
        m_lastCycles = step.cycles;
        std::ostringstream line;
        line << std::fixed << std::setprecision(3) << done / 1e6 << " / " << m_study.totalCycles / 1e6
             << " Mc, simulation " << step.simulation << " done in " << std::setprecision(1) << seconds
             << " s, damage depth " << std::setprecision(3) << step.measures.back().damageDepth * 1e3 << " mm";
        if (more > 0)
            line << ", about " << more << " more simulation" << (more > 1 ? "s" : "") << ", ETA "
                 << std::setprecision(0) << more * m_simulationSeconds << " s";
        show(done, line.str());
    }

    void onFigures() { show(m_study.totalCycles, "making figures (scripts/plot_knee.py)"); }

private:
    void show(double cycles, const std::string& text) {
        if (!m_tty) {
            std::cerr << "kneewear: " << text << '\n';
            return;
        }
        const int width = 30;
        const int filled = std::clamp(static_cast<int>(width * cycles / m_study.totalCycles), 0, width);
        std::cerr << "\r\033[K[" << std::string(filled, '#') << std::string(width - filled, ' ') << "] " << text
                  << std::flush;
        m_drawn = true;
    }

    const Study& m_study;
    Clock::time_point m_simulationStart;
    bool m_tty, m_drawn = false;
    double m_simulationSeconds = 0, m_lastCycles = 0;
};

// The run_id a result file of the folder carries ("" if it carries none):
// summary.json's field, a simulation .sto's header line.
std::string readRunId(const fs::path& file) {
    std::ifstream in(file);
    if (file.extension() == ".json") {
        try {
            const nlohmann::json j = nlohmann::json::parse(in);
            return j.is_object() ? j.value("run_id", "") : "";
        } catch (const nlohmann::json::exception&) {
            return "";
        }
    }
    for (std::string line; std::getline(in, line) && line != "endheader";)
        if (line.rfind("run_id=", 0) == 0) return line.substr(7);
    return "";
}

// A resume continues the folder's own run: every result file that carries a
// run_id carries the checkpoint's (another run's checkpoint copied in, or
// a folder holding two runs' files, is refused).
void checkFolderIsOneRun(const std::string& dir, const std::string& runId) {
    if (runId.empty()) return;  // a checkpoint older than run ids
    static const std::regex carriesId(R"(summary\.json|simulation_[0-9]{3,}\.sto)");
    for (const fs::path& f : findRunOutputs(dir)) {
        if (!std::regex_match(f.filename().string(), carriesId)) continue;
        const std::string other = readRunId(f);
        if (!other.empty() && other != runId)
            throw InputError(dir, "holds " + f.filename().string() + " of run " + shortenForMessage(other, 64) +
                                      ", but its checkpoint is run " + runId + "'s",
                             "These are two runs' files: resume only the folder a run wrote, or start anew "
                             "with --overwrite");
    }
}

// Before a resume: the checkpoint read for its identity, and a study whose
// total is below what already ran refused with what to do.
CheckpointIdentity checkResume(const Study& study, const std::string& dir) {
    const CheckpointIdentity id = readCheckpointIdentity(dir + "/checkpoint.json");
    if (id.cycles > study.totalCycles * (1 + 1e-12)) {
        std::ostringstream what;
        what << "field 'run.cycles_Mc' = " << study.totalCycles / 1e6 << " is below the " << id.cycles / 1e6
             << " Mc this folder's run has already simulated (" << dir << ")";
        throw InputError(study.source.empty() ? "(study)" : study.source, what.str(),
                         "A run cannot be shortened: keep its results as they are, raise run.cycles_Mc to continue "
                         "it, or run the shorter study into another folder");
    }
    checkFolderIsOneRun(dir, id.runId);
    return id;
}

// Whether the folder's run already reached its total, as its complete
// summary.json of the same run says. A finished run resumed with another
// study or edited inputs is refused as the driver refuses any resume.
bool isFinished(const std::string& dir, const CheckpointIdentity& id, const Study& study,
                const std::map<std::string, std::string>& fingerprintedFiles) {
    std::ifstream in(dir + "/summary.json");
    if (!in || id.runId.empty() || id.cycles < study.totalCycles * (1 - 1e-12)) return false;
    try {
        const nlohmann::json s = nlohmann::json::parse(in);
        if (!s.value("complete", false) || s.value("run_id", "") != id.runId) return false;
    } catch (const nlohmann::json::exception&) {
        return false;
    }
    const std::string other =
        describeFingerprintDifference(id.fingerprint, describeRunFingerprint(study, fingerprintedFiles));
    if (!other.empty())
        throw InputError(dir + "/checkpoint.json", "was written by a different run: " + other,
                         "Resume with the study and input files that wrote it, or run without --resume");
    return true;
}

// The driver's settings for a run of `study` into outDir (`resumed`: the
// checkpoint's identity, when resuming).
DriverSettings makeDriverSettings(const Study& study, const std::string& outDir, const StudyRunOptions& options,
                                  const CheckpointIdentity& resumed) {
    DriverSettings settings;
    settings.laws = study.laws;
    settings.evolution = study.evolution;
    settings.totalCycles = study.totalCycles;
    settings.framesPerCycle = study.framesPerCycle;
    settings.detectionThreshold = study.detectionThreshold;
    settings.checkpointPath = outDir + "/checkpoint.json";
    settings.fingerprint = describeRunFingerprint(study, options.fingerprintedFiles);
    settings.runId = options.resume && !resumed.runId.empty() ? resumed.runId : makeRunId();
    settings.kneewearVersion = getVersion();
    settings.allowOtherVersion = options.allowOtherVersion;
    settings.startTime = options.startTime;
    return settings;
}

// summary.json's contents (README "Outputs"): the run, its inputs' fingerprint
// and the last simulation's measures per region.
nlohmann::json makeSummary(const Study& study, const Rig& rig, const StudyRunResult& run, const StudyRunOptions& options,
                           const std::string& fingerprint, const std::vector<std::string>& regionNames,
                           const std::vector<CycleSlidingSummary>& lastSliding, double memory) {
    const DriverResult& result = run.driver;
    const double cycles = result.finalState.cycles;
    nlohmann::json summary = {{"kneewear_version", getVersion()},
                              {"run_id", result.runId},
                              {"complete", run.stoppedBecause.empty()},
                              {"cycles", cycles},
                              {"simulations", result.steps.size()},
                              {"resumed", options.resume},
                              {"wall_seconds", run.wallSeconds},
                              {"peak_memory_MB", memory},
                              {"contact_evaluations", result.earlierContactEvaluations + rig.getContact().getNumEvaluations()},
                              {"wear_law", study.laws.wearLaw ? study.laws.wearLaw->getName() : "archard"},
                              {"density_g_per_cm3", gramsPerCubicCentimetreFromKilogramsPerCubicMetre(study.density)},
                              {"fingerprint", nlohmann::json::parse(fingerprint)}};
    if (!study.laws.wearLaw) {
        summary["wear_factor_mm3_per_Nm"] = wearFactorMm3PerNmFromSi(study.laws.wearFactor);
        summary["wear_factor_sd_mm3_per_Nm"] = wearFactorMm3PerNmFromSi(study.wearFactorSd);
    }
    if (!run.stoppedBecause.empty()) summary["stopped_because"] = run.stoppedBecause;
    summary["resume_changes"] = nlohmann::json::parse(result.resumeChanges);
    if (!result.steps.empty()) {
        const std::vector<DamageMeasures>& final = result.steps.back().measures;
        for (size_t k = 0; k < regionNames.size(); ++k) {
            summary[regionNames[k]] = toJson(final[k], cycles, study.density);
            if (lastSliding.size() == regionNames.size()) {
                summary[regionNames[k]]["cross_shear"] = lastSliding[k].crossShear;
                summary[regionNames[k]]["sliding_distance_per_cycle_mm"] = millimetresFromMetres(lastSliding[k].slidingDistance);
            }
        }
        if (lastSliding.size() == regionNames.size())
            summary["cross_shear_convention"] = getName(getCrossShearConvention(study.laws));
    }
    return summary;
}

// summary.json's measured_kinematics (null without measured kinematics):
// the predicted against the measured at the first and the last simulation,
// read from their frame files (a resumed run has both in its folder).
nlohmann::json compareRunKinematics(const std::string& outDir, const std::vector<StepRecord>& steps) {
    nlohmann::json out;
    if (steps.empty()) return out;
    for (const auto& [key, step] : {std::pair<const char*, const StepRecord*>{"first_simulation", &steps.front()},
                                    {"last_simulation", &steps.back()}}) {
        const std::string file = outDir + "/" + formatSimulationName(step->simulation) + ".csv";
        if (!fs::exists(file)) continue;
        const nlohmann::json c = compareMeasuredKinematics(readWaveformTable(file));
        if (c.is_null()) return nlohmann::json();
        out[key] = {{"simulation", step->simulation}, {"start_cycles", step->startCycles}, {"predicted_minus_measured", c}};
    }
    return out;
}

// The run's closing lines: its cycles, simulations and cost, and the last
// simulation's measures per region.
void printRunSummary(const Study& study, const StudyRunResult& run, const std::vector<std::string>& regionNames,
                     double memory, const nlohmann::json& kinematics, const std::string& outDir, std::ostream& out) {
    const DriverResult& result = run.driver;
    out << "kneewear run: " << study.source << (run.stoppedBecause.empty() ? "" : " (stopped before its total)") << "\n"
        << std::fixed << std::setprecision(3) << result.finalState.cycles / 1e6 << " of " << study.totalCycles / 1e6
        << " Mc in " << result.steps.size() << " simulations; wall " << std::setprecision(1) << run.wallSeconds
        << " s, peak memory " << memory << " MB\n";
    if (!result.steps.empty()) {
        const std::vector<DamageMeasures>& final = result.steps.back().measures;
        out << std::left << std::setw(9) << "region" << std::right << std::setw(17) << "wear_volume_mm3"
            << std::setw(19) << "damage_volume_mm3" << std::setw(17) << "damage_depth_mm" << std::setw(17)
            << "damage_area_mm2" << '\n';
        for (size_t k = 0; k < regionNames.size(); ++k)
            out << std::left << std::setw(9) << regionNames[k] << std::right << std::setprecision(3) << std::setw(17)
                << final[k].wearVolume * 1e9 << std::setw(19) << final[k].damageVolume * 1e9 << std::setw(17)
                << final[k].damageDepth * 1e3 << std::setw(17) << final[k].damageArea * 1e6 << '\n';
    }
    if (kinematics.contains("last_simulation")) {
        out << "predicted minus measured kinematics, RMS over the last simulation's frames:";
        for (const auto& [name, c] : kinematics["last_simulation"]["predicted_minus_measured"].items())
            out << ' ' << name << ' ' << std::setprecision(3) << c["rms"].get<double>();
        out << '\n';
    }
    out << "results in " << outDir << '\n' << std::flush;
}

}  // namespace

StudyRunResult runStudyPipeline(const Study& study, Rig& rig, const std::string& outDir,
                                const StudyRunOptions& options, std::ostream& out) {
    const Clock::time_point start = options.startTime;
    checkOutputFolder(outDir);
    const FolderLock lock(outDir);  // held to the end: one writer per folder
    refuseInputsAmongOutputs(study, outDir);
    prepareOutputFolder(outDir, options);
    CheckpointIdentity resumed;
    if (options.resume) {
        resumed = checkResume(study, outDir);
        if (isFinished(outDir, resumed, study, options.fingerprintedFiles)) {
            out << "kneewear run: " << outDir << " holds run " << resumed.runId << ", complete at "
                << resumed.cycles / 1e6 << " Mc in " << resumed.simulations
                << " simulations; nothing to resume, its results are unchanged\n";
            StudyRunResult done;
            done.alreadyComplete = true;
            return done;
        }
    }

    const DriverSettings settings = makeDriverSettings(study, outDir, options, resumed);

    Progress progress(study);
    bool firstStart = true;
    const auto onStart = [&](int simulation, double startCycles) {
        if (firstStart && options.resume) removeSimulationFilesFrom(outDir, simulation);
        firstStart = false;
        progress.onStart(simulation, startCycles);
    };
    std::vector<CycleSlidingSummary> lastSliding;  // of the last simulation this process ran
    const auto onStep = [&](const StepRecord& step, const SimulationView& view) {
        const std::vector<CrossShear> crossShears = calcCrossShears(view.loading, getCrossShearConvention(study.laws));
        lastSliding = calcCycleSlidingSummaries(view.loading, rig.getContact().getParameters().regions, crossShears);
        const std::string base = outDir + "/" + formatSimulationName(step.simulation);
        writeSimulationFrames(base, rig, view, settings.runId);
        writeInsertVtp(base + "_insert.vtp", rig, view, crossShears);
        progress.onStep(step);
    };
    DamageDriver driver(rig, settings);
    std::string stopped;  // why the run stopped before its total, if it did
    try {
        driver.run(options.resume, onStep, onStart);
    } catch (const SimulationError& e) {
        stopped = e.what();
    }
    StudyRunResult run;
    run.driver = driver.getResult();
    run.stoppedBecause = stopped;
    const DriverResult& result = run.driver;

    std::vector<std::pair<double, std::string>> series;  // only the files there (a resume may lack older ones)
    for (const StepRecord& s : result.steps)
        if (const std::string name = formatSimulationName(s.simulation) + "_insert.vtp"; fs::exists(outDir + "/" + name))
            series.emplace_back((s.startCycles + s.cycles) / 1e6, name);
    writePvd(outDir + "/insert.pvd", series);
    std::vector<std::string> regionNames = rig.getContact().getParameters().regions.names;
    regionNames.push_back("total");
    writeEvolutionCsv(outDir + "/evolution.csv", regionNames, result.steps);

    run.wallSeconds = result.earlierWallSeconds + getSecondsSince(start);
    const double memory = getPeakMemoryMegabytes();
    nlohmann::json summary = makeSummary(study, rig, run, options, settings.fingerprint, regionNames, lastSliding, memory);
    const nlohmann::json kinematics = compareRunKinematics(outDir, result.steps);
    if (!kinematics.is_null()) summary["measured_kinematics"] = kinematics;
    writeTextFile(outDir + "/summary.json", summary.dump(2) + "\n");
    printRunSummary(study, run, regionNames, memory, kinematics, outDir, out);

    if (!options.skipFigures && !result.steps.empty()) {
        progress.onFigures();
        try {
            makeFigures("plot_knee.py", outDir);
        } catch (const std::exception& e) {
            run.figureError = e.what();
        }
    }
    return run;
}

}  // namespace kneewear
