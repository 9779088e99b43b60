// `kneewear run`: a full damage prediction of a study, with checkpoints,
// progress, per-simulation result files, summary and figures.
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/commands.h"
#include "common/input_error.h"
#include "driver/damage_driver.h"
#include "io/result_files.h"
#include "registry.h"

namespace kneewear::cli {
namespace {

double getPeakMemoryMegabytes() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_maxrss / 1024.0;  // Linux reports kB
}

// Fails before any long work if DIR cannot hold results.
void checkOutputFolder(const std::string& dir) {
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::create_directories(dir, ec);
    const std::string probe = dir + "/.kneewear_write_test";
    std::ofstream out(probe);
    out << "ok";
    out.flush();
    if (ec || !out)
        throw InputError(
            dir, "output folder cannot be created or written" + (ec ? ": " + ec.message() : std::string()),
            "Choose a writable --out folder");
    out.close();
    fs::remove(probe, ec);
}

nlohmann::json toJson(const DamageMeasures& m) {
    return {{"wear_volume_mm3", m.wearVolume * 1e9}, {"damage_volume_mm3", m.damageVolume * 1e9},
            {"wear_depth_mm", m.wearDepth * 1e3},    {"damage_depth_mm", m.damageDepth * 1e3},
            {"wear_area_mm2", m.wearArea * 1e6},     {"damage_area_mm2", m.damageArea * 1e6}};
}

// The rig's frame outputs, then the contact force, area and peak pressure
// per region and in total, at each of one simulation's frames.
void writeSimulationFrames(const std::string& base, const Rig& rig, const SimulationView& view) {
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
    writeStoAndCsv(base, "kneewear simulation frames", cols);
}

}  // namespace

int runStudy(const std::string& studyPath, const std::string& outDir, bool resume, int threads,
             std::ostream& out) {
    const auto start = std::chrono::steady_clock::now();
    Study study = readStudy(studyPath);
    study.threads = threads;
    checkOutputFolder(outDir);
    std::vector<std::string> warnings;
    const std::unique_ptr<Rig> owner = makeRig(study, &warnings);
    Rig& rig = *owner;
    for (const std::string& w : warnings) std::cerr << "kneewear: warning: " << w << '\n';

    DriverSettings settings;
    settings.laws = study.laws;
    settings.evolution = study.evolution;
    settings.totalCycles = study.totalCycles;
    settings.framesPerCycle = study.framesPerCycle;
    settings.detectionThreshold = study.detectionThreshold;
    settings.checkpointPath = outDir + "/checkpoint.json";
    settings.fingerprint = describeStudy(study);

    const SurfaceMesh& insert = rig.getContact().getLayerSurface();
    const bool tty = isatty(fileno(stderr));
    std::vector<std::pair<double, std::string>> series;
    std::vector<double> thicknessMm = rig.getContact().getParameters().thickness;
    for (double& h : thicknessMm) h *= 1e3;
    auto onStep = [&](const StepRecord& step, const SimulationView& view) {
        char name[32];
        std::snprintf(name, sizeof name, "simulation_%03d", step.simulation);
        writeSimulationFrames(outDir + "/" + name, rig, view);
        std::vector<double> peak(insert.getNumElements(), 0.0);
        for (const ContactReport& r : view.reports)
            for (const ElementContact& c : r.proximity)
                peak[c.element] = std::max(peak[c.element], c.pressure * 1e-6);
        const DamageState& d = rig.updDamageField().getState();
        std::vector<double> wear(d.wearDepth), creep(d.creepDepth), damage(insert.getNumElements());
        for (int e = 0; e < insert.getNumElements(); ++e) {
            damage[e] = d.getDamageDepth(e) * 1e3;
            wear[e] *= 1e3;
            creep[e] *= 1e3;
        }
        writeVtp(outDir + "/" + name + "_insert.vtp", insert,
                 {{"wear_depth_mm", wear},
                  {"creep_depth_mm", creep},
                  {"damage_depth_mm", damage},
                  {"peak_pressure_MPa", peak},
                  {"thickness_mm", thicknessMm}});
        const double done = step.startCycles + step.cycles;
        const double elapsed =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const double eta = done > 0 ? elapsed * (study.totalCycles - done) / done : 0;
        std::ostringstream line;
        line << std::fixed << std::setprecision(3) << done / 1e6 << " / " << study.totalCycles / 1e6
             << " Mc, simulation " << step.simulation << ", damage depth "
             << step.measures.back().damageDepth * 1e3 << " mm, ETA " << std::setprecision(0) << eta << " s";
        if (tty) {
            const int width = 30, filled = static_cast<int>(width * done / study.totalCycles);
            std::cerr << "\r[" << std::string(filled, '#') << std::string(width - filled, ' ') << "] "
                      << line.str() << "   " << std::flush;
        } else {
            std::cerr << "kneewear: " << line.str() << '\n';
        }
    };
    DamageDriver driver(rig, settings);
    const DriverResult result = driver.run(resume, onStep);
    if (tty) std::cerr << '\n';

    for (const StepRecord& s : result.steps) {
        char name[48];
        std::snprintf(name, sizeof name, "simulation_%03d_insert.vtp", s.simulation);
        series.emplace_back((s.startCycles + s.cycles) / 1e6, name);
    }
    writePvd(outDir + "/insert.pvd", series);

    const std::vector<std::string>& names = rig.getContact().getParameters().regions.names;
    std::vector<std::string> regionNames = names;
    regionNames.push_back("total");
    {
        std::ostringstream evolution;
        evolution << "simulation,start_cycles,cycles,end_cycles";
        for (const std::string& r : regionNames)
            for (const char* m : {"wear_volume_mm3", "damage_volume_mm3", "wear_depth_mm", "damage_depth_mm",
                                  "wear_area_mm2", "damage_area_mm2"})
                evolution << ',' << r << '_' << m;
        evolution << '\n' << std::setprecision(10);
        for (const StepRecord& s : result.steps) {
            evolution << s.simulation << ',' << s.startCycles << ',' << s.cycles << ','
                      << s.startCycles + s.cycles;
            for (const DamageMeasures& m : s.measures)
                evolution << ',' << m.wearVolume * 1e9 << ',' << m.damageVolume * 1e9 << ','
                          << m.wearDepth * 1e3 << ',' << m.damageDepth * 1e3 << ',' << m.wearArea * 1e6 << ','
                          << m.damageArea * 1e6;
            evolution << '\n';
        }
        writeTextFile(outDir + "/evolution.csv", evolution.str());
    }

    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double memory = getPeakMemoryMegabytes();
    nlohmann::json summary = {{"cycles", result.finalState.cycles},
                              {"simulations", result.steps.size()},
                              {"wall_seconds", wall},
                              {"peak_memory_MB", memory},
                              {"wear_factor_mm3_per_Nm", wearFactorMm3PerNmFromSi(study.laws.wearFactor)},
                              {"wear_factor_sd_mm3_per_Nm", wearFactorMm3PerNmFromSi(study.wearFactorSd)},
                              {"study", nlohmann::json::parse(describeStudy(study))}};
    const std::vector<DamageMeasures>& final = result.steps.back().measures;
    for (size_t k = 0; k < regionNames.size(); ++k) summary[regionNames[k]] = toJson(final[k]);
    writeTextFile(outDir + "/summary.json", summary.dump(2) + "\n");

    out << "kneewear run: " << (study.source.empty() ? "(defaults)" : study.source) << "\n"
        << std::fixed << std::setprecision(3) << result.finalState.cycles / 1e6 << " Mc in "
        << result.steps.size() << " simulations; wall " << std::setprecision(1) << wall << " s, peak memory "
        << memory << " MB\n"
        << std::left << std::setw(9) << "region" << std::right << std::setw(17) << "wear_volume_mm3"
        << std::setw(19) << "damage_volume_mm3" << std::setw(17) << "damage_depth_mm" << std::setw(17)
        << "damage_area_mm2" << '\n';
    for (size_t k = 0; k < regionNames.size(); ++k)
        out << std::left << std::setw(9) << regionNames[k] << std::right << std::setprecision(3)
            << std::setw(17) << final[k].wearVolume * 1e9 << std::setw(19) << final[k].damageVolume * 1e9
            << std::setw(17) << final[k].damageDepth * 1e3 << std::setw(17) << final[k].damageArea * 1e6
            << '\n';
    out << "results in " << outDir << '\n';
    const std::string cmd = "/usr/bin/python3 '" KNEEWEAR_SCRIPTS_DIR "/plot_knee.py' '" + outDir + "'";
    if (std::system(cmd.c_str()) != 0)
        std::cerr << "kneewear: warning: plotting failed (needs /usr/bin/python3 with matplotlib)\n";
    return 0;
}

}  // namespace kneewear::cli
