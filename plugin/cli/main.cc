// kneewear command-line tool.
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "cli/commands.h"
#include "common/input_error.h"

int main(int argc, char** argv) {
    CLI::App app{"kneewear: wear and creep prediction for knee-implant inserts"};
    app.require_subcommand(1);

    CLI::App* run = app.add_subcommand("run", "Predicts wear and creep of a study (default: the AMTI default case)");
    std::string study = KNEEWEAR_SOURCE_DIR "/rigs/amti/default.toml", runOut = "kneewear-out";
    bool resume = false;
    run->add_option("study", study, "Study file (.toml or .json)");
    run->add_option("--out", runOut, "Output folder (created)");
    run->add_flag("--resume", resume, "Continue from the folder's checkpoint");
    int threads = 0;
    run->add_option("--threads", threads, "Threads per contact evaluation (0: one per processor); results do not depend on it")
        ->check(CLI::Range(0, 256));

    CLI::App* rigs = app.add_subcommand("rigs", "Lists the simulator machines a study can name (its `rig` field)");

    CLI::App* mesh = app.add_subcommand("mesh", "Writes generated meshes");
    mesh->require_subcommand(1);
    CLI::App* meshImplant = mesh->add_subcommand("implant", "The default parametric cruciate-retaining implant");
    std::string meshOut = KNEEWEAR_SOURCE_DIR "/meshes/default";
    meshImplant->add_option("--out", meshOut, "Folder for the STL files");

    CLI::App* demo = app.add_subcommand("demo", "Runs a demonstration");
    CLI::App* demoContact = demo->add_subcommand(
        "contact", "Sphere pressed into a UHMWPE layer: equilibrium vs closed form");
    demo->require_subcommand(1);
    double load = 1000;
    int cells = 120;
    demoContact->add_option("--load", load, "Axial load (N)")->check(CLI::PositiveNumber);
    demoContact->add_option("--cells", cells, "Layer cells per side (2 triangles each)")
        ->check(CLI::Range(4, 2000));

    CLI::App* bench = app.add_subcommand("bench", "Runs a benchmark");
    bench->require_subcommand(1);
    CLI::App* benchContact = bench->add_subcommand(
        "contact", "One contact evaluation, kneewear vs Simbody's elastic foundation");
    bool json = false;
    double seconds = 0.5;
    benchContact->add_flag("--json", json, "Print one JSON object per size");
    benchContact->add_option("--seconds", seconds, "Timing budget per case (s)")
        ->check(CLI::PositiveNumber);

    CLI::App* benchCylinder = bench->add_subcommand(
        "cylinder", "Wall time of one 5 Mc cylinder-on-plate run (0.5 % variable, 0.25 Mc fixed)");
    int repeats = 3;
    benchCylinder->add_flag("--json", json, "Print one JSON object per run");
    benchCylinder->add_option("--repeats", repeats, "Runs per case; the best is reported")
        ->check(CLI::Range(1, 100));

    CLI::App* benchCycle = bench->add_subcommand(
        "cycle", "One simulated cycle and one contact evaluation of the AMTI station, inserts of 4k/16k/64k elements");
    benchCycle->add_flag("--json", json, "Print one JSON object per size");
    benchCycle->add_option("--seconds", seconds, "Timing budget per evaluation case (s)")
        ->check(CLI::PositiveNumber);

    CLI::App* validate = app.add_subcommand("validate", "Runs a validation against a closed form");
    validate->require_subcommand(1);
    CLI::App* validateCylinder = validate->add_subcommand(
        "cylinder", "Cylinder-on-plate wear: 12 evolution criteria against A1-A6 (method.md 6)");
    bool validateJson = false;
    std::string outDir;
    validateCylinder->add_flag("--json", validateJson, "Print the table as JSON");
    validateCylinder->add_option("--out", outDir, "Folder for CSV files and PNG plots");

    CLI11_PARSE(app, argc, argv);
    try {
        if (run->parsed()) return kneewear::cli::runStudy(study, runOut, resume, threads, std::cout);
        if (rigs->parsed()) return kneewear::cli::runListRigs(std::cout);
        if (meshImplant->parsed()) return kneewear::cli::runMeshImplant(meshOut, std::cout);
        if (demoContact->parsed()) return kneewear::cli::runContactDemo(load, cells, std::cout);
        if (benchContact->parsed()) return kneewear::cli::runContactBench(json, seconds, std::cout);
        if (benchCycle->parsed()) return kneewear::cli::runCycleBench(json, seconds, std::cout);
        if (benchCylinder->parsed()) return kneewear::cli::runCylinderBench(json, repeats, std::cout);
        if (validateCylinder->parsed())
            return kneewear::cli::runCylinderValidation(validateJson, outDir, std::cout);
    } catch (const kneewear::InputError& e) {
        std::cerr << "kneewear: error: " << e.what() << '\n';
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "kneewear: error: " << e.what() << '\n';
        return 1;
    }
    return 0;
}
