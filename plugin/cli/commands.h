// Subcommands of the kneewear command-line tool.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "io/osim/osim_import.h"
#include "mesh/implant_geometry.h"
#include "run/study_run.h"

namespace kneewear::cli {

/// The rig plug-ins a command may load, as its user said on the command
/// line: the libraries of `--plugin` (always loaded), and whether the
/// study's own `plugins` list may load (`--allow-plugins`; rigs/registry.h
/// loadStudyPlugins).
struct PluginOptions {
    std::vector<std::string> paths;
    bool allowStudyPlugins = false;
};

/// Sphere-indenter contact demo: static equilibrium under a load, printed
/// against the closed form.
int runContactDemo(double loadNewtons, int layerCells, std::ostream& out);

/// Contact-evaluation benchmark, kneewear vs Simbody's ElasticFoundationForce.
int runContactBench(bool json, double secondsPerCase, std::ostream& out);

/// The rigs runCycleBench can time: every rig with an example study.
std::vector<std::string> getCycleBenchRigNames();

/// Per-cycle and per-evaluation cost of a rig's example study (`rig`: one of
/// getCycleBenchRigNames() once `plugins` are loaded), with peak memory: a
/// knee station (it reads [implant] and [waveforms]) for the default
/// geometry at inserts of about 4k, 16k and 64k elements, or for the named
/// implant variants (`variants` not empty); any other rig as its example
/// study is. InputError naming the rig and the ones it can time, or a
/// variant given for a rig that reads no [implant].
int runCycleBench(bool json, double secondsPerCase, const std::vector<std::string>& variants, const std::string& rig,
                  const std::vector<std::string>& plugins, std::ostream& out);

/// `kneewear run`: reads the study, loads its and `plugins`' rig plug-ins,
/// makes the rig and runs the pipeline (run/study_run.h) into `outDir`.
/// A stopped run (failed simulation, worn-through insert) and figures asked
/// for and not made end in std::runtime_error (exit 1) after every output
/// was written.
/// `threads`: per contact evaluation, 0 for one per processor (Study::threads).
/// `overrides`: `--set SECTION.FIELD=VALUE` (readStudy).
int runStudy(const std::string& studyPath, const std::vector<std::string>& overrides, const std::string& outDir,
             const StudyRunOptions& options, int threads, const PluginOptions& plugins, std::ostream& out);

/// `kneewear calibrate wear`: fits a cross-shear wear law's constants to the
/// pin-on-plate tests of a calibration file, prints the fit and writes the
/// law's [wear] section to `outFile`.
int runWearCalibration(const std::string& calibrationPath, const std::string& outFile, std::ostream& out);

/// `kneewear check`: makes the study's rig, solves its static pose and
/// reports it (run/study_check.h) into `outDir`, as text or JSON on `out`.
/// No static pose ends in std::runtime_error (exit 1) after the report.
int runCheck(const std::string& studyPath, const std::vector<std::string>& overrides, const std::string& outDir,
             bool json, bool skipFigure, const PluginOptions& plugins, std::ostream& out);

/// `kneewear import osim`: writes the study of an OpenSim JAM knee model
/// (io/osim/osim_import.h); without options.waveforms, the rig's example
/// study's waveforms.
int runImportOsim(const std::string& modelPath, const std::string& studyPath, OsimImportOptions options,
                  std::ostream& out);

/// `kneewear export worn RUN_DIR`: the insert's articular surface after the
/// run (its checkpoint) with `part` ("damage", "wear", "creep") taken off by
/// vertex or element by element (measure/worn_surface.h), written to
/// `outPath` (.stl, .ply, .obj) in the insert file's frame and unit.
/// `studyPath` (and `overrides`) must be the run's: InputError otherwise.
/// `simulation` > 0: after that simulation (its simulation_NNN_insert.vtp).
int runExportWorn(const std::string& runDir, const std::string& studyPath, const std::vector<std::string>& overrides,
                  const std::string& part, bool byElement, int simulation, const std::string& outPath, std::ostream& out);

/// `kneewear measure` options.
struct MeasureCommand {
    std::string scan;                   ///< the scanned insert (mesh or points)
    std::string study;                  ///< its implant.insert is the reference, placed by insert_frame
    std::vector<std::string> overrides;
    std::string reference;              ///< in place of the study's implant.insert ("": that one)
    std::string scanUnit;               ///< "mm" or "m" ("": the insert file's)
    std::string unwornElements;         ///< a file of element indices known unworn ("": every element may align)
    std::string outDir;
    bool json = false, skipFigures = false;
};

/// `kneewear measure --scan WORN --out DIR`: damage measured from a scan as
/// a run reports it (measure/scan_measure.h). InputError for bad input.
int runMeasure(const MeasureCommand& command, std::ostream& out);

/// `kneewear compare` options.
struct CompareCommand {
    std::string runDir, measuredDir;    ///< a run's folder; a `kneewear measure` folder
    std::string study;                  ///< the study the run used
    std::vector<std::string> overrides;
    std::string gravimetric;            ///< weighings (measure/gravimetric.h), "" for none
    std::string outDir;
    bool json = false, skipFigures = false;
};

/// `kneewear compare RUN_DIR MEASURED_DIR --out DIR`: the prediction against
/// the measurement (measure/damage_comparison.h) and the weighings.
int runCompare(const CompareCommand& command, std::ostream& out);

/// `kneewear verify fe` options.
struct VerifyFeCommand {
    std::string study;
    std::vector<std::string> overrides;
    int frame = -1;            ///< the cycle's frame (-1: its peak axial load, or the frame nearest `time`)
    double time = -1;          ///< s into the cycle (< 0: not given)
    bool atStatic = false;     ///< the static pose instead
    std::string runDir;        ///< a run of the study whose worn insert to verify ("": unworn)
    int simulation = 0;        ///< the insert after this simulation of runDir (0: where the run ended)
    int layers = 6;
    std::string tray = "bonded";  ///< "bonded", "sliding" or "both"
    std::string outDir;
    bool json = false;
    bool skipFigures = false;
};

/// `kneewear verify fe`: the elastic foundation against the FE layer at one
/// frame (fe/fe_verification.h).
int runVerifyFe(const VerifyFeCommand& command, std::ostream& out);

/// `kneewear sweep` options.
struct SweepOptions {
    int jobs = 1;              ///< local: concurrent variants
    bool slurm = false;        ///< submit a Slurm job array instead
    bool dryRun = false;       ///< --slurm: write the files, print sbatch's arguments, submit nothing
    bool retryFailed = false;  ///< run failed variants again (done ones are always skipped)
    bool skipFigures = false;  ///< no figures of results.csv
    bool allowPlugins = false; ///< --allow-plugins: the variants may load their study's plug-ins
    std::vector<std::string> plugins;  ///< --plugin: libraries every variant loads
};

/// `kneewear sweep SWEEP --out DIR`: runs (or submits) the variants still to
/// run; locally, then writes results.csv and figures. Failed variants end in
/// std::runtime_error (exit 1) after everything is written.
int runSweep(const std::string& sweepPath, const std::string& outDir, const SweepOptions& options, std::ostream& out);
/// `kneewear sweep status DIR`.
int runSweepStatus(const std::string& dir, std::ostream& out);
/// `kneewear sweep collect DIR`: results.csv and figures of what has finished.
int runSweepCollect(const std::string& dir, bool skipFigures, std::ostream& out);
/// `kneewear sweep task DIR --submission K --task I`: one Slurm array task
/// (task.sh runs it).
int runSweepTask(const std::string& dir, int submission, int task, std::ostream& out);

/// Loads rig plug-ins (paths or file names, rigs/registry.h findRigPlugin)
/// relative to `folder`.
void loadRigPlugins(const std::vector<std::string>& names, const std::string& folder);

/// A study and the plug-ins it may load: `plugins.paths` (relative to the
/// working directory), then the study's own `plugins` if the user allowed them.
void loadPluginsOf(const Study& study, const PluginOptions& plugins);

/// Lists the registered rigs (after loading `plugins`), one line each, with
/// their example studies.
int runListRigs(const std::vector<std::string>& plugins, std::ostream& out);

/// Writes the parametric implant's meshes, or a named variant's
/// (makeImplantVariant), as binary STL in mm to `outDir` (locked while it
/// writes). Files already there are refused unless `overwrite`.
int runMeshImplant(const std::string& outDir, const std::string& variant, bool overwrite, std::ostream& out);

/// Writes the implant of `spec` as runMeshImplant does, a line per file to `out`.
void writeImplant(const CruciateRetainingImplantSpec& spec, const std::string& outDir, bool overwrite,
                  std::ostream& out);

/// Wall time of single cylinder-on-plate runs (best of `repeats`).
int runCylinderBench(bool json, int repeats, std::ostream& out);

/// Cylinder-on-plate validation sweep; `outDir` (optional) gets CSV and PNG.
int runCylinderValidation(bool json, const std::string& outDir, std::ostream& out);

}  // namespace kneewear::cli
