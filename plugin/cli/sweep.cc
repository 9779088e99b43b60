// `kneewear sweep`: a sweep's variants on a local process pool or a Slurm
// job array (sweep/sweep_runner.h), then results.csv and its figures.
#include <cstring>
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "cli/commands.h"
#include "common/folder_lock.h"
#include "registry.h"
#include "run/figures.h"
#include "sweep/sweep_runner.h"

namespace kneewear::cli {
namespace {

std::string getOwnExecutable() { return std::filesystem::read_symlink("/proc/self/exe").string(); }

// results.csv, then its figures unless skipped. Returns why the figures
// were not made ("" if they were): the caller prints the status first and
// then exits 1, as `kneewear run` does, with results.csv already written.
std::string collect(const SweepFolder& folder, bool skipFigures, std::ostream& out) {
    out << "kneewear sweep: " << collectSweep(folder) << '\n';
    if (skipFigures) return {};
    try {
        makeFigures("plot_sweep.py", folder.getDirectory());
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    return {};
}

// An argument as a POSIX shell reads it back: pasting the printed sbatch
// line into a shell runs no part of a folder's name ($(...), quotes, ';').
std::string quoteForShell(const std::string& arg) {
    if (!arg.empty() && arg.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_./=%:,+-@") ==
                            std::string::npos)
        return arg;
    std::string quoted = "'";
    for (char c : arg) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return quoted + "'";
}

// Refuses, before any variant starts, a sweep whose study (or a variant's
// `set` of `plugins`) names a plug-in the user did not allow.
void checkPluginConsent(const SweepSpec& spec, bool allowed) {
    checkStudyPluginConsent(readStudy(spec.study, spec.overrides), allowed);
    for (const SweepVariant& v : makeSweepVariants(spec))
        for (const std::string& o : v.overrides)
            if (o.rfind("plugins", 0) == 0) {
                checkStudyPluginConsent(readStudy(spec.study, v.overrides), allowed);
                break;
            }
}

}  // namespace

int runSweep(const std::string& sweepPath, const std::string& outDir, const SweepOptions& options, std::ostream& out) {
    const SweepSpec spec = readSweep(sweepPath);
    checkPluginConsent(spec, options.allowPlugins);
    const FolderLock lock(outDir);  // one sweep per folder, for its whole life (Slurm: while it submits)
    const SweepFolder folder(outDir, spec);
    VariantLaunch launch{getOwnExecutable(), options.allowPlugins, {}};
    for (const std::string& name : options.plugins)  // found here, so every variant (and task) names one file
        launch.plugins.push_back(std::filesystem::absolute(findRigPlugin(name, std::filesystem::current_path().string())));
    const std::vector<SweepVariant> todo = folder.findVariantsToRun(options.retryFailed);
    out << "kneewear sweep: " << folder.getVariants().size() << " variants in " << folder.getDirectory() << ", "
        << todo.size() << " to run\n";
    if (options.slurm) {
        const SlurmSubmission sub = prepareSlurmSubmission(folder, todo, launch, options.dryRun);
        if (sub.tasks == 0) {
            out << "kneewear sweep: nothing to submit\n";
            return 0;
        }
        out << "kneewear sweep: submission " << sub.number << ", " << sub.tasks << " array tasks:";
        for (const std::string& a : sub.sbatch) out << ' ' << quoteForShell(a);
        out << '\n';
        if (options.dryRun) {
            out << "kneewear sweep: --dry-run: not submitted (the script is " << folder.getDirectory()
                << "/slurm/task.sh)\n";
            return 0;
        }
        out << "kneewear sweep: job " << submitToSlurm(folder, sub) << "; kneewear sweep status " << folder.getDirectory()
            << " follows it, kneewear sweep collect " << folder.getDirectory() << " gathers it\n";
        return 0;
    }
    const int failed = runSweepLocally(folder, todo, options.jobs, launch);
    const int signal = getSweepStopSignal();
    const std::string figureError = collect(folder, options.skipFigures, out);
    out << describeSweepStatus(folder);
    std::string error = figureError;
    if (failed > 0)
        error = std::to_string(failed) + " variants failed (kneewear sweep status " + folder.getDirectory() + ")" +
                (error.empty() ? "" : "; and " + error);
    if (signal != 0)
        error = std::string("interrupted by ") + strsignal(signal) +
                ": its running variants were stopped and wait unfinished; rerun the same command to resume them" +
                (error.empty() ? "" : "; and " + error);
    if (!error.empty()) throw std::runtime_error(error);
    return 0;
}

int runSweepStatus(const std::string& dir, std::ostream& out) {
    out << describeSweepStatus(SweepFolder(dir));
    return 0;
}

int runSweepCollect(const std::string& dir, bool skipFigures, std::ostream& out) {
    const SweepFolder folder(dir);
    const std::string figureError = collect(folder, skipFigures, out);
    out << describeSweepStatus(folder);
    if (!figureError.empty()) throw std::runtime_error(figureError);
    return 0;
}

int runSweepTask(const std::string& dir, int submission, int task, std::ostream&) {
    const int failed = runSlurmTask(SweepFolder(dir), submission, task, getOwnExecutable());
    if (const int signal = getSweepStopSignal())
        throw std::runtime_error(std::string("interrupted by ") + strsignal(signal) + "; resubmit to resume");
    if (failed > 0) throw std::runtime_error(std::to_string(failed) + " variants of this task failed");
    return 0;
}

}  // namespace kneewear::cli
