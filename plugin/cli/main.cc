// kneewear command-line tool.
//
// Exit codes: 0 success; 1 the run failed (a simulation could not be
// completed, the insert wore through, figures asked for were not made);
// 2 bad input or usage (files, fields, values, options). Nothing else.
#include <CLI/CLI.hpp>
#include <cmath>
#include <exception>
#include <functional>
#include <iostream>
#include <memory>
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


// What the parsed command runs (set by its subcommand's callback).
using Action = std::function<int()>;

// Each add*Command adds one command (and its subcommands) to `app`; its
// callback sets `action` once its options are parsed and checked.

void addRunCommand(CLI::App& app, Action& action) {
    CLI::App* run = app.add_subcommand("run", "Predicts wear and creep of a study (default: the AMTI default case)");
    struct Options {
        std::string study = kneewear::getDataDirectory() + "/rigs/amti/default.toml", out = "kneewear-out";
        kneewear::StudyRunOptions run;
        int threads = 0;
        kneewear::cli::PluginOptions plugins;
        std::vector<std::string> overrides;
    };
    auto o = std::make_shared<Options>();
    run->add_option("study", o->study, "Study file (.toml or .json)");
    run->add_option("--set", o->overrides,
                    "SECTION.FIELD=VALUE: a study field as if the file said so (a TOML value, or a string); repeatable")
        ->allow_extra_args(false);
    run->add_option("--out", o->out, "Output folder (created)");
    run->add_flag("--resume", o->run.resume, "Continue from the folder's checkpoint");
    run->add_flag("--resume-other-version", o->run.allowOtherVersion,
                  "With --resume: continue a checkpoint another kneewear version wrote (recorded in resume_changes)");
    run->add_flag("--overwrite", o->run.overwrite,
                  "Remove an earlier run's result files from the folder first (without it such a folder is refused)");
    run->add_flag("--no-figures", o->run.skipFigures, "Write no PNG figures (scripts/plot_knee.py can make them later)");
    run->add_option("--plugin", o->plugins.paths,
                    "Rig plug-in to load (a shared library; a bare name is searched on KNEEWEAR_PLUGIN_PATH); repeatable");
    run->add_flag("--allow-plugins", o->plugins.allowStudyPlugins, kAllowPluginsHelp);
    run->add_option("--threads", o->threads,
                    "Threads per contact evaluation (0: one per processor); results do not depend on it")
        ->check(CLI::Range(0, 256));
    run->callback([o, &action] {
        if (o->run.resume && o->run.overwrite)
            throw CLI::ValidationError("--resume and --overwrite", "cannot be combined: resume continues the folder's run");
        if (o->run.allowOtherVersion && !o->run.resume)
            throw CLI::ValidationError("--resume-other-version", "goes with --resume");
        action = [o] {
            return kneewear::cli::runStudy(o->study, o->overrides, o->out, o->run, o->threads, o->plugins, std::cout);
        };
    });
}

void addCheckCommand(CLI::App& app, Action& action) {
    CLI::App* check = app.add_subcommand(
        "check", "Loads and places a study's implant, solves its static pose and reports it, in seconds (no cycles)");
    struct Options {
        std::string study = kneewear::getDataDirectory() + "/rigs/amti/default.toml", out = "kneewear-check";
        bool json = false, noFigure = false;
        kneewear::cli::PluginOptions plugins;
        std::vector<std::string> overrides;
    };
    auto o = std::make_shared<Options>();
    check->add_option("study", o->study, "Study file (.toml or .json)");
    check->add_option("--set", o->overrides, "SECTION.FIELD=VALUE, as for run; repeatable")->allow_extra_args(false);
    check->add_option("--out", o->out, "Folder for check.json, the element files and check.png (created)");
    check->add_flag("--json", o->json, "Print the report as JSON");
    check->add_flag("--no-figures", o->noFigure, "Draw no check.png");
    check->add_option("--plugin", o->plugins.paths, "Rig plug-in to load first; repeatable");
    check->add_flag("--allow-plugins", o->plugins.allowStudyPlugins, kAllowPluginsHelp);
    check->callback([o, &action] {
        action = [o] {
            return kneewear::cli::runCheck(o->study, o->overrides, o->out, o->json, o->noFigure, o->plugins, std::cout);
        };
    });
}

void addImportCommand(CLI::App& app, Action& action) {
    CLI::App* import = app.add_subcommand("import", "Writes a study from another tool's model");
    import->require_subcommand(1);
    CLI::App* osim = import->add_subcommand(
        "osim", "An OpenSim 4 knee model with OpenSim JAM contact meshes (Smith2018ContactMesh) and its knee joint");
    struct Options {
        std::string model, study;
        kneewear::OsimImportOptions import;
    };
    auto o = std::make_shared<Options>();
    osim->add_option("model", o->model, "The .osim model")->required();
    osim->add_option("--out", o->study, "The study to write (.toml)")->required();
    osim->add_option("--contact", o->import.contactForce,
                     "The Smith2018ArticularContactForce to import (needed when the model has several)");
    osim->add_option("--side", o->import.side, "left or right (default: from the joint name's _l or _r)")
        ->check(CLI::IsMember({"left", "right"}));
    osim->add_option("--rig", o->import.rig, "The study's rig (default amti)");
    osim->add_option("--waveforms", o->import.waveforms, "Waveform file (default: the rig's example waveforms)");
    osim->callback([o, &action] {
        action = [o] { return kneewear::cli::runImportOsim(o->model, o->study, o->import, std::cout); };
    });
}

void addExportCommand(CLI::App& app, Action& action) {
    CLI::App* exportCommand = app.add_subcommand("export", "Writes what a run predicts in another tool's format");
    exportCommand->require_subcommand(1);
    CLI::App* worn = exportCommand->add_subcommand(
        "worn", "The insert's articular surface after a run, in the insert file's frame and unit (.stl, .ply, .obj)");
    struct Options {
        std::string runDir, study = kneewear::getDataDirectory() + "/rigs/amti/default.toml", out, part = "damage";
        std::vector<std::string> overrides;
        bool byElement = false;
        int simulation = 0;
    };
    auto o = std::make_shared<Options>();
    worn->add_option("run", o->runDir, "The run's folder (its checkpoint.json)")->required();
    worn->add_option("--simulation", o->simulation, "After simulation N (its .vtp; default: the end of the run)")
        ->check(CLI::PositiveNumber);
    worn->add_option("--study", o->study, "The study the run used (default: the AMTI default study)");
    worn->add_option("--set", o->overrides, "SECTION.FIELD=VALUE, as the run had them; repeatable")->allow_extra_args(false);
    worn->add_option("--out", o->out, "The surface to write (.stl, .ply or .obj)")->required();
    worn->add_option("--part", o->part, "What is taken off: damage (wear + creep), wear or creep")
        ->check(CLI::IsMember({"damage", "wear", "creep"}));
    worn->add_flag("--by-element", o->byElement,
                   "Each element on its own vertices at its own depth (exact depths, a torn surface) instead of the "
                   "area-weighted depth at each vertex");
    worn->callback([o, &action] {
        action = [o] {
            return kneewear::cli::runExportWorn(o->runDir, o->study, o->overrides, o->part, o->byElement, o->simulation,
                                                o->out, std::cout);
        };
    });
}

void addMeasureCommand(CLI::App& app, Action& action) {
    CLI::App* measure = app.add_subcommand(
        "measure", "Damage measured from a scanned insert (mesh or points) as a run reports it: registered on its "
                   "unworn regions, depth per element, per condyle");
    auto c = std::make_shared<kneewear::cli::MeasureCommand>();
    c->study = kneewear::getDataDirectory() + "/rigs/amti/default.toml";
    measure->add_option("--scan", c->scan, "The worn insert's scan: .stl, .obj, .ply (mesh or points), .xyz, .txt, .csv")
        ->required();
    measure->add_option("--study", c->study, "Its implant.insert is the unworn reference, in its frame and side");
    measure->add_option("--set", c->overrides, "SECTION.FIELD=VALUE, as for run; repeatable")->allow_extra_args(false);
    measure->add_option("--reference", c->reference, "The unworn insert surface in place of the study's implant.insert");
    measure->add_option("--scan-unit", c->scanUnit, "The scan's unit (default: the insert file's)")
        ->check(CLI::IsMember({"mm", "m"}));
    measure->add_option("--unworn-elements", c->unwornElements,
                        "A file of reference element indices (0-based, one per line) known to be unworn: only they "
                        "align the scan");
    measure->add_option("--out", c->outDir, "Folder for measure.json, measured.vtp and measured_map.png")->required();
    measure->add_flag("--json", c->json, "Print measure.json");
    measure->add_flag("--no-figures", c->skipFigures, "Draw no measured_map.png");
    measure->callback([c, &action] { action = [c] { return kneewear::cli::runMeasure(*c, std::cout); }; });
}

void addCompareCommand(CLI::App& app, Action& action) {
    CLI::App* compare = app.add_subcommand(
        "compare", "A run's prediction against a measured insert (kneewear measure) and its weighings: per condyle "
                   "depth, area, errors, maxima, deviation; wear volume");
    auto c = std::make_shared<kneewear::cli::CompareCommand>();
    c->study = kneewear::getDataDirectory() + "/rigs/amti/default.toml";
    compare->add_option("run", c->runDir, "The run's folder")->required();
    compare->add_option("measured", c->measuredDir, "The folder kneewear measure wrote")->required();
    compare->add_option("--study", c->study, "The study the run used (default: the AMTI default study)");
    compare->add_option("--set", c->overrides, "SECTION.FIELD=VALUE, as the run had them; repeatable")->allow_extra_args(false);
    compare->add_option("--gravimetric", c->gravimetric,
                        "CSV of weighings: cycles_Mc and mass_loss_mg or volume_loss_mm3, optional insert and "
                        "soak_correction_mg");
    compare->add_option("--out", c->outDir, "Folder for compare.json, compare.vtp and the figures")->required();
    compare->add_flag("--json", c->json, "Print compare.json");
    compare->add_flag("--no-figures", c->skipFigures, "Draw no figures");
    compare->callback([c, &action] { action = [c] { return kneewear::cli::runCompare(*c, std::cout); }; });
}

void addRigsCommand(CLI::App& app, Action& action) {
    CLI::App* rigs = app.add_subcommand("rigs", "Lists the simulator machines a study can name (its `rig` field)");
    auto plugins = std::make_shared<std::vector<std::string>>();
    rigs->add_option("--plugin", *plugins, "Rig plug-in to load first; repeatable");
    rigs->callback([plugins, &action] { action = [plugins] { return kneewear::cli::runListRigs(*plugins, std::cout); }; });
}

void addMeshCommand(CLI::App& app, Action& action) {
    CLI::App* mesh = app.add_subcommand("mesh", "Writes generated meshes");
    mesh->require_subcommand(1);
    CLI::App* implant = mesh->add_subcommand("implant", "The parametric cruciate-retaining implant, or a named variant");
    struct Options {
        std::string out, variant = "default";
        bool overwrite = false;
    };
    auto o = std::make_shared<Options>();
    implant->add_option("--out", o->out, "Folder for the STL files (created)")->required();
    implant->add_flag("--overwrite", o->overwrite, "Replace the STL files of an earlier export in the folder");
    implant
        ->add_option("--variant", o->variant,
                     "default, flat-on-flat, low-conformity, j-curve, asymmetric, coarse or fine "
                     "(plugin/mesh/implant_geometry.h)")
        ->capture_default_str()
        ->check(CLI::IsMember(kneewear::getImplantVariantNames()));
    implant->callback([o, &action] {
        action = [o] { return kneewear::cli::runMeshImplant(o->out, o->variant, o->overwrite, std::cout); };
    });
}

void addDemoCommand(CLI::App& app, Action& action) {
    CLI::App* demo = app.add_subcommand("demo", "Runs a demonstration");
    demo->require_subcommand(1);
    CLI::App* contact = demo->add_subcommand("contact", "Sphere pressed into a UHMWPE layer: equilibrium vs closed form");
    auto load = std::make_shared<double>(1000);
    auto cells = std::make_shared<int>(120);
    contact->add_option("--load", *load, "Axial load (N)")->check(positiveUpTo(1e5));
    contact->add_option("--cells", *cells, "Layer cells per side (2 triangles each)")->check(CLI::Range(4, 2000));
    contact->callback([load, cells, &action] {
        action = [load, cells] { return kneewear::cli::runContactDemo(*load, *cells, std::cout); };
    });
}

void addBenchCommand(CLI::App& app, Action& action) {
    CLI::App* bench = app.add_subcommand("bench", "Runs a benchmark");
    bench->require_subcommand(1);
    struct Options {
        bool json = false;
        double seconds = 0.5;
        int repeats = 3;
        std::vector<std::string> variants, plugins;
        std::string rig = "amti";
    };
    auto o = std::make_shared<Options>();
    CLI::App* contact = bench->add_subcommand(
        "contact", "One contact evaluation (cold, warm, in a cycle), kneewear vs Simbody's elastic foundation");
    contact->add_flag("--json", o->json, "Print one JSON object per row");
    contact->add_option("--seconds", o->seconds, "Timing budget per case (s)")->check(positiveUpTo(3600));
    contact->callback([o, &action] { action = [o] { return kneewear::cli::runContactBench(o->json, o->seconds, std::cout); }; });

    CLI::App* cylinder = bench->add_subcommand(
        "cylinder", "Wall time of one 5 Mc cylinder-on-plate run (0.5 % variable, 0.25 Mc fixed)");
    cylinder->add_flag("--json", o->json, "Print one JSON object per run");
    cylinder->add_option("--repeats", o->repeats, "Runs per case; the best is reported")->check(CLI::Range(1, 100));
    cylinder->callback([o, &action] { action = [o] { return kneewear::cli::runCylinderBench(o->json, o->repeats, std::cout); }; });

    CLI::App* cycle = bench->add_subcommand(
        "cycle", "One simulated cycle and one contact evaluation of a knee station, inserts of 4k/16k/64k elements");
    cycle->add_flag("--json", o->json, "Print one JSON object per size");
    cycle->add_option("--seconds", o->seconds, "Timing budget per evaluation case (s)")->check(positiveUpTo(3600));
    cycle->add_option("--variant", o->variants,
                      "Named implant variants at their own mesh sizes instead of the default geometry's three sizes "
                      "(repeatable; kneewear mesh implant --help)")
        ->check(CLI::IsMember(kneewear::getImplantVariantNames()));
    cycle->add_option("--rig", o->rig, "The rig whose example study is timed (a built-in one, or a plug-in's)");
    cycle->add_option("--plugin", o->plugins, "Rig plug-in to load first; repeatable");
    cycle->callback([o, &action] {
        action = [o] {
            return kneewear::cli::runCycleBench(o->json, o->seconds, o->variants, o->rig, o->plugins, std::cout);
        };
    });
}

void addValidateCommand(CLI::App& app, Action& action) {
    CLI::App* validate = app.add_subcommand("validate", "Runs a validation against a closed form");
    validate->require_subcommand(1);
    CLI::App* cylinder = validate->add_subcommand(
        "cylinder", "Cylinder-on-plate wear: 12 evolution criteria against A1-A6 (docs/method.md 6); exit 1 if any "
                    "misses its bound");
    auto json = std::make_shared<bool>(false);
    auto out = std::make_shared<std::string>();
    cylinder->add_flag("--json", *json, "Print the table as JSON");
    cylinder->add_option("--out", *out, "Folder for CSV files and PNG plots (none if not given)");
    cylinder->callback([json, out, &action] {
        action = [json, out] { return kneewear::cli::runCylinderValidation(*json, *out, std::cout); };
    });
}

void addVerifyCommand(CLI::App& app, Action& action) {
    CLI::App* verify = app.add_subcommand("verify", "Checks the elastic foundation on a study's own implant");
    verify->require_subcommand(1);
    CLI::App* fe = verify->add_subcommand(
        "fe", "The elastic foundation against a linear finite-element layer (CHOLMOD) at one frame, unworn or worn: "
              "force, area, pressures and centre of pressure per condyle, at the same pose and load-matched, with the "
              "FE layer's subsurface stresses, pressure maps and a section");
    auto c = std::make_shared<kneewear::cli::VerifyFeCommand>();
    c->study = kneewear::getDataDirectory() + "/rigs/amti/default.toml";
    c->outDir = "kneewear-verify";
    fe->add_option("study", c->study, "Study file (.toml or .json)");
    fe->add_option("--set", c->overrides, "SECTION.FIELD=VALUE, as for run; repeatable")->allow_extra_args(false);
    fe->add_option("--frame", c->frame, "The cycle's frame (default: its peak axial load)")->check(CLI::NonNegativeNumber);
    fe->add_option("--time", c->time, "The cycle's frame nearest this time (s into the cycle)")
        ->check(CLI::NonNegativeNumber);
    fe->add_flag("--static", c->atStatic, "At the static pose instead");
    fe->add_option("--run", c->runDir, "A run of the study (its folder): verify its worn insert, where it ended");
    fe->add_option("--simulation", c->simulation, "With --run: the insert after this simulation")
        ->check(CLI::PositiveNumber);
    fe->add_option("--layers", c->layers, "Wedge layers through the thickness")->check(CLI::Range(1, 40));
    fe->add_option("--tray", c->tray, "The backing bonded to the tray, sliding on it, or both computed")
        ->check(CLI::IsMember({"bonded", "sliding", "both"}));
    fe->add_option("--out", c->outDir, "Folder for verify_fe.json, pressure.vtp, section.csv and the figures");
    fe->add_flag("--json", c->json, "Print verify_fe.json");
    fe->add_flag("--no-figures", c->skipFigures, "Draw no pressure_maps.png and section.png");
    fe->callback([c, &action] { action = [c] { return kneewear::cli::runVerifyFe(*c, std::cout); }; });
}

void addCalibrateCommand(CLI::App& app, Action& action) {
    CLI::App* calibrate = app.add_subcommand("calibrate", "Fits a law's constants to measurements");
    calibrate->require_subcommand(1);
    CLI::App* wear = calibrate->add_subcommand(
        "wear", "Fits a cross-shear wear law to pin-on-plate volume losses; writes its [wear] section");
    auto file = std::make_shared<std::string>();
    auto out = std::make_shared<std::string>("calibrated_wear.toml");
    wear->add_option("calibration", *file, "Calibration file (rigs/pin_on_plate/calibration_example.toml)")->required();
    wear->add_option("--out", *out, "The [wear] section to write (TOML)");
    wear->callback([file, out, &action] {
        action = [file, out] { return kneewear::cli::runWearCalibration(*file, *out, std::cout); };
    });
}

void addSweepCommand(CLI::App& app, Action& action) {
    CLI::App* sweep = app.add_subcommand(
        "sweep", "Runs a sweep's variants (kneewear sweep SWEEP.toml --out DIR [--jobs N | --slurm [--dry-run]])");
    struct Options {
        std::string file, out, dir;
        kneewear::cli::SweepOptions sweep;
        int submission = 0, task = 0;
    };
    auto o = std::make_shared<Options>();
    sweep->add_option("sweep", o->file, "Sweep file (.toml or .json; rigs/amti/sweeps/)");
    sweep->add_option("--out", o->out, "Sweep folder (created; a rerun skips finished variants)");
    sweep->add_option("--jobs", o->sweep.jobs, "Variants at once on this machine")->check(CLI::Range(1, 1024));
    sweep->add_flag("--slurm", o->sweep.slurm, "Submit a Slurm job array (sbatch) instead of running here");
    sweep->add_flag("--dry-run", o->sweep.dryRun, "With --slurm: write the batch files, submit nothing");
    sweep->add_flag("--retry-failed", o->sweep.retryFailed, "Run failed variants again");
    sweep->add_flag("--no-figures", o->sweep.skipFigures, "No figures of results.csv");
    sweep->add_flag("--allow-plugins", o->sweep.allowPlugins, kAllowPluginsHelp);
    sweep->add_option("--plugin", o->sweep.plugins, "Rig plug-in every variant loads (as run --plugin); repeatable");
    CLI::App* status = sweep->add_subcommand("status", "Counts a sweep folder's variants by state");
    status->add_option("dir", o->dir, "Sweep folder")->required();
    status->callback([o, &action] { action = [o] { return kneewear::cli::runSweepStatus(o->dir, std::cout); }; });
    CLI::App* collect = sweep->add_subcommand("collect", "Writes results.csv and figures of a sweep folder");
    collect->add_option("dir", o->dir, "Sweep folder")->required();
    collect->add_flag("--no-figures", o->sweep.skipFigures, "No figures");
    collect->callback([o, &action] {
        action = [o] { return kneewear::cli::runSweepCollect(o->dir, o->sweep.skipFigures, std::cout); };
    });
    CLI::App* task = sweep->add_subcommand("task", "One Slurm array task (run by slurm/task.sh)");
    task->add_option("dir", o->dir, "Sweep folder")->required();
    task->add_option("--submission", o->submission, "Submission number")->required();
    task->add_option("--task", o->task, "Array task index")->required();
    task->callback([o, &action] {
        action = [o] { return kneewear::cli::runSweepTask(o->dir, o->submission, o->task, std::cout); };
    });
    sweep->callback([o, sweep, &action] {
        if (!sweep->get_subcommands().empty()) return;
        if (o->file.empty() || o->out.empty())
            throw CLI::ValidationError("kneewear sweep", "needs a sweep file and --out DIR (or status/collect DIR)");
        if (o->sweep.dryRun && !o->sweep.slurm) throw CLI::ValidationError("--dry-run", "goes with --slurm");
        if (o->sweep.slurm && sweep->count("--jobs"))
            throw CLI::ValidationError("--jobs and --slurm", "cannot be combined: Slurm places the variants");
        action = [o] { return kneewear::cli::runSweep(o->file, o->out, o->sweep, std::cout); };
    });
}

// An unknown command named as such (CLI11 alone says "A subcommand is
// required"): whether argv[1] is one of app's commands or an option.
bool isKnownCommand(CLI::App& app, int argc, char** argv) {
    if (argc < 2 || argv[1][0] == '-') return true;
    std::string known;
    bool found = false;
    for (const CLI::App* sub : app.get_subcommands({})) {
        found = found || sub->get_name() == argv[1];
        known += (known.empty() ? "" : ", ") + sub->get_name();
    }
    if (!found) std::cerr << "kneewear: error: unknown command '" << argv[1] << "'; commands: " << known << " (kneewear --help)\n";
    return found;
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
    Action action;
    for (void (*add)(CLI::App&, Action&) : {addRunCommand, addCheckCommand, addImportCommand, addExportCommand,
                                            addMeasureCommand, addCompareCommand, addRigsCommand,
                                            addMeshCommand, addDemoCommand, addBenchCommand, addValidateCommand,
                                            addVerifyCommand,
                                            addCalibrateCommand, addSweepCommand})
        add(app, action);
    if (!isKnownCommand(app, argc, argv)) return kExitBadInput;
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
        std::cerr << "kneewear: error: " << e.what() << " (kneewear --help)\n";
        return kExitBadInput;
    }
    try {
        return action ? action() : 0;
    } catch (const kneewear::InputError& e) {
        std::cerr << "kneewear: error: " << e.what() << '\n';
        return kExitBadInput;
    } catch (const std::exception& e) {
        std::cerr << "kneewear: error: " << e.what() << '\n';
        return kExitFailure;
    }
}
