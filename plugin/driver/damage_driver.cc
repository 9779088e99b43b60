#include "driver/damage_driver.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "common/input_error.h"
#include "numerics/root_finding.h"
#include "driver/checkpoint.h"

namespace kneewear {

namespace {

// A damage state that cannot be physically true (a law's constants outside
// its data, an overflow) ends the run as a failed simulation, not a result.
void checkDamageIsFinite(const DamageState& d) {
    for (int e = 0; e < d.getNumElements(); ++e)
        if (!std::isfinite(d.wearDepth[e]) || !std::isfinite(d.creepDepth[e]))
            throw std::runtime_error("element " + std::to_string(e) + "'s damage is not finite (wear " +
                                     std::to_string(d.wearDepth[e]) + " m, creep " + std::to_string(d.creepDepth[e]) +
                                     " m): check the wear and creep laws' constants");
}

// The elements pressed through what is left of the layer (d >= h, strain >= 1)
// at any frame: the insert is worn or crushed through and E2 no longer holds.
void checkPenetration(const ElasticFoundationContact& contact, const std::vector<SimTK::State>& frames,
                      const DamageField& field) {
    // numOverPenetrated counts elements; list the first five.
    const std::vector<double>& h = contact.getParameters().thickness;
    for (const SimTK::State& s : frames) {
        const ContactReport& r = contact.getContactReport(s);
        if (r.numOverPenetrated == 0) continue;
        std::ostringstream msg;
        msg << r.numOverPenetrated << " elements pressed through the layer at t = " << s.getTime() << " s:";
        int listed = 0;
        for (const ElementContact& c : r.proximity) {
            if (c.deflection < h[c.element] || listed == 5) continue;
            const SimTK::Vec3 p = contact.getLayerSurface().centroids[c.element] * 1e3;
            msg << " element " << c.element << " at (" << p[0] << ", " << p[1] << ", " << p[2] << ") mm, deflection "
                << c.deflection * 1e3 << " mm, damage " << field.getDamageDepths()[c.element] * 1e3 << " mm, thickness "
                << h[c.element] * 1e3 << " mm;";
            ++listed;
        }
        msg << " the insert is worn or crushed through there";
        throw std::runtime_error(msg.str());
    }
}

std::string describeCheckpoint(const std::string& path, int simulations) {
    if (path.empty()) return "no checkpoint was requested";
    if (simulations == 0) return "no simulation had completed, so there is no checkpoint";
    return "the last good checkpoint (after simulation " + std::to_string(simulations) + ") is " + path +
           "; fix the cause and run again with --resume (numerical settings such as run.frames_per_cycle, "
           "run.cycles_Mc and [evolution] may change, e.g. with --set)";
}

// Largest damage relative to the layer thickness, minus one: >= 0 where
// some element is worn (or crept) through.
double calcWearThroughExcess(const DamageState& state, const std::vector<double>& h) {
    double worst = -SimTK::Infinity;
    for (int e = 0; e < state.getNumElements(); ++e) worst = std::max(worst, state.getDamageDepth(e) / h[e]);
    return worst - 1;
}

// The worn-through elements (damage >= thickness), the first five listed.
std::string describeWornThrough(const DamageState& state, const std::vector<double>& h, const SurfaceMesh& layer) {
    std::ostringstream msg;
    int count = 0;
    for (int e = 0; e < state.getNumElements(); ++e) {
        if (state.getDamageDepth(e) < h[e]) continue;
        if (++count > 5) continue;
        const SimTK::Vec3 p = layer.centroids[e] * 1e3;
        msg << (count > 1 ? "; " : "") << "element " << e << " at (" << p[0] << ", " << p[1] << ", " << p[2]
            << ") mm, damage " << state.getDamageDepth(e) * 1e3 << " mm of " << h[e] * 1e3 << " mm";
    }
    return std::to_string(count) + (count == 1 ? " element: " : " elements (first five): ") + msg.str();
}

}  // namespace

SimulationError::SimulationError(int simulation, double startCycles, const std::string& cause,
                                 const std::string& checkpointPath)
    : std::runtime_error("simulation " + std::to_string(simulation) + " (from " +
                         std::to_string(startCycles / 1e6) + " Mc) failed: " + cause + ". " +
                         describeCheckpoint(checkpointPath, simulation - 1)),
      m_simulation(simulation) {}

WearThroughError::WearThroughError(int simulation, double cycles, const std::string& elements)
    : SimulationError(simulation, "the insert is worn through at " + std::to_string(cycles / 1e6) +
                                      " Mc (in simulation " + std::to_string(simulation) +
                                      "): damage reached the layer thickness at " + elements +
                                      ". The test ends there physically; results up to that cycle count are kept"),
      m_cycles(cycles) {}

DamageDriver::DamageDriver(Rig& rig, DriverSettings settings)
    : m_rig(rig), m_settings(std::move(settings)) {
    auto fail = [](const std::string& what) { throw std::invalid_argument("DamageDriver: " + what); };
    if (!(m_settings.totalCycles > 0 && std::isfinite(m_settings.totalCycles)))
        fail("totalCycles = " + std::to_string(m_settings.totalCycles) + "; expected > 0");
    if (m_settings.framesPerCycle < 1)
        fail("framesPerCycle = " + std::to_string(m_settings.framesPerCycle) + "; expected >= 1");
    if (!(m_settings.laws.wearFactor >= 0))
        fail("laws.wearFactor = " + std::to_string(m_settings.laws.wearFactor) +
             " m^3/(N m); expected >= 0");
    if (!(m_settings.detectionThreshold >= 0))
        fail("detectionThreshold = " + std::to_string(m_settings.detectionThreshold) + " m; expected >= 0");
    m_settings.evolution.validate();
}

void DamageDriver::resumeFromCheckpoint(DamageField& field) {
    const ElasticFoundationContact& contact = m_rig.getContact();
    const std::string& checkpointPath = m_settings.checkpointPath;
    Checkpoint c = readCheckpoint(checkpointPath,
                                  {field.getNumElements(), static_cast<int>(contact.getParameters().regions.names.size()) + 1,
                                   m_settings.totalCycles, contact.getParameters().thickness,
                                   contact.getLayerSurface().calcTotalArea()});
    if (!c.kneewearVersion.empty() && c.kneewearVersion != m_settings.kneewearVersion) {
        if (!m_settings.allowOtherVersion)
            throw InputError(checkpointPath,
                             "was written by kneewear " + c.kneewearVersion + ", this is kneewear " +
                                 m_settings.kneewearVersion,
                             "Results may differ between versions: resume with --resume-other-version to "
                             "continue it anyway (resume_changes records it), or start anew without --resume");
        c.resumeChanges = appendResumeChange(
            c.resumeChanges, c.state.simulations + 1,
            nlohmann::json{{"kneewear_version", {{"was", c.kneewearVersion}, {"now", m_settings.kneewearVersion}}}}.dump());
    }
    // Numerical settings may change from the next simulation on; anything
    // that changes what already ran may not.
    if (c.fingerprint != m_settings.fingerprint) {
        const std::string other = describeFingerprintDifference(c.fingerprint, m_settings.fingerprint);
        if (!other.empty())
            throw InputError(checkpointPath, "was written by a different run: " + other,
                             "Resume with the study and input files that wrote it (only run.cycles_Mc, "
                             "run.frames_per_cycle and [evolution] may change), "
                             "or run without --resume");
        const std::string changed = findResumableChanges(c.fingerprint, m_settings.fingerprint);
        if (changed != "{}") c.resumeChanges = appendResumeChange(c.resumeChanges, c.state.simulations + 1, changed);
    }
    field.commit(std::move(c.state));
    m_result.steps = std::move(c.steps);
    m_result.probes = std::move(c.probes);
    m_result.earlierWallSeconds = c.wallSeconds;
    m_result.resumeChanges = std::move(c.resumeChanges);
    m_result.runId = c.runId.empty() ? m_settings.runId : c.runId;
    m_result.earlierContactEvaluations = c.contactEvaluations;
    m_rig.setLastCyclePoses(std::move(c.lastCycle));
}

DamageDriver::SimulatedCycle DamageDriver::simulateNext(const DamageState& current, int simulation) const {
    const ElasticFoundationContact& contact = m_rig.getContact();
    SimulatedCycle cycle;
    try {
        const SimTK::State start = m_rig.findStaticPose();                                // 1 static
        cycle.frames = m_rig.simulateCycle(start, m_settings.framesPerCycle);              // 2 forward
        checkPenetration(contact, cycle.frames, m_rig.updDamageField());
        cycle.loading = calcCycleLoading(contact, cycle.frames, m_rig.getCycleDuration()); // 3 inverse
        cycle.rates = calcCycleWearRates(cycle.loading, m_settings.laws);  // a law may refuse this loading
        cycle.cycles = findEvolutionInterval(m_settings.evolution, current, cycle.loading, m_settings.laws,
                                             contact.getParameters().thickness, m_settings.totalCycles - current.cycles);
    } catch (const InputError&) {
        throw;
    } catch (const std::exception& e) {
        throw SimulationError(simulation, current.cycles, e.what(), m_settings.checkpointPath);
    }
    return cycle;
}

DamageState DamageDriver::calcNextDamage(const DamageState& current, SimulatedCycle& cycle, bool& wornThrough) {
    const ElasticFoundationContact& contact = m_rig.getContact();
    const std::vector<double>& thickness = contact.getParameters().thickness;
    const double remaining = m_settings.totalCycles - current.cycles;
    // Land exactly on the total rather than a round-off short of it.
    if (cycle.cycles >= remaining * (1 - 1e-12)) cycle.cycles = remaining;
    const auto candidate = [&](double n) {
        return calcDamageCandidate(current, cycle.loading, cycle.rates, n, m_settings.laws, thickness);
    };
    // Wearing through ends the test: stop at the first cycle count where
    // some element's damage reaches its thickness.
    const auto wearThroughExcess = [&](double n) { return calcWearThroughExcess(candidate(n), thickness); };
    wornThrough = false;
    if (wearThroughExcess(cycle.cycles) >= 0) {
        RootOptions options;
        options.relTolerance = 1e-12;
        cycle.cycles = findFirstCrossing(wearThroughExcess, 0, cycle.cycles, "wear-through cycle count", options)->above;
        wornThrough = true;
    }
    for (double probe : m_settings.probeCycles)
        if (probe > current.cycles && probe <= current.cycles + cycle.cycles)
            m_result.probes.push_back({probe, calcDamageMeasures(candidate(probe - current.cycles),
                                                                 contact.getLayerSurface(),
                                                                 contact.getParameters().regions,
                                                                 m_settings.detectionThreshold)});
    DamageState next = candidate(cycle.cycles);
    if (cycle.cycles == remaining) next.cycles = m_settings.totalCycles;
    ++next.simulations;
    checkDamageIsFinite(next);
    return next;
}

void DamageDriver::writeRunCheckpoint(const DamageField& field, long long evaluationsBefore) const {
    Checkpoint c;
    c.runId = m_result.runId;
    c.kneewearVersion = m_settings.kneewearVersion;
    c.contactEvaluations =
        m_result.earlierContactEvaluations + (m_rig.getContact().getNumEvaluations() - evaluationsBefore);
    c.fingerprint = m_settings.fingerprint;
    c.wallSeconds = m_result.earlierWallSeconds +
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - m_settings.startTime).count();
    c.state = field.getState();
    c.steps = m_result.steps;
    c.probes = m_result.probes;
    c.resumeChanges = m_result.resumeChanges;
    c.lastCycle = m_rig.getLastCyclePoses();
    writeCheckpoint(m_settings.checkpointPath, c);
}

DriverResult DamageDriver::run(bool resume,
                               const std::function<void(const StepRecord&, const SimulationView&)>& onStep,
                               const std::function<void(int, double)>& onStart) {
    const ElasticFoundationContact& contact = m_rig.getContact();
    const SurfaceMesh& layer = contact.getLayerSurface();
    const std::vector<double>& thickness = contact.getParameters().thickness;
    DamageField& field = m_rig.updDamageField();
    const std::string& checkpointPath = m_settings.checkpointPath;

    m_result = DriverResult();
    if (resume) {
        resumeFromCheckpoint(field);
    } else {
        m_rig.setLastCyclePoses({});  // a run starts afresh, whatever this rig ran before
        m_result.runId = m_settings.runId;
    }
    const long long evaluationsBefore = contact.getNumEvaluations();
    m_result.finalState = field.getState();

    std::vector<ContactReport> reports;
    while (field.getState().cycles < m_settings.totalCycles) {
        const DamageState& current = field.getState();
        const int simulation = current.simulations + 1;
        if (calcWearThroughExcess(current, thickness) >= 0)  // a resumed worn-through run
            throw WearThroughError(current.simulations, current.cycles,
                                   describeWornThrough(current, thickness, layer));
        if (current.simulations >= kMaxSimulations)
            throw SimulationError(simulation, current.cycles,
                                  "the run reached " + std::to_string(kMaxSimulations) +
                                      " simulations, the most one run may take (the evolution's steps are too short "
                                      "to reach the total; raise evolution.threshold_percent)",
                                  checkpointPath);
        if (onStart) onStart(simulation, current.cycles);
        SimulatedCycle cycle = simulateNext(current, simulation);
        // As the simulation saw them, for the callback. Assigned into the last
        // simulation's reports, whose storage fits: a fresh copy of every
        // frame's contact each simulation cost more page faults than anything else.
        if (onStep) {
            reports.resize(cycle.frames.size());
            for (size_t i = 0; i < cycle.frames.size(); ++i) reports[i] = contact.getContactReport(cycle.frames[i]);
        }
        bool wornThrough = false;
        DamageState next;
        StepRecord step;
        try {
            next = calcNextDamage(current, cycle, wornThrough);                                // 4 damage
            step = {next.simulations, current.cycles, cycle.cycles,
                    calcDamageMeasures(next, layer, contact.getParameters().regions, m_settings.detectionThreshold)};
        } catch (const SimulationError&) {
            throw;
        } catch (const std::exception& e) {  // a law's damage no root or bound can take: a stopped run
            throw SimulationError(simulation, current.cycles, e.what(), checkpointPath);
        }
        field.commit(std::move(next));                                                         // 5 evolution
        m_result.steps.push_back(step);
        m_result.finalState = field.getState();
        // The checkpoint last: a run killed before it redoes this simulation,
        // outputs included, instead of resuming with them half written.
        if (onStep) onStep(step, SimulationView{cycle.frames, reports, cycle.loading});
        if (!checkpointPath.empty()) writeRunCheckpoint(field, evaluationsBefore);
        if (wornThrough)
            throw WearThroughError(step.simulation, field.getState().cycles,
                                   describeWornThrough(field.getState(), thickness, layer));
    }
    return m_result;
}

}  // namespace kneewear
