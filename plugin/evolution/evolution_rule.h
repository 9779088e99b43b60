// When to update the contact geometry (method.md section 5): how many cycles
// N_m one simulation's damage rate is extrapolated over.
//
//   none      N_m = the whole remaining total (one simulation)
//   fixed     N_m = min(interval, remaining)
//   variable  the N_m at which some element's surface change
//             |delta_wear increment + delta_creep increment| reaches
//             `threshold` times its current thickness h_e - delta_damage,e;
//             creep is nonlinear in N_m, so N_m is the root of
//             g(N) = max_e |change_e(N)| / (h_e - delta_e) - threshold,
//             found with TOMS 748 on [0, remaining]; never past the total.
#pragma once

#include <string>
#include <vector>

#include "damage/damage_analysis.h"

namespace kneewear {

struct EvolutionRule {
    enum class Method { None, Fixed, Variable };
    Method method = Method::Variable;
    double interval = 2.5e5;   ///< fixed step (cycles), > 0
    double threshold = 0.005;  ///< variable step, fraction of current thickness (0.005 = 0.5 %), in (0, 1)

    /// Throws std::invalid_argument naming the field, value and legal range.
    void validate() const;
};

/// "none", "fixed" or "variable". Throws std::invalid_argument otherwise.
EvolutionRule::Method parseEvolutionMethod(const std::string& text);
const char* getName(EvolutionRule::Method method);

/// N_m (cycles) for the next evolution step from `current` at the loading of
/// the last simulated cycle; at most `remainingCycles` (> 0).
double findEvolutionInterval(const EvolutionRule& rule, const DamageState& current,
                             const CycleLoading& loading, const DamageLaws& laws,
                             const std::vector<double>& thickness, double remainingCycles);

}  // namespace kneewear
