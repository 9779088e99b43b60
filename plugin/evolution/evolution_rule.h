// When to update the contact geometry (docs/method.md section 5): how many cycles
// N_m one simulation's damage rate is extrapolated over.
//
//   none      N_m = the whole remaining total (one simulation)
//   fixed     N_m = min(interval, remaining)
//   variable  the N_m at which some element's surface change
//             |delta_wear increment + delta_creep increment| reaches
//             `threshold` times its current thickness h_e - delta_damage,e;
//             creep is nonlinear in N_m, so N_m is the root of
//             g(N) = max_e |change_e(N)| / (h_e - delta_e) - threshold:
//             its first crossing (g need not be monotone when creep
//             recovers), bracketed by geometric sampling and narrowed by
//             TOMS 748 (findFirstCrossing); never past the total.
#pragma once

#include <string>
#include <vector>

#include "damage/damage_analysis.h"

namespace kneewear {

/// The most simulations one run may take: a fixed-step study needing more is
/// refused as input, a variable-step run reaching it stops (partial results).
constexpr int kMaxSimulations = 100000;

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
/// the last simulated cycle; at most `remainingCycles` (> 0). Throws
/// std::domain_error (variable step) if an element has no layer left
/// (damage >= thickness): the driver stops a worn-through run before this.
double findEvolutionInterval(const EvolutionRule& rule, const DamageState& current,
                             const CycleLoading& loading, const DamageLaws& laws,
                             const std::vector<double>& thickness, double remainingCycles);

/// How many more simulations a run needs, for a progress estimate: none 0;
/// fixed ceil(remaining / interval); variable steps grow about
/// geometrically, so with ratio r = lastCycles / previousCycles (clamped to
/// [1, 10]; 2 before there are two steps, previousCycles <= 0) the count m
/// solves lastCycles (r + r^2 + ... + r^m) = remaining:
///     m = ceil( ln(1 + remaining (r - 1) / (lastCycles r)) / ln r ),
/// or remaining / lastCycles at r = 1. An estimate, not a bound.
int estimateRemainingSimulations(const EvolutionRule& rule, double previousCycles, double lastCycles,
                                 double remainingCycles);

}  // namespace kneewear
