#include "damage/creep.h"

#include <algorithm>
#include <utility>
#include <cmath>
#include <stdexcept>
#include <string>

namespace kneewear {

double calcCreepStrain(const LeePienkowskiCreep& law, double t, double pbar) {
    if (t <= 0) return 0;
    return std::max(0.0, law.c1 + law.c2 * std::log10(t / law.referenceTime)) * pbar;
}

void TabulatedCreep::validate() const {
    auto fail = [](const std::string& why) { throw std::invalid_argument("TabulatedCreep: " + why); };
    if (time.empty() || pressure.empty()) fail("needs at least one time and one pressure");
    for (const auto* axis : {&time, &pressure})
        for (size_t j = 0; j < axis->size(); ++j)
            if (!((*axis)[j] > 0 && std::isfinite((*axis)[j])) || (j > 0 && !((*axis)[j] > (*axis)[j - 1])))
                fail(std::string(axis == &time ? "times" : "pressures") + " must be finite, > 0 and increase; entry " +
                     std::to_string(j) + " is " + std::to_string((*axis)[j]));
    if (strain.size() != time.size()) fail(std::to_string(strain.size()) + " strain rows for " +
                                           std::to_string(time.size()) + " times");
    for (size_t j = 0; j < strain.size(); ++j) {
        if (strain[j].size() != pressure.size())
            fail("strain row " + std::to_string(j) + " has " + std::to_string(strain[j].size()) + " values for " +
                 std::to_string(pressure.size()) + " pressures");
        for (size_t k = 0; k < pressure.size(); ++k)
            if (!(strain[j][k] >= 0 && strain[j][k] < 1))
                fail("strain[" + std::to_string(j) + "][" + std::to_string(k) + "] = " + std::to_string(strain[j][k]) +
                     "; expected in [0, 1)");
    }
}

namespace {

// Position of x among ascending nodes: the interval's lower node j and the
// fraction u in it, extrapolating linearly past the ends (u < 0 or > 1).
std::pair<size_t, double> locate(const std::vector<double>& nodes, double x) {
    if (nodes.size() == 1) return {0, 0.0};
    size_t j = std::upper_bound(nodes.begin(), nodes.end(), x) - nodes.begin();
    j = std::clamp<size_t>(j, 1, nodes.size() - 1) - 1;
    return {j, (x - nodes[j]) / (nodes[j + 1] - nodes[j])};
}

}  // namespace

double calcCreepStrain(const TabulatedCreep& law, double t, double p) {
    if (!(t > 0) || !(p > 0)) return 0;
    // In time: log10-linear inside and after the table, proportional to t before it.
    const double timeScale = t < law.time.front() ? t / law.time.front() : 1;
    std::vector<double> logTime(law.time.size());
    for (size_t j = 0; j < logTime.size(); ++j) logTime[j] = std::log10(law.time[j]);
    const auto [j, u] = locate(logTime, std::log10(std::max(t, law.time.front())));
    // In pressure: linear inside, proportional to p outside.
    const double pClamped = std::clamp(p, law.pressure.front(), law.pressure.back());
    // (Named, not a structured binding: lambdas capture those only from C++20.)
    const std::pair<size_t, double> column = locate(law.pressure, pClamped);
    const size_t k = column.first;
    const double w = column.second;
    auto row = [&](size_t r) {
        const std::vector<double>& s = law.strain[r];
        return s.size() == 1 ? s[0] : s[k] + w * (s[k + 1] - s[k]);
    };
    const double atTime = law.time.size() == 1 ? row(0) : row(j) + u * (row(j + 1) - row(j));
    return std::max(0.0, atTime * timeScale * p / pClamped);
}

}  // namespace kneewear
