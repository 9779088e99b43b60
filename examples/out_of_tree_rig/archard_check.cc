// The pin-on-disc rig through kneewear's library: the study read and run by
// the same pipeline as `kneewear run` (run/study_run.h: checkpoints, result
// files, summary.json, figures into OUT), one simulation extrapolated over
// 1 Mc, its wear volume against Archard's closed form V = k N F 2 pi rbar
// (pin_on_disc.h). Exits 1 if they differ by more than 0.1 %.
// Usage: pin_on_disc_archard STUDY OUT
#include <cmath>
#include <cstdio>

#include <iostream>

#include "pin_on_disc.h"
#include "run/study_run.h"

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: pin_on_disc_archard STUDY OUT\n");
        return 2;
    }
    const kneewear::Study study = kneewear::readStudy(argv[1]);
    pin_on_disc::PinOnDiscRig rig(pin_on_disc::makePinOnDiscSpec(study));
    const kneewear::StudyRunResult run = kneewear::runStudyPipeline(study, rig, argv[2], {}, std::cout);
    if (!run.isComplete() || !run.figureError.empty()) {
        std::fprintf(stderr, "%s%s\n", run.stoppedBecause.c_str(), run.figureError.c_str());
        return 1;
    }
    const double volume = run.driver.steps.back().measures.back().wearVolume;
    const pin_on_disc::PinOnDiscSpec& spec = rig.getSpec();
    const double closedForm =
        study.laws.wearFactor * study.totalCycles * spec.load * 2 * SimTK::Pi * spec.calcMeanRadius();
    std::printf("pin on disc, 1 Mc: wear volume %.6f mm^3, Archard closed form %.6f mm^3, ratio %.6f\n",
                volume * 1e9, closedForm * 1e9, volume / closedForm);
    return std::abs(volume / closedForm - 1) <= 1e-3 ? 0 : 1;
}
