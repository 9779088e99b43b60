// Subcommands of the kneewear command-line tool.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace kneewear::cli {

/// Sphere-indenter contact demo: static equilibrium under a load, printed
/// against the closed form.
int runContactDemo(double loadNewtons, int layerCells, std::ostream& out);

/// Contact-evaluation benchmark, kneewear vs Simbody's ElasticFoundationForce.
int runContactBench(bool json, double secondsPerCase, std::ostream& out);

/// Per-cycle and per-evaluation cost of the AMTI station for inserts of
/// about 4k, 16k and 64k elements, with peak memory.
int runCycleBench(bool json, double secondsPerCase, std::ostream& out);

/// Options of `kneewear run`.
struct RunOptions {
    bool resume = false;       ///< continue from the folder's checkpoint
    bool overwrite = false;    ///< remove an earlier run's result files first
    bool skipFigures = false;  ///< write no PNG figures
    int threads = 0;           ///< per contact evaluation, 0 for one per processor (Study::threads)
    std::vector<std::string> plugins;  ///< rig plug-ins to load besides the study's (--plugin)
};

/// Full damage prediction of a study into `outDir`. A stopped run (failed
/// simulation, worn-through insert) still writes what it finished
/// (summary.json with "complete": false, evolution.csv, figures) and
/// returns 1; figures asked for and not made also return 1.
int runStudy(const std::string& studyPath, const std::string& outDir, const RunOptions& options,
             std::ostream& out);

/// Runs /usr/bin/python3 on scripts/`script` (in getDataDirectory()) with
/// `outDir` as its argument, without a shell. Throws std::runtime_error with
/// the script's exit status and the end of its output if it fails.
void makeFigures(const std::string& script, const std::string& outDir);

/// Loads rig plug-ins (paths or file names, rigs/registry.h findRigPlugin)
/// relative to `folder`.
void loadRigPlugins(const std::vector<std::string>& names, const std::string& folder);

/// Lists the registered rigs (after loading `plugins`), one line each, with
/// their example studies.
int runListRigs(const std::vector<std::string>& plugins, std::ostream& out);

/// Writes the default parametric implant's meshes (binary STL, mm) to `outDir`.
int runMeshImplant(const std::string& outDir, std::ostream& out);

/// Wall time of single cylinder-on-plate runs (best of `repeats`).
int runCylinderBench(bool json, int repeats, std::ostream& out);

/// Cylinder-on-plate validation sweep; `outDir` (optional) gets CSV and PNG.
int runCylinderValidation(bool json, const std::string& outDir, std::ostream& out);

}  // namespace kneewear::cli
