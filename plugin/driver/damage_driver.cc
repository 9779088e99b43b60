#include "driver/damage_driver.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "common/input_error.h"
#include "io/checkpoint.h"

namespace kneewear {

namespace {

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
           "; fix the cause and run again with --resume";
}

}  // namespace

SimulationError::SimulationError(int simulation, double startCycles, const std::string& cause,
                                 const std::string& checkpointPath)
    : std::runtime_error("simulation " + std::to_string(simulation) + " (from " +
                         std::to_string(startCycles / 1e6) + " Mc) failed: " + cause + ". " +
                         describeCheckpoint(checkpointPath, simulation - 1)),
      m_simulation(simulation) {}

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

DriverResult DamageDriver::run(bool resume,
                               const std::function<void(const StepRecord&, const SimulationView&)>& onStep) {
    const ElasticFoundationContact& contact = m_rig.getContact();
    const SurfaceMesh& layer = contact.getLayerSurface();
    const ContactRegions& regions = contact.getParameters().regions;
    const std::vector<double>& thickness = contact.getParameters().thickness;
    DamageField& field = m_rig.updDamageField();
    const double total = m_settings.totalCycles;

    DriverResult result;
    if (resume) {
        Checkpoint c = readCheckpoint(m_settings.checkpointPath);
        if (c.fingerprint != m_settings.fingerprint)
            throw InputError(m_settings.checkpointPath,
                             "was written by a different run (fingerprint '" + c.fingerprint +
                                 "', this run '" + m_settings.fingerprint + "')",
                             "Resume with the study that wrote it, or run without --resume");
        if (c.state.getNumElements() != field.getNumElements())
            throw InputError(m_settings.checkpointPath,
                             "has " + std::to_string(c.state.getNumElements()) +
                                 " elements; this run's layer has " + std::to_string(field.getNumElements()),
                             "Resume with the meshes that wrote it");
        field.commit(std::move(c.state));
        result.steps = std::move(c.steps);
        result.probes = std::move(c.probes);
    }

    while (field.getState().cycles < total) {
        const DamageState& current = field.getState();
        std::vector<SimTK::State> frames;
        try {
            const SimTK::State start = m_rig.findStaticPose();                          // 1 static
            frames = m_rig.simulateCycle(start, m_settings.framesPerCycle);              // 2 forward
            checkPenetration(contact, frames, field);
        } catch (const InputError&) {
            throw;
        } catch (const std::exception& e) {
            throw SimulationError(current.simulations + 1, current.cycles, e.what(), m_settings.checkpointPath);
        }
        const CycleLoading loading =
            calcCycleLoading(contact, frames, m_rig.getCycleDuration());                 // 3 inverse
        std::vector<ContactReport> reports;  // as the simulation saw them, for the callback
        if (onStep)
            for (const SimTK::State& s : frames) reports.push_back(contact.getContactReport(s));
        const double remaining = total - current.cycles;
        double cycles = findEvolutionInterval(m_settings.evolution, current, loading,
                                              m_settings.laws, thickness, remaining);
        // Land exactly on the total rather than a round-off short of it.
        if (cycles >= remaining * (1 - 1e-12)) cycles = remaining;

        for (double probe : m_settings.probeCycles)                                      // 4 damage
            if (probe > current.cycles && probe <= current.cycles + cycles)
                result.probes.push_back(
                    {probe, calcDamageMeasures(calcDamageCandidate(current, loading, probe - current.cycles,
                                                                   m_settings.laws, thickness),
                                               layer, regions, m_settings.detectionThreshold)});
        DamageState next = calcDamageCandidate(current, loading, cycles, m_settings.laws, thickness);
        if (cycles == remaining) next.cycles = total;
        ++next.simulations;
        StepRecord step{next.simulations, current.cycles, cycles,
                        calcDamageMeasures(next, layer, regions, m_settings.detectionThreshold)};
        field.commit(std::move(next));                                                   // 5 evolution
        result.steps.push_back(step);
        // The checkpoint last: a run killed before it redoes this simulation,
        // outputs included, instead of resuming with them half written.
        if (onStep) onStep(step, SimulationView{frames, reports, loading});
        if (!m_settings.checkpointPath.empty())
            writeCheckpoint(m_settings.checkpointPath,
                            {m_settings.fingerprint, field.getState(), result.steps, result.probes});
    }
    result.finalState = field.getState();
    return result;
}

}  // namespace kneewear
