#include "evolution/evolution_rule.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "numerics/root_finding.h"

namespace kneewear {

void EvolutionRule::validate() const {
    if (method == Method::Fixed && !(interval > 0 && std::isfinite(interval)))
        throw std::invalid_argument("EvolutionRule: interval = " + std::to_string(interval) +
                                    " cycles; expected > 0");
    if (method == Method::Variable && !(threshold > 0 && threshold < 1))
        throw std::invalid_argument("EvolutionRule: threshold = " + std::to_string(threshold) +
                                    " (fraction of thickness); expected in (0, 1), e.g. 0.005 for 0.5 %");
}

EvolutionRule::Method parseEvolutionMethod(const std::string& text) {
    if (text == "none") return EvolutionRule::Method::None;
    if (text == "fixed") return EvolutionRule::Method::Fixed;
    if (text == "variable") return EvolutionRule::Method::Variable;
    throw std::invalid_argument("evolution method '" + text +
                                "' is not known; expected \"none\", \"fixed\" or \"variable\"");
}

const char* getName(EvolutionRule::Method method) {
    switch (method) {
    case EvolutionRule::Method::None: return "none";
    case EvolutionRule::Method::Fixed: return "fixed";
    case EvolutionRule::Method::Variable: return "variable";
    }
    return "?";
}

double findEvolutionInterval(const EvolutionRule& rule, const DamageState& current,
                             const CycleLoading& loading, const DamageLaws& laws,
                             const std::vector<double>& thickness, double remaining) {
    rule.validate();
    if (!(remaining > 0))
        throw std::invalid_argument("findEvolutionInterval(): remaining cycles " +
                                    std::to_string(remaining) + " must be > 0");
    switch (rule.method) {
    case EvolutionRule::Method::None: return remaining;
    case EvolutionRule::Method::Fixed: return std::min(rule.interval, remaining);
    case EvolutionRule::Method::Variable: break;
    }
    const int n = current.getNumElements();
    for (int e = 0; e < n; ++e)
        if (!(thickness[e] - current.getDamageDepth(e) > 0))
            throw std::domain_error("findEvolutionInterval(variable step): element " + std::to_string(e) +
                                    " has no layer left (thickness " + std::to_string(thickness[e]) +
                                    " m, damage " + std::to_string(current.getDamageDepth(e)) +
                                    " m); the insert is worn through there");
    // Largest surface change relative to the current thickness, minus the
    // threshold. Not monotone in N when creep recovers, so the step is its
    // first crossing, not any root.
    const CycleWearRates rates = calcCycleWearRates(loading, laws);
    const auto excess = [&](double cycles) {
        const DamageState next = calcDamageCandidate(current, loading, rates, cycles, laws, thickness);
        double worst = 0;
        for (int e = 0; e < n; ++e) {
            const double change = std::abs(next.getDamageDepth(e) - current.getDamageDepth(e));
            worst = std::max(worst, change / (thickness[e] - current.getDamageDepth(e)));
        }
        return worst - rule.threshold;
    };
    RootOptions options;
    options.relTolerance = 1e-12;
    const std::optional<RootBracket> first =
        findFirstCrossing(excess, 0, remaining, "findEvolutionInterval(variable step)", options);
    return first ? first->below : remaining;
}

int estimateRemainingSimulations(const EvolutionRule& rule, double previousCycles, double lastCycles,
                                 double remaining) {
    if (!(remaining > 0)) return 0;
    switch (rule.method) {
    case EvolutionRule::Method::None: return 0;
    case EvolutionRule::Method::Fixed: return static_cast<int>(std::ceil(remaining / rule.interval - 1e-9));
    case EvolutionRule::Method::Variable: break;
    }
    if (!(lastCycles > 0)) return 1;
    const double r = previousCycles > 0 ? std::clamp(lastCycles / previousCycles, 1.0, 10.0) : 2.0;
    const double m = r - 1 < 1e-6 ? remaining / lastCycles
                                  : std::log1p(remaining * (r - 1) / (lastCycles * r)) / std::log(r);
    return static_cast<int>(std::min(std::ceil(m - 1e-9), 1e6));
}

}  // namespace kneewear
