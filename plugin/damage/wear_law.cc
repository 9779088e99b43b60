#include "damage/wear_law.h"

#include <cmath>
#include <stdexcept>

#include "damage/damage_analysis.h"

namespace kneewear {

std::vector<CrossShear> calcCrossShears(const CycleLoading& loading, CrossShearConvention convention) {
    const size_t n = loading.crossShear.size();
    std::vector<CrossShear> cs(n);
    for (size_t e = 0; e < n; ++e)
        cs[e] = convention == CrossShearConvention::DistanceSplit ? calcDistanceSplitCrossShear(loading.sliding[e])
                                                                  : calcCrossShear(loading.crossShear[e]);
    return cs;
}

namespace {

// k or C of each element from its cross-shear; a value that cannot be a
// rate stops the run instead of wearing the insert backwards.
std::vector<double> calcFactors(const LawCurve& curve, const CycleLoading& loading, CrossShearConvention convention,
                                const char* law) {
    const std::vector<CrossShear> crossShear = calcCrossShears(loading, convention);
    std::vector<double> factor(crossShear.size());
    for (size_t e = 0; e < factor.size(); ++e) {
        const double cs = crossShear[e].ratio;
        factor[e] = curve.calcValue(cs);
        if (!(std::isfinite(factor[e]) && factor[e] >= 0))
            throw std::domain_error(std::string(law) + ": the factor at CS = " + std::to_string(cs) + " (element " +
                                    std::to_string(e) + ") is " + std::to_string(factor[e]) + "; expected >= 0");
    }
    return factor;
}

}  // namespace

CrossShearArchardWear::CrossShearArchardWear(LawCurve k, std::optional<LawCurve> g, CrossShearConvention convention)
    : m_k(std::move(k)), m_g(std::move(g)), m_convention(convention) {
    m_k.validate("archard-cross-shear: k(CS)", 0, 0.5);
    // g is checked from 1 Pa to 1 GPa: a power law may diverge at p = 0, where no element is in contact.
    if (m_g) m_g->validate("archard-cross-shear: g(p)", 1, 1e9);
}

void CrossShearArchardWear::calcWearRates(const CycleLoading& loading, std::vector<double>& factor,
                                          std::vector<double>& integral) const {
    factor = calcFactors(m_k, loading, m_convention, "archard-cross-shear");
    if (!m_g) {
        integral = loading.archardIntegral;
        return;
    }
    integral.assign(factor.size(), 0.0);
    for (size_t e = 0; e < factor.size(); ++e)
        for (const SlidingStep& st : loading.sliding[e])
            integral[e] += m_g->calcValue(st.pressure) * st.pressure * st.distance;
}

CrossShearAreaWear::CrossShearAreaWear(LawCurve c, CrossShearConvention convention)
    : m_c(std::move(c)), m_convention(convention) {
    m_c.validate("area-cross-shear: C(CS)", 0, 0.5);
}

void CrossShearAreaWear::calcWearRates(const CycleLoading& loading, std::vector<double>& factor,
                                       std::vector<double>& integral) const {
    factor = calcFactors(m_c, loading, m_convention, "area-cross-shear");
    integral = loading.slidingDistance;
}

}  // namespace kneewear
