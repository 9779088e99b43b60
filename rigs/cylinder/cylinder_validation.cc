#include "cylinder/cylinder_validation.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <sstream>
#include <thread>

namespace kneewear {

CylinderWearInputs makeCylinderWearInputs(const CylinderOnPlateSpec& spec, double wearFactor) {
    return {spec.cylinderRadius,
            spec.plateWidth,
            spec.plateThickness,
            calcConfinedModulus(spec.material.youngsModulus, spec.material.poissonsRatio),
            spec.load,
            wearFactor,
            spec.calcSlidingDistancePerCycle()};
}

CylinderRun runCylinderCase(const EvolutionRule& rule, const CylinderSweepOptions& options) {
    CylinderOnPlateRig rig;
    DriverSettings settings;
    settings.laws.wearFactor = getCylinderValidationWearFactor();
    settings.laws.creepEnabled = false;
    settings.evolution = rule;
    settings.totalCycles = options.totalCycles;
    settings.framesPerCycle = options.framesPerCycle;
    settings.detectionThreshold = 0;  // any element with nonzero wear counts
    for (int i = 1; i <= options.numProbes; ++i)
        settings.probeCycles.push_back(options.totalCycles * i / options.numProbes);
    DamageDriver driver(rig, settings);

    CylinderRun run;
    run.rule = rule;
    run.result = driver.run();
    const CylinderWearInputs inputs = makeCylinderWearInputs(rig.getSpec(), settings.laws.wearFactor);
    double depth2 = 0, area2 = 0, volume2 = 0;
    for (const ProbeRecord& p : run.result.probes) {
        const CylinderWearSolution exact = calcCylinderWearClosedForm(inputs, p.cycles);
        const DamageMeasures& m = p.measures.back();
        const double dDepth = 100 * (m.wearDepth / exact.wearDepth - 1);
        const double dArea = 100 * (m.wearArea / exact.wearArea - 1);
        const double dVolume = 100 * (m.wearVolume / exact.wearVolume - 1);
        depth2 += dDepth * dDepth;
        area2 += dArea * dArea;
        volume2 += dVolume * dVolume;
        run.depthFinalPct = dDepth;
        run.areaFinalPct = dArea;
    }
    const double n = static_cast<double>(run.result.probes.size());
    run.depthRmsPct = std::sqrt(depth2 / n);
    run.areaRmsPct = std::sqrt(area2 / n);
    run.volumeRmsPct = std::sqrt(volume2 / n);
    const SurfaceMesh& plate = rig.getContact().getLayerSurface();
    for (int e = 0; e < plate.getNumElements(); ++e)
        run.profile.emplace_back(plate.centroids[e][0], run.result.finalState.wearDepth[e]);
    return run;
}

std::vector<CylinderRun> runCylinderSweep(const std::vector<EvolutionRule>& rules,
                                          const CylinderSweepOptions& options, int threads) {
    std::vector<CylinderRun> runs(rules.size());
    std::atomic<size_t> next{0};
    std::exception_ptr failure;
    std::mutex failureMutex;
    auto worker = [&] {
        for (size_t i; (i = next++) < rules.size();) {
            try {
                runs[i] = runCylinderCase(rules[i], options);
            } catch (...) {
                std::lock_guard<std::mutex> lock(failureMutex);
                if (!failure) failure = std::current_exception();
            }
        }
    };
    std::vector<std::thread> pool;
    for (int t = 0; t < std::max(1, threads); ++t) pool.emplace_back(worker);
    for (std::thread& t : pool) t.join();
    if (failure) std::rethrow_exception(failure);
    return runs;
}

std::string describeCriterion(const EvolutionRule& rule) {
    std::ostringstream s;
    if (rule.method == EvolutionRule::Method::Fixed) s << rule.interval / 1e6 << " Mc";
    else if (rule.method == EvolutionRule::Method::Variable) s << rule.threshold * 100 << " %";
    else s << "-";
    return s.str();
}

std::vector<std::string> findCylinderBoundsMissed(const CylinderRun& run) {
    std::vector<std::string> missed;
    const auto check = [&](double value, double bound, const std::string& what) {
        if (!(value <= bound)) {
            std::ostringstream msg;
            msg << what << " " << value << " % > " << bound << " %";
            missed.push_back(msg.str());
        }
    };
    check(run.volumeRmsPct, 0.01, "volume rms");
    const bool chosen = (run.rule.method == EvolutionRule::Method::Fixed && run.rule.interval <= 2.5e5) ||
                        (run.rule.method == EvolutionRule::Method::Variable && run.rule.threshold <= 0.005);
    if (chosen) {
        check(run.depthRmsPct, 5, "depth rms");
        check(run.areaRmsPct, 5, "area rms");
    }
    return missed;
}

}  // namespace kneewear
