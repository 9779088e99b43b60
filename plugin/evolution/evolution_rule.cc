#include "evolution/evolution_rule.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/root_finding.h"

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
    // Largest surface change relative to the current thickness, minus threshold.
    const auto excess = [&](double cycles) {
        const DamageState next = calcDamageCandidate(current, loading, cycles, laws, thickness);
        double worst = 0;
        for (int e = 0; e < n; ++e) {
            const double change = std::abs(next.getDamageDepth(e) - current.getDamageDepth(e));
            worst = std::max(worst, change / (thickness[e] - current.getDamageDepth(e)));
        }
        return worst - rule.threshold;
    };
    if (excess(remaining) <= 0) return remaining;
    RootOptions options;
    options.relTolerance = 1e-12;
    return findRoot(excess, 0, remaining, "findEvolutionInterval(variable step)", options);
}

}  // namespace kneewear
