// The whole of `kneewear run` as a library call, for a rig of the caller's:
// the damage driver with a checkpoint after every simulation, and into the
// output folder per simulation simulation_NNN.sto/.csv (the rig's frame
// outputs, contact force, area, peak pressure) and simulation_NNN_insert.vtp
// (per-element wear, creep, damage, peak pressure, thickness), then
// insert.pvd, evolution.csv, summary.json and the figures; progress on
// stderr. A user's own program gets the command's outputs in a few lines:
//
//     kneewear::Study study = kneewear::readStudy("study.toml");
//     MyRig rig(...);
//     kneewear::StudyRunResult r = kneewear::runStudyPipeline(study, rig, "out", {}, std::cout);
//
// A run that stops (a simulation that cannot be completed, an insert worn
// through) is returned, not thrown: its outputs up to there are written and
// summary.json says "complete": false.
#pragma once

#include <chrono>
#include <map>
#include <ostream>
#include <string>

#include "driver/damage_driver.h"
#include "io/study.h"

namespace kneewear {

struct StudyRunOptions {
    bool resume = false;       ///< continue from the folder's checkpoint
    bool overwrite = false;    ///< remove an earlier run's result files first; without it such a folder is refused
    bool skipFigures = false;  ///< write no PNG figures
    bool allowOtherVersion = false;  ///< resume a checkpoint another kneewear version wrote (DriverSettings)
    /// Files besides the study's whose contents the run's fingerprint hashes,
    /// by name (e.g. "rig_plugin": the plug-in library of the study's rig).
    std::map<std::string, std::string> fingerprintedFiles;
    /// When the run started (its wall time counts from here: mesh loading included).
    std::chrono::steady_clock::time_point startTime = std::chrono::steady_clock::now();
};

struct StudyRunResult {
    DriverResult driver;         ///< what was committed (earlier parts of a resumed run included)
    std::string stoppedBecause;  ///< empty when the run reached its total
    std::string figureError;     ///< empty when the figures were made (or not asked for)
    double wallSeconds = 0;      ///< every part of the run (s)
    /// A resume of a run that had reached its total: nothing was run or
    /// rewritten (`driver` is empty), the folder's results stand.
    bool alreadyComplete = false;

    bool isComplete() const { return stoppedBecause.empty(); }
};

/// Runs `study` on `rig` into `outDir` (created; refused if it holds an
/// earlier run, unless resuming or overwriting; locked for the call's
/// life, common/folder_lock.h). Each run has an identity (run_id, made at
/// its first start) in its checkpoint, summary.json and simulation .sto
/// headers; a resume refuses a folder whose files carry another run's, and
/// a resume of a run that already reached its total is a no-op. Throws
/// InputError for bad input (folder, checkpoint, a result file that cannot
/// be written).
StudyRunResult runStudyPipeline(const Study& study, Rig& rig, const std::string& outDir,
                                const StudyRunOptions& options, std::ostream& out);

}  // namespace kneewear
