// Running a sweep's variants: each one `kneewear run` process (argument
// vectors, never a shell) with its own folder, checkpoint and log, on a
// local process pool or as a Slurm job array; both executors share one
// contract, the sweep folder:
//   DIR/sweep.json            the expanded design (written once; a rerun with
//                             a different design is refused)
//   DIR/variants/NAME/        the variant's `kneewear run --out` folder
//   DIR/logs/NAME.log         its output
//   DIR/status/NAME.started   written when it starts (host, time)
//   DIR/status/NAME.json      the completion marker, written atomically when
//                             it ends: "complete" or "failed" with the
//                             message, exit and wall time
//   DIR/slurm/                task.sh (no paths or names in it), a link to
//                             this kneewear, one submission_K.json per sbatch
//   DIR/results.csv           collectSweep: one row per variant
// A variant is done only when its marker says "complete". A rerun skips done
// variants, continues unfinished ones from their checkpoint (--resume) and
// retries failed ones only on request; one variant's crash, error or time-out
// never stops the others.
#pragma once

#include <string>
#include <vector>

#include "sweep/sweep_design.h"

namespace kneewear {

/// How a variant's `kneewear run` is started: the executable and the
/// plug-in options its user gave the sweep, which each variant gets too
/// (rigs/registry.h: --plugin libraries always load; the study's `plugins`
/// only with --allow-plugins).
struct VariantLaunch {
    std::string kneewear;              ///< the executable (absolute)
    bool allowPlugins = false;         ///< --allow-plugins
    std::vector<std::string> plugins;  ///< --plugin libraries (absolute paths)
};

/// Where a variant is.
enum class VariantState { Pending, Unfinished, Complete, Failed };

struct VariantStatus {
    VariantState state = VariantState::Pending;
    std::string message;   ///< a failure's reason (the error line, or how it ended)
    double wallSeconds = 0;
};

/// A sweep folder: its design and its variants' states.
class SweepFolder {
public:
    /// Creates DIR with sweep.json from `spec`, or opens it; throws
    /// InputError if DIR holds a different design.
    SweepFolder(const std::string& dir, const SweepSpec& spec);
    /// Opens an existing DIR (status, collect, task). Throws InputError if it
    /// is not a sweep folder.
    explicit SweepFolder(const std::string& dir);

    const std::string& getDirectory() const { return m_dir; }
    const SweepSpec& getSpec() const { return m_spec; }
    const std::vector<SweepVariant>& getVariants() const { return m_variants; }
    VariantStatus findStatus(const SweepVariant& v) const;
    /// Variants to run next: not complete, and not failed unless `retryFailed`.
    std::vector<SweepVariant> findVariantsToRun(bool retryFailed) const;

    /// Runs one variant to its end (its marker written) with `threads`
    /// threads per contact evaluation, started as `launch` says.
    VariantStatus runVariant(const SweepVariant& v, const VariantLaunch& launch, int threads) const;

private:
    std::string m_dir;
    SweepSpec m_spec;
    std::vector<SweepVariant> m_variants;
};

/// Runs `variants` on `jobs` concurrent processes, each with
/// max(1, processors / jobs) threads. Returns how many failed. SIGINT or
/// SIGTERM meanwhile is forwarded to every running variant's process group;
/// they are waited for and left unfinished (no marker: a rerun resumes
/// them), no other variant starts, and getSweepStopSignal() tells the signal.
int runSweepLocally(const SweepFolder& folder, const std::vector<SweepVariant>& variants, int jobs,
                    const VariantLaunch& launch);

/// A Slurm submission of `variants`: writes DIR/slurm/ (task.sh, the link to
/// launch's executable, submission_K.json, which records the launch's
/// plug-in options for the tasks) and returns sbatch's argument vector
/// (argv[0] = sbatch's path). Throws std::runtime_error if sbatch is not on
/// PATH, or if an earlier submission of this folder is still queued or
/// running (squeue).
struct SlurmSubmission {
    int number = 0;
    std::vector<std::string> sbatch;
    int tasks = 0;
};
SlurmSubmission prepareSlurmSubmission(const SweepFolder& folder, const std::vector<SweepVariant>& variants,
                                       const VariantLaunch& launch, bool dryRun);
/// Runs sbatch and records the job id in the submission's file; returns it.
std::string submitToSlurm(const SweepFolder& folder, const SlurmSubmission& submission);

/// One array task: the variants of `task` in submission `number`, one after
/// another. Returns how many failed. Signals as runSweepLocally.
int runSlurmTask(const SweepFolder& folder, int number, int task, const std::string& kneewear);

/// The SIGINT or SIGTERM that stopped the last runSweepLocally or
/// runSlurmTask, 0 if none did.
int getSweepStopSignal();

/// "6 variants: 4 complete, 1 failed, 1 unfinished, 0 pending" and one line
/// per failed or unfinished variant.
std::string describeSweepStatus(const SweepFolder& folder);

/// Writes DIR/results.csv: per variant its variables, status, simulations,
/// the summary measures of every region (columns named as in summary.json,
/// with their units), the message and, last, the wall time (wall_s). All but
/// the wall times are the same whichever executor ran the variants.
/// Returns its path.
std::string collectSweep(const SweepFolder& folder);

}  // namespace kneewear
