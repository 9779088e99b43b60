// The outer loop of docs/method.md section 1: static, forward, inverse, damage and
// evolution analysis, repeated until the total number of cycles is reached,
// with a checkpoint after every simulation.
#pragma once

#include <chrono>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "driver/rig.h"
#include "evolution/evolution_rule.h"

namespace kneewear {

/// Settings of a damage run. SI units.
struct DriverSettings {
    DamageLaws laws;
    EvolutionRule evolution;
    double totalCycles = 5e6;          ///< cycles to simulate, > 0
    int framesPerCycle = 50;           ///< inverse-analysis frames n, >= 1
    double detectionThreshold = 0;     ///< depth (m) above which an element counts toward areas
    std::vector<double> probeCycles;   ///< also report measures at these cycle counts
    std::string checkpointPath;        ///< written after every simulation; empty: none
    /// Identifies the run (study, input files' contents, settings); a
    /// checkpoint written for another fingerprint is refused on resume. When
    /// both are JSON objects the refusal names the fields that differ.
    std::string fingerprint;
    /// The run's identity (driver/checkpoint.h makeRunId), written into each
    /// checkpoint; a resume keeps the checkpoint's (one made before version
    /// 5 gets this one).
    std::string runId;
    /// This kneewear's version, written into each checkpoint. A checkpoint
    /// of another version is refused unless `allowOtherVersion`; then the
    /// resume is recorded in resume_changes.
    std::string kneewearVersion;
    bool allowOtherVersion = false;
    /// When this process's part of the run started: the checkpoint's wall
    /// time adds this process's time since then to the earlier parts'.
    std::chrono::steady_clock::time_point startTime = std::chrono::steady_clock::now();
};

/// One simulation: damage went from startCycles to startCycles + cycles.
struct StepRecord {
    int simulation = 0;                    ///< 1-based
    double startCycles = 0;
    double cycles = 0;                     ///< N_m
    std::vector<DamageMeasures> measures;  ///< after the step: regions, then total
};

/// Measures at a requested cycle count, from the rate of the simulation that spans it.
struct ProbeRecord {
    double cycles = 0;
    std::vector<DamageMeasures> measures;
};

/// What one simulation saw: its frames (states realized to Velocity), the
/// contact at each frame as computed before the damage commit (the frames'
/// own reports would be recomputed with the new damage), and the inverse
/// analysis. Valid only during the callback.
struct SimulationView {
    const std::vector<SimTK::State>& frames;
    const std::vector<ContactReport>& reports;
    const CycleLoading& loading;
};

struct DriverResult {
    std::vector<StepRecord> steps;
    std::vector<ProbeRecord> probes;
    DamageState finalState;
    /// Wall time of the earlier processes of a resumed run (s), from its
    /// checkpoint; 0 for a run started afresh.
    double earlierWallSeconds = 0;
    /// The resumes that changed a numerical setting (Checkpoint::resumeChanges, JSON).
    std::string resumeChanges = "[]";
    /// The run's identity (the checkpoint's on a resume) and the contact
    /// evaluations of its earlier processes, from its checkpoint.
    std::string runId;
    long long earlierContactEvaluations = 0;
};

/// A simulation could not be completed (no equilibrium, integrator failure,
/// the layer penetrated through its thickness). The message names the
/// simulation, its starting cycle count, the cause (with the cycle time and
/// elements where the rig or the check knows them) and the last good
/// checkpoint, which is left as it was.
class SimulationError : public std::runtime_error {
public:
    SimulationError(int simulation, double startCycles, const std::string& cause, const std::string& checkpointPath);
    int getSimulation() const { return m_simulation; }

protected:
    SimulationError(int simulation, const std::string& message) : std::runtime_error(message), m_simulation(simulation) {}

private:
    int m_simulation;
};

/// The insert wore through: some element's damage reached its layer
/// thickness, a physical end of the test (the femoral component would meet
/// the tibial tray). The run is stopped at the first cycle count where that
/// happens: the damage up to there is committed as the last simulation, so
/// its results and checkpoint are complete up to the wear-through; resuming
/// stops again with this error. The message names the elements (up to
/// five, with positions, damage and thickness) and the cycle count.
class WearThroughError : public SimulationError {
public:
    WearThroughError(int simulation, double cycles, const std::string& elements);
    double getCycles() const { return m_cycles; }

private:
    double m_cycles;
};

class DamageDriver {
public:
    /// Throws std::invalid_argument naming the setting, value and legal range.
    DamageDriver(Rig& rig, DriverSettings settings);

    /// Runs to settings.totalCycles. With `resume`, continues from the
    /// checkpoint (InputError if it is missing, corrupt or for another run).
    /// `onStep` is called after each committed simulation and before its
    /// checkpoint is written, so what it writes is part of what a resumed
    /// run finds done (a run stopped inside it redoes that simulation).
    /// Throws SimulationError when a simulation fails; what was committed
    /// before it stays in the checkpoint and in getResult(). `onStart` (if
    /// set) is called before each simulation with its number and starting
    /// cycle count (progress).
    DriverResult run(bool resume = false,
                     const std::function<void(const StepRecord&, const SimulationView&)>& onStep = {},
                     const std::function<void(int simulation, double startCycles)>& onStart = {});

    /// What run() committed so far (earlier parts of a resumed run
    /// included): after a SimulationError, everything up to the failure.
    const DriverResult& getResult() const { return m_result; }

private:
    // One simulation's cycle as the inverse analysis saw it (steps 1-3) and
    // the cycles it is extrapolated over.
    struct SimulatedCycle {
        std::vector<SimTK::State> frames;
        CycleLoading loading;
        CycleWearRates rates;
        double cycles = 0;
    };
    /// Restores the committed damage, records and poses of the checkpoint
    /// into the field and m_result, after checking it is this run's.
    void resumeFromCheckpoint(DamageField& field);
    /// Steps 1-3 of the next simulation from `current`, and its interval.
    SimulatedCycle simulateNext(const DamageState& current, int simulation) const;
    /// Step 4: the damage after `cycle` (its cycles cut at the first wear
    /// through: `wornThrough`), with the probes inside it appended to m_result.
    DamageState calcNextDamage(const DamageState& current, SimulatedCycle& cycle, bool& wornThrough);
    /// The checkpoint after the last commit.
    void writeRunCheckpoint(const DamageField& field, long long evaluationsBefore) const;

    Rig& m_rig;
    DriverSettings m_settings;
    DriverResult m_result;
};

}  // namespace kneewear
