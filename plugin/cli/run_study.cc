// `kneewear run`: the study, its rig (plug-ins loaded first) and the run
// pipeline (run/study_run.h); a stopped run or missing figures exit 1 after
// every output is written.
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "cli/commands.h"
#include "registry.h"

namespace kneewear::cli {

int runStudy(const std::string& studyPath, const std::vector<std::string>& overrides, const std::string& outDir,
             const StudyRunOptions& options, int threads, const PluginOptions& plugins, std::ostream& out) {
    Study study = readStudy(studyPath, overrides);
    study.threads = threads;
    loadPluginsOf(study, plugins);
    std::vector<std::string> warnings;
    const std::unique_ptr<Rig> rig = makeRig(study, &warnings);
    for (const std::string& w : warnings) std::cerr << "kneewear: warning: " << w << '\n';
    StudyRunOptions fingerprinted = options;
    if (const std::string library = getRigLibrary(study.rig); !library.empty())
        fingerprinted.fingerprintedFiles["rig_plugin"] = library;
    const StudyRunResult run = runStudyPipeline(study, *rig, outDir, fingerprinted, out);
    if (!run.isComplete()) {
        if (!run.figureError.empty()) std::cerr << "kneewear: error: " << run.figureError << '\n';
        throw std::runtime_error(run.stoppedBecause);
    }
    if (!run.figureError.empty()) throw std::runtime_error(run.figureError);
    return 0;
}

}  // namespace kneewear::cli
