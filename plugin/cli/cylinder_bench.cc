// Wall time of one 5 Mc cylinder-on-plate run (0.5 % variable step) and of
// one fixed 0.25 Mc run, single-threaded, each the best of `repeats`.
#include <chrono>
#include <iomanip>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cylinder/cylinder_validation.h"

namespace kneewear::cli {

int runCylinderBench(bool json, int repeats, std::ostream& out) {
    const std::vector<EvolutionRule> rules = {{EvolutionRule::Method::Variable, 0, 0.005},
                                              {EvolutionRule::Method::Fixed, 2.5e5, 0}};
    if (!json)
        out << "kneewear bench cylinder: one 5 Mc cylinder-on-plate run, 4 frames per cycle, 1 thread, best of "
            << repeats << '\n'
            << std::left << std::setw(10) << "method" << std::setw(11) << "criterion" << std::right
            << std::setw(12) << "simulations" << std::setw(12) << "seconds" << '\n';
    for (const EvolutionRule& rule : rules) {
        double best = 1e300;
        size_t simulations = 0;
        for (int i = 0; i < repeats; ++i) {
            const auto start = std::chrono::steady_clock::now();
            simulations = runCylinderCase(rule, CylinderSweepOptions{}).result.steps.size();
            best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        }
        if (json)
            out << nlohmann::json{{"method", getName(rule.method)},
                                  {"criterion", describeCriterion(rule)},
                                  {"simulations", simulations},
                                  {"seconds", best}}
                       .dump()
                << '\n';
        else
            out << std::left << std::setw(10) << getName(rule.method) << std::setw(11)
                << describeCriterion(rule) << std::right << std::setw(12) << simulations
                << std::setw(12) << std::setprecision(3) << best << '\n';
    }
    return 0;
}

}  // namespace kneewear::cli
