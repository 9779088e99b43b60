// Checkpoint of a damage run: the whole damage state and history after a
// simulation, so an interrupted run resumes to bit-identical results.
//
// Format (JSON, one object; doubles printed by nlohmann::json's shortest
// round-trip form, so they read back exactly):
//   format        "kneewear-checkpoint"      version   5 (2 to 4 are read too)
//   run_id        the run's identity, made at its first start (version 5)
//   kneewear_version  the kneewear that wrote it (version 5)
//   contact_evaluations  every part's contact evaluations so far (version 5)
//   fingerprint   string identifying the run (the study as run and a hash
//                 of every input file's contents)
//   elements      number of layer elements
//   wall_seconds  wall time of the run so far, every resumed part included (s)
//   state         { cycles, simulations, wear_depth_m[], creep_depth_m[],
//                   pressure_cycle_sum_Pa_cycles[] }
//   steps[]       { simulation, start_cycles, cycles, measures[] }
//   probes[]      { cycles, measures[] }
//   resume_changes[] { from_simulation, changed { field: { was, now } } }:
//                 the resumes that changed a numerical setting (version 3)
//   last_cycle    { frames, unknowns, q_m_or_rad[] }: the rig's last cycle's
//                 poses (Rig::getLastCyclePoses; frames 0: none), the next
//                 simulation's start (version 4)
//   measures[]    { wear_volume_m3, damage_volume_m3, wear_depth_m,
//                   damage_depth_m, wear_area_m2, damage_area_m2 } per region, then total
//   checksum      FNV-1a 64-bit of the object's dump without this field (hex)
// Written to a temporary file and renamed over the old one, so a crash
// leaves either the previous or the new checkpoint.
//
// Reading trusts nothing: every field is checked against the run that
// resumes (CheckpointShape) before anything is allocated from it, and every
// value against its physical bounds (an element's wear and creep within its
// thickness, measures' depths within the thickest element, areas within the
// layer's, volumes within both), so a damaged or forged file (checksum
// recomputed: it guards against accidents only) is an InputError naming the
// file and the field, never a crash, a huge allocation or an impossible result.
#pragma once

#include <string>
#include <vector>

#include "driver/damage_driver.h"

namespace kneewear {

struct Checkpoint {
    std::string runId;            ///< made at the run's first start (makeRunId); "" before version 5
    std::string kneewearVersion;  ///< of the kneewear that wrote it; "" before version 5
    long long contactEvaluations = 0;  ///< every part's, up to this checkpoint
    std::string fingerprint;
    double wallSeconds = 0;  ///< s, the run's wall time up to this checkpoint
    DamageState state;
    std::vector<StepRecord> steps;
    std::vector<ProbeRecord> probes;
    /// JSON array of the resumes that changed a numerical setting, oldest
    /// first: { "from_simulation": k, "changed": { field: { "was", "now" } } }.
    std::string resumeChanges = "[]";
    CyclePoses lastCycle;  ///< the rig's (Rig::getLastCyclePoses)
};

/// What the resuming run expects of a checkpoint.
struct CheckpointShape {
    int elements = 0;           ///< the layer's element count
    int measuresPerRecord = 0;  ///< regions + 1 (the total)
    double totalCycles = 0;     ///< the run's total; a checkpoint cannot be past it
    /// Each element's layer thickness (m) and the layer's area (m^2): the
    /// physical bounds of what is read. Empty / 0: unbounded (format tests).
    std::vector<double> thickness;
    double layerArea = 0;
};

/// What a run's folder needs to know of its checkpoint before resuming it:
/// read without the run's shape, only its identity and progress.
struct CheckpointIdentity {
    std::string runId, kneewearVersion;  ///< "" for checkpoints before version 5
    std::string fingerprint;
    double cycles = 0;
    int simulations = 0;
};

/// Reads a checkpoint's identity. Throws InputError as readCheckpoint does
/// for a missing, unreadable or corrupt (checksum) file.
CheckpointIdentity readCheckpointIdentity(const std::string& path);

/// A new run's identity: 16 random hexadecimal digits.
std::string makeRunId();

/// Writes atomically. Throws InputError naming the path if it cannot.
void writeCheckpoint(const std::string& path, const Checkpoint& checkpoint);

/// Reads and verifies format, version, checksum and every field against
/// `shape`: element count, array sizes and finite values, non-negative wear,
/// steps numbered 1..simulations and contiguous up to the state's cycles.
/// Throws InputError naming the path, the field and the value.
Checkpoint readCheckpoint(const std::string& path, const CheckpointShape& shape);

/// Why two fingerprints differ, for the refusal of a resume: when both are
/// JSON objects, the first three fields that differ with both values
/// ("field 'inputs.waveforms.file' ..."), leaving out the resumable ones and
/// the echo of --set; otherwise both, shortened. "" when nothing else differs.
std::string describeFingerprintDifference(const std::string& checkpoint, const std::string& current);

/// Study fields a resume may change, as dotted names: numerical settings
/// that change how the simulations still to run are computed, never what
/// already ran (run.cycles_Mc, run.frames_per_cycle, evolution.method,
/// evolution.threshold_percent, evolution.interval_Mc; and
/// run.equilibrium_jacobian, no longer read, which earlier versions' checkpoints carry).
const std::vector<std::string>& getResumableFields();

/// The resumable fields that differ between two fingerprints (describeRunFingerprint),
/// as a JSON object { field: { "was": ..., "now": ... } }; "{}" when none.
std::string findResumableChanges(const std::string& checkpoint, const std::string& current);

/// `changes` (a resume_changes array) with { from_simulation, changed } appended.
std::string appendResumeChange(const std::string& changes, int fromSimulation, const std::string& changed);

}  // namespace kneewear
