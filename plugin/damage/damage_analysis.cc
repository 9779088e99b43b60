#include "damage/damage_analysis.h"

#include "contact/elastic_foundation_contact.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "damage/archard_wear.h"

namespace kneewear {

CycleLoading calcCycleLoading(const ElasticFoundationContact& contact,
                              const std::vector<SimTK::State>& frames, double cycleDuration) {
    if (frames.empty() || !(cycleDuration > 0))
        throw std::invalid_argument("calcCycleLoading(): need >= 1 frame and a cycle duration > 0 s; got " +
                                    std::to_string(frames.size()) + " frames, " +
                                    std::to_string(cycleDuration) + " s");
    const int n = contact.getNumElements();
    CycleLoading loading;
    loading.cycleDuration = cycleDuration;
    loading.archardIntegral.assign(n, 0.0);
    loading.meanPressure.assign(n, 0.0);
    loading.crossShear.assign(n, {});
    loading.slidingDistance.assign(n, 0.0);
    loading.sliding.assign(n, {});
    const std::vector<SimTK::UnitVec3>& normals = contact.getLayerSurface().normals;
    const double dt = cycleDuration / frames.size();
    for (const SimTK::State& s : frames)
        for (const ElementContact& c : contact.getContactReport(s).proximity) {
            if (!c.isInContact()) continue;
            const double speed = c.slipVelocityInB.norm(), work = c.pressure * speed * dt;
            loading.archardIntegral[c.element] += work;
            loading.meanPressure[c.element] += c.pressure / frames.size();
            loading.slidingDistance[c.element] += speed * dt;
            const auto [e1, e2] = calcTangentBasis(normals[c.element]);
            const double v1 = ~e1 * c.slipVelocityInB, v2 = ~e2 * c.slipVelocityInB, vt = std::hypot(v1, v2);
            loading.crossShear[c.element].add(work, v1, v2);
            loading.sliding[c.element].push_back(
                {c.pressure, speed * dt, vt > 0 ? v1 / vt : 0.0, vt > 0 ? v2 / vt : 0.0});
        }
    return loading;
}

std::pair<SimTK::UnitVec3, SimTK::UnitVec3> calcTangentBasis(const SimTK::UnitVec3& n) {
    const SimTK::Vec3 axis = std::abs(n[0]) < 0.9 ? SimTK::Vec3(1, 0, 0) : SimTK::Vec3(0, 1, 0);
    const SimTK::UnitVec3 e1(axis - (~axis * n) * n);
    return {e1, SimTK::UnitVec3(n % e1)};
}

CycleWearRates calcCycleWearRates(const CycleLoading& loading, const DamageLaws& laws) {
    CycleWearRates rates;
    if (laws.wearLaw) laws.wearLaw->calcWearRates(loading, rates.factor, rates.integral);
    return rates;
}

DamageState calcDamageCandidate(const DamageState& current, const CycleLoading& loading,
                                double cycles, const DamageLaws& laws,
                                const std::vector<double>& thickness) {
    return calcDamageCandidate(current, loading, calcCycleWearRates(loading, laws), cycles, laws, thickness);
}

DamageState calcDamageCandidate(const DamageState& current, const CycleLoading& loading,
                                const CycleWearRates& rates, double cycles, const DamageLaws& laws,
                                const std::vector<double>& thickness) {
    const int n = current.getNumElements();
    const size_t rateCount = laws.wearLaw ? n : 0;
    if (!(cycles >= 0) || static_cast<int>(loading.archardIntegral.size()) != n ||
        static_cast<int>(thickness.size()) != n || rates.factor.size() != rateCount ||
        rates.integral.size() != rateCount)
        throw std::invalid_argument("calcDamageCandidate(): cycles = " + std::to_string(cycles) +
                                    " (expected >= 0), " +
                                    std::to_string(loading.archardIntegral.size()) +
                                    " loadings, " + std::to_string(rates.factor.size()) + " wear rates and " +
                                    std::to_string(thickness.size()) + " thicknesses for " + std::to_string(n) +
                                    " elements (wear rates expected: " + std::to_string(rateCount) + ")");
    DamageState next = current;
    next.cycles = current.cycles + cycles;
    const double totalTime = loading.cycleDuration * next.cycles;
    for (int e = 0; e < n; ++e) {
        next.wearDepth[e] += laws.wearLaw ? rates.factor[e] * (cycles * rates.integral[e])
                                          : calcArchardWearDepth(laws.wearFactor, cycles * loading.archardIntegral[e]);
        next.pressureCycleSum[e] += cycles * loading.meanPressure[e];
        next.creepDepth[e] =
            laws.creepEnabled && next.cycles > 0
                ? calcCreepStrain(laws, totalTime, next.pressureCycleSum[e] / next.cycles) * thickness[e]
                : 0.0;
    }
    return next;
}

double calcCreepStrain(const DamageLaws& laws, double totalTime, double meanPressure) {
    return laws.creepTable ? calcCreepStrain(*laws.creepTable, totalTime, meanPressure)
                           : calcCreepStrain(laws.creep, totalTime, meanPressure);
}

CrossShearConvention getCrossShearConvention(const DamageLaws& laws) {
    return laws.wearLaw ? laws.wearLaw->getCrossShearConvention() : CrossShearConvention::WorkWeightedTensor;
}

std::vector<CycleSlidingSummary> calcCycleSlidingSummaries(const CycleLoading& loading, const ContactRegions& regions,
                                                           const std::vector<CrossShear>& cs) {
    std::vector<CycleSlidingSummary> out(regions.names.size() + 1);
    std::vector<double> work(out.size(), 0.0);
    for (size_t e = 0; e < cs.size(); ++e) {
        const double w = loading.archardIntegral[e];
        for (size_t r : {static_cast<size_t>(regions.labels[e]), out.size() - 1}) {
            work[r] += w;
            out[r].crossShear += w * cs[e].ratio;
            out[r].slidingDistance += w * loading.slidingDistance[e];
        }
    }
    for (size_t r = 0; r < out.size(); ++r)
        if (work[r] > 0) out[r].crossShear /= work[r], out[r].slidingDistance /= work[r];
    return out;
}

std::vector<DamageMeasures> calcDamageMeasures(const DamageState& state, const SurfaceMesh& layer,
                                               const ContactRegions& regions,
                                               double detectionThreshold) {
    std::vector<DamageMeasures> m(regions.names.size() + 1);
    for (int e = 0; e < state.getNumElements(); ++e) {
        const double wear = state.wearDepth[e], damage = state.getDamageDepth(e), A = layer.areas[e];
        for (DamageMeasures* r : {&m[regions.labels[e]], &m.back()}) {
            r->wearVolume += wear * A;
            r->damageVolume += damage * A;
            r->wearDepth = std::max(r->wearDepth, wear);
            r->damageDepth = std::max(r->damageDepth, damage);
            if (wear > detectionThreshold) r->wearArea += A;
            if (damage > detectionThreshold) r->damageArea += A;
        }
    }
    return m;
}

}  // namespace kneewear
