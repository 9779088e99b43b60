// kneewear command-line tool.
//
// Exit codes: 0 success; 1 the run failed (a simulation could not be
// completed, the insert wore through, figures asked for were not made);
// 2 bad input or usage (files, fields, values, options). Nothing else.
#include <CLI/CLI.hpp>
#include <cmath>
#include <exception>
#include <iostream>
#include <set>
#include <sstream>

#include "cli/commands.h"
#include "mesh/implant_geometry.h"
#include "common/input_error.h"
#include "common/installation.h"

namespace {

constexpr int kExitFailure = 1, kExitBadInput = 2;

constexpr const char* kAllowPluginsHelp =
    "Let the study's `plugins` (or --set's, or a sweep's) load: a plug-in is arbitrary code that runs with your "
    "rights, so a study you were sent cannot load one without this";

// A number > 0 and at most `max`, with a message in the option's terms
// (CLI11's PositiveNumber prints DBL_MAX with all its digits).
CLI::Validator positiveUpTo(double max) {
    return CLI::Validator(
        [max](std::string& text) -> std::string {
            double x = 0;
            std::istringstream in(text);
            if (!(in >> x) || !in.eof()) return "'" + text + "' is not a number";
            std::ostringstream limit;
            limit << max;
            if (!(x > 0 && x <= max)) return "must be > 0 and <= " + limit.str() + ", not " + text;
            return "";
        },
        "> 0");
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"kneewear: wear and creep prediction for knee-implant inserts"};
    app.option_defaults()->always_capture_default();
    app.require_subcommand(1);
    app.set_version_flag("--version", std::string("kneewear ") + kneewear::getVersion() + "\ndata directory " +
                                          kneewear::getDataDirectory());
    app.footer("Exit codes: 0 success; 1 the run failed (simulation failure, insert worn through, figures not "
               "made); 2 bad input or usage.");

    CLI::App* run = app.add_subcommand("run", "Predicts wear and creep of a study (default: the AMTI default case)");
    std::string study = kneewear::getDataDirectory() + "/rigs/amti/default.toml", runOut = "kneewear-out";
    kneewear::StudyRunOptions runOptions;
    int runThreads = 0;
    kneewear::cli::PluginOptions runPlugins;
    std::vector<std::string> runOverrides;
    run->add_option("study", study, "Study file (.toml or .json)");
    run->add_option("--set", runOverrides,
                    "SECTION.FIELD=VALUE: a study field as if the file said so (a TOML value, or a string); repeatable")
        ->allow_extra_args(false);
    run->add_option("--out", runOut, "Output folder (created)");
    run->add_flag("--resume", runOptions.resume, "Continue from the folder's checkpoint");
    run->add_flag("--resume-other-version", runOptions.allowOtherVersion,
                  "With --resume: continue a checkpoint another kneewear version wrote (recorded in resume_changes)");
    run->add_flag("--overwrite", runOptions.overwrite,
                  "Remove an earlier run's result files from the folder first (without it such a folder is refused)");
    run->add_flag("--no-figures", runOptions.skipFigures, "Write no PNG figures (scripts/plot_knee.py can make them later)");
    run->add_option("--plugin", runPlugins.paths,
                    "Rig plug-in to load (a shared library; a bare name is searched on KNEEWEAR_PLUGIN_PATH); repeatable");
    run->add_flag("--allow-plugins", runPlugins.allowStudyPlugins, kAllowPluginsHelp);
    run->add_option("--threads", runThreads,
                    "Threads per contact evaluation (0: one per processor); results do not depend on it")
        ->check(CLI::Range(0, 256));
    run->callback([&] {
        if (runOptions.resume && runOptions.overwrite)
            throw CLI::ValidationError("--resume and --overwrite", "cannot be combined: resume continues the folder's run");
        if (runOptions.allowOtherVersion && !runOptions.resume)
            throw CLI::ValidationError("--resume-other-version", "goes with --resume");
    });

    CLI::App* check = app.add_subcommand(
        "check", "Loads and places a study's implant, solves its static pose and reports it, in seconds (no cycles)");
    std::string checkStudy = kneewear::getDataDirectory() + "/rigs/amti/default.toml", checkOut = "kneewear-check";
    bool checkJson = false, checkNoFigure = false;
    kneewear::cli::PluginOptions checkPlugins;
    std::vector<std::string> checkOverrides;
    check->add_option("study", checkStudy, "Study file (.toml or .json)");
    check->add_option("--set", checkOverrides, "SECTION.FIELD=VALUE, as for run; repeatable")->allow_extra_args(false);
    check->add_option("--out", checkOut, "Folder for check.json, the element files and check.png (created)");
    check->add_flag("--json", checkJson, "Print the report as JSON");
    check->add_flag("--no-figures", checkNoFigure, "Draw no check.png");
    check->add_option("--plugin", checkPlugins.paths, "Rig plug-in to load first; repeatable");
    check->add_flag("--allow-plugins", checkPlugins.allowStudyPlugins, kAllowPluginsHelp);

    CLI::App* import = app.add_subcommand("import", "Writes a study from another tool's model");
    import->require_subcommand(1);
    CLI::App* importOsim = import->add_subcommand(
        "osim", "An OpenSim 4 knee model with OpenSim JAM contact meshes (Smith2018ContactMesh) and its knee joint");
    std::string osimModel, osimStudy;
    kneewear::OsimImportOptions osimOptions;
    importOsim->add_option("model", osimModel, "The .osim model")->required();
    importOsim->add_option("--out", osimStudy, "The study to write (.toml)")->required();
    importOsim->add_option("--contact", osimOptions.contactForce,
                           "The Smith2018ArticularContactForce to import (needed when the model has several)");
    importOsim->add_option("--side", osimOptions.side, "left or right (default: from the joint name's _l or _r)")
        ->check(CLI::IsMember({"left", "right"}));
    importOsim->add_option("--rig", osimOptions.rig, "The study's rig (default amti)");
    importOsim->add_option("--waveforms", osimOptions.waveforms, "Waveform file (default: the rig's example waveforms)");

    CLI::App* rigs = app.add_subcommand("rigs", "Lists the simulator machines a study can name (its `rig` field)");
    std::vector<std::string> rigPlugins;
    rigs->add_option("--plugin", rigPlugins, "Rig plug-in to load first; repeatable");

    CLI::App* mesh = app.add_subcommand("mesh", "Writes generated meshes");
    mesh->require_subcommand(1);
    CLI::App* meshImplant = mesh->add_subcommand("implant", "The parametric cruciate-retaining implant, or a named variant");
    std::string meshOut, meshVariant = "default";
    meshImplant->add_option("--out", meshOut, "Folder for the STL files (created)")->required();
    bool meshOverwrite = false;
    meshImplant->add_flag("--overwrite", meshOverwrite, "Replace the STL files of an earlier export in the folder");
    meshImplant
        ->add_option("--variant", meshVariant,
                     "default, flat-on-flat, low-conformity, j-curve, asymmetric, coarse or fine "
                     "(plugin/mesh/implant_geometry.h)")
        ->capture_default_str()
        ->check(CLI::IsMember(kneewear::getImplantVariantNames()));

    CLI::App* demo = app.add_subcommand("demo", "Runs a demonstration");
    CLI::App* demoContact = demo->add_subcommand(
        "contact", "Sphere pressed into a UHMWPE layer: equilibrium vs closed form");
    demo->require_subcommand(1);
    double load = 1000;
    int cells = 120;
    demoContact->add_option("--load", load, "Axial load (N)")->check(positiveUpTo(1e5));
    demoContact->add_option("--cells", cells, "Layer cells per side (2 triangles each)")
        ->check(CLI::Range(4, 2000));

    CLI::App* bench = app.add_subcommand("bench", "Runs a benchmark");
    bench->require_subcommand(1);
    CLI::App* benchContact = bench->add_subcommand(
        "contact", "One contact evaluation, kneewear vs Simbody's elastic foundation");
    bool json = false;
    double seconds = 0.5;
    benchContact->add_flag("--json", json, "Print one JSON object per size");
    benchContact->add_option("--seconds", seconds, "Timing budget per case (s)")->check(positiveUpTo(3600));

    CLI::App* benchCylinder = bench->add_subcommand(
        "cylinder", "Wall time of one 5 Mc cylinder-on-plate run (0.5 % variable, 0.25 Mc fixed)");
    int repeats = 3;
    benchCylinder->add_flag("--json", json, "Print one JSON object per run");
    benchCylinder->add_option("--repeats", repeats, "Runs per case; the best is reported")
        ->check(CLI::Range(1, 100));

    CLI::App* benchCycle = bench->add_subcommand(
        "cycle", "One simulated cycle and one contact evaluation of a knee station, inserts of 4k/16k/64k elements");
    benchCycle->add_flag("--json", json, "Print one JSON object per size");
    benchCycle->add_option("--seconds", seconds, "Timing budget per evaluation case (s)")->check(positiveUpTo(3600));
    std::vector<std::string> benchVariants;
    benchCycle
        ->add_option("--variant", benchVariants,
                     "Named implant variants at their own mesh sizes instead of the default geometry's three sizes "
                     "(repeatable; kneewear mesh implant --help)")
        ->check(CLI::IsMember(kneewear::getImplantVariantNames()));
    std::string benchRig = "amti";
    benchCycle->add_option("--rig", benchRig, "The knee station whose example study is timed")
        ->check(CLI::IsMember(kneewear::cli::getCycleBenchRigNames()));

    CLI::App* validate = app.add_subcommand("validate", "Runs a validation against a closed form");
    validate->require_subcommand(1);
    CLI::App* validateCylinder = validate->add_subcommand(
        "cylinder", "Cylinder-on-plate wear: 12 evolution criteria against A1-A6 (method.md 6); exit 1 if any "
                    "misses its bound");
    bool validateJson = false;
    std::string outDir;
    validateCylinder->add_flag("--json", validateJson, "Print the table as JSON");
    validateCylinder->add_option("--out", outDir, "Folder for CSV files and PNG plots (none if not given)");

    CLI::App* calibrate = app.add_subcommand("calibrate", "Fits a law's constants to measurements");
    calibrate->require_subcommand(1);
    CLI::App* calibrateWear = calibrate->add_subcommand(
        "wear", "Fits a cross-shear wear law to pin-on-plate volume losses; writes its [wear] section");
    std::string calibrationFile, calibrationOut = "calibrated_wear.toml";
    calibrateWear->add_option("calibration", calibrationFile, "Calibration file (rigs/pin_on_plate/calibration_example.toml)")
        ->required();
    calibrateWear->add_option("--out", calibrationOut, "The [wear] section to write (TOML)");

    CLI::App* sweep = app.add_subcommand(
        "sweep", "Runs a sweep's variants (kneewear sweep SWEEP.toml --out DIR [--jobs N | --slurm [--dry-run]])");
    std::string sweepFile, sweepOut, sweepDir;
    kneewear::cli::SweepOptions sweepOptions;
    int sweepSubmission = 0, sweepTask = 0;
    sweep->add_option("sweep", sweepFile, "Sweep file (.toml or .json; rigs/amti/sweeps/)");
    sweep->add_option("--out", sweepOut, "Sweep folder (created; a rerun skips finished variants)");
    sweep->add_option("--jobs", sweepOptions.jobs, "Variants at once on this machine")->check(CLI::Range(1, 1024));
    sweep->add_flag("--slurm", sweepOptions.slurm, "Submit a Slurm job array (sbatch) instead of running here");
    sweep->add_flag("--dry-run", sweepOptions.dryRun, "With --slurm: write the batch files, submit nothing");
    sweep->add_flag("--retry-failed", sweepOptions.retryFailed, "Run failed variants again");
    sweep->add_flag("--no-figures", sweepOptions.skipFigures, "No figures of results.csv");
    sweep->add_flag("--allow-plugins", sweepOptions.allowPlugins, kAllowPluginsHelp);
    sweep->add_option("--plugin", sweepOptions.plugins, "Rig plug-in every variant loads (as run --plugin); repeatable");
    CLI::App* sweepStatus = sweep->add_subcommand("status", "Counts a sweep folder's variants by state");
    sweepStatus->add_option("dir", sweepDir, "Sweep folder")->required();
    CLI::App* sweepCollect = sweep->add_subcommand("collect", "Writes results.csv and figures of a sweep folder");
    sweepCollect->add_option("dir", sweepDir, "Sweep folder")->required();
    sweepCollect->add_flag("--no-figures", sweepOptions.skipFigures, "No figures");
    CLI::App* sweepTaskCommand = sweep->add_subcommand("task", "One Slurm array task (run by slurm/task.sh)");
    sweepTaskCommand->add_option("dir", sweepDir, "Sweep folder")->required();
    sweepTaskCommand->add_option("--submission", sweepSubmission, "Submission number")->required();
    sweepTaskCommand->add_option("--task", sweepTask, "Array task index")->required();
    sweep->callback([&] {
        if (!sweep->get_subcommands().empty()) return;
        if (sweepFile.empty() || sweepOut.empty())
            throw CLI::ValidationError("kneewear sweep", "needs a sweep file and --out DIR (or status/collect DIR)");
        if (sweepOptions.dryRun && !sweepOptions.slurm)
            throw CLI::ValidationError("--dry-run", "goes with --slurm");
        if (sweepOptions.slurm && sweep->count("--jobs"))
            throw CLI::ValidationError("--jobs and --slurm", "cannot be combined: Slurm places the variants");
    });

    // An unknown command is named as such (CLI11 alone says "A subcommand is required").
    if (argc > 1 && argv[1][0] != '-') {
        std::string known;
        bool found = false;
        for (const CLI::App* sub : app.get_subcommands({})) {
            found = found || sub->get_name() == argv[1];
            known += (known.empty() ? "" : ", ") + sub->get_name();
        }
        if (!found) {
            std::cerr << "kneewear: error: unknown command '" << argv[1] << "'; commands: " << known
                      << " (kneewear --help)\n";
            return kExitBadInput;
        }
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
        std::cerr << "kneewear: error: " << e.what() << " (kneewear --help)\n";
        return kExitBadInput;
    }
    try {
        if (run->parsed()) return kneewear::cli::runStudy(study, runOverrides, runOut, runOptions, runThreads, runPlugins, std::cout);
        if (check->parsed())
            return kneewear::cli::runCheck(checkStudy, checkOverrides, checkOut, checkJson, checkNoFigure, checkPlugins, std::cout);
        if (importOsim->parsed()) return kneewear::cli::runImportOsim(osimModel, osimStudy, osimOptions, std::cout);
        if (rigs->parsed()) return kneewear::cli::runListRigs(rigPlugins, std::cout);
        if (meshImplant->parsed()) return kneewear::cli::runMeshImplant(meshOut, meshVariant, meshOverwrite, std::cout);
        if (demoContact->parsed()) return kneewear::cli::runContactDemo(load, cells, std::cout);
        if (benchContact->parsed()) return kneewear::cli::runContactBench(json, seconds, std::cout);
        if (benchCycle->parsed()) return kneewear::cli::runCycleBench(json, seconds, benchVariants, benchRig, std::cout);
        if (benchCylinder->parsed()) return kneewear::cli::runCylinderBench(json, repeats, std::cout);
        if (sweepStatus->parsed()) return kneewear::cli::runSweepStatus(sweepDir, std::cout);
        if (sweepCollect->parsed()) return kneewear::cli::runSweepCollect(sweepDir, sweepOptions.skipFigures, std::cout);
        if (sweepTaskCommand->parsed())
            return kneewear::cli::runSweepTask(sweepDir, sweepSubmission, sweepTask, std::cout);
        if (sweep->parsed()) return kneewear::cli::runSweep(sweepFile, sweepOut, sweepOptions, std::cout);
        if (validateCylinder->parsed())
            return kneewear::cli::runCylinderValidation(validateJson, outDir, std::cout);
        if (calibrateWear->parsed()) return kneewear::cli::runWearCalibration(calibrationFile, calibrationOut, std::cout);
    } catch (const kneewear::InputError& e) {
        std::cerr << "kneewear: error: " << e.what() << '\n';
        return kExitBadInput;
    } catch (const std::exception& e) {
        std::cerr << "kneewear: error: " << e.what() << '\n';
        return kExitFailure;
    }
    return 0;
}
