#include "driver/damage_driver.h"

#include <cmath>
#include <stdexcept>

#include "common/input_error.h"
#include "io/checkpoint.h"

namespace kneewear {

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
        const SimTK::State start = m_rig.findStaticPose();                              // 1 static
        const std::vector<SimTK::State> frames =
            m_rig.simulateCycle(start, m_settings.framesPerCycle);                       // 2 forward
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
        if (!m_settings.checkpointPath.empty())
            writeCheckpoint(m_settings.checkpointPath,
                            {m_settings.fingerprint, field.getState(), result.steps, result.probes});
        if (onStep) onStep(step, SimulationView{frames, reports, loading});
    }
    result.finalState = field.getState();
    return result;
}

}  // namespace kneewear
