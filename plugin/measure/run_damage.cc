#include "measure/run_damage.h"

#include <filesystem>

#include "common/input_error.h"
#include "driver/checkpoint.h"
#include "io/result_files.h"
#include "io/waveforms.h"
#include "units/units.h"

namespace kneewear {
namespace {

DamageState readSimulationDamage(const std::string& runDir, int simulation, int numElements) {
    const std::string vtp = runDir + "/" + formatSimulationName(simulation) + "_insert.vtp";
    if (!std::filesystem::exists(vtp))
        throw InputError(vtp, "does not exist: the run has no simulation " + std::to_string(simulation),
                         "Give a simulation the run's evolution.csv lists");
    DamageState state(numElements);
    state.wearDepth = readVtpCellArray(vtp, "wear_depth_mm", numElements);
    state.creepDepth = readVtpCellArray(vtp, "creep_depth_mm", numElements);
    for (int e = 0; e < numElements; ++e)
        state.wearDepth[e] = metresFromMillimetres(state.wearDepth[e]), state.creepDepth[e] = metresFromMillimetres(state.creepDepth[e]);
    const WaveformTable evolution = readWaveformTable(runDir + "/evolution.csv");
    const std::vector<double>& simulations = evolution.getColumn("simulation");
    for (size_t i = 0; i < simulations.size(); ++i)
        if (simulations[i] == simulation) state.cycles = evolution.getColumn("end_cycles")[i], state.simulations = simulation;
    return state;
}

}  // namespace

DamageState readRunDamage(const std::string& runDir, const Study& study, const KneeImplant& implant, int simulation) {
    const std::string checkpointPath = runDir + "/checkpoint.json";
    const Checkpoint c =
        readCheckpoint(checkpointPath, {implant.insertInI.getNumElements(), static_cast<int>(implant.regions.names.size()) + 1,
                                        study.totalCycles, implant.thickness, implant.insertInI.calcTotalArea()});
    if (const std::string other = describeFingerprintDifference(c.fingerprint, describeRunFingerprint(study));
        !other.empty())
        throw InputError(checkpointPath, "was not written by a run of " + study.source + ": " + other,
                         "Give the study (and --set) the run used, with --study");
    return simulation > 0 ? readSimulationDamage(runDir, simulation, implant.insertInI.getNumElements()) : c.state;
}

}  // namespace kneewear
