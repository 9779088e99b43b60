#include "measure/run_damage.h"

#include "common/input_error.h"
#include "driver/checkpoint.h"

namespace kneewear {

DamageState readRunDamage(const std::string& runDir, const Study& study, const KneeImplant& implant) {
    const std::string checkpointPath = runDir + "/checkpoint.json";
    const Checkpoint c =
        readCheckpoint(checkpointPath, {implant.insertInI.getNumElements(), static_cast<int>(implant.regions.names.size()) + 1,
                                        study.totalCycles, implant.thickness, implant.insertInI.calcTotalArea()});
    if (const std::string other = describeFingerprintDifference(c.fingerprint, describeRunFingerprint(study));
        !other.empty())
        throw InputError(checkpointPath, "was not written by a run of " + study.source + ": " + other,
                         "Give the study (and --set) the run used, with --study");
    return c.state;
}

}  // namespace kneewear
