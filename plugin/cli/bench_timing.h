// Timing shared by the `kneewear bench` commands.
#pragma once

#include <chrono>
#include <vector>

#include "common/simbody.h"

namespace kneewear::cli {

/// Seconds of wall time since `since`.
inline double getSeconds(std::chrono::steady_clock::time_point since) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

/// Mean wall time (us) of one contact evaluation: set q[qIndex] + realize(Dynamics),
/// for at least `seconds` and 5 evaluations, q[qIndex] taking its value in
/// `s` plus each of `offsets` (m or rad) in turn, so every evaluation
/// recomputes the caches. Offsets within the contact's candidate margin
/// reuse its gathered candidates; three or more beyond it (a subtree keeps
/// two lists) gather them afresh at every evaluation.
inline double timeEvaluation(const SimTK::MultibodySystem& system, SimTK::State s, int qIndex,
                             const std::vector<double>& offsets, double seconds) {
    const auto start = std::chrono::steady_clock::now();
    const double q0 = s.getQ()[qIndex];
    long count = 0;
    do {
        for (size_t i = 0; i < 4 * offsets.size(); ++i, ++count) {
            s.updQ()[qIndex] = q0 + offsets[count % offsets.size()];
            system.realize(s, SimTK::Stage::Dynamics);
        }
    } while (getSeconds(start) < seconds || count < 5);
    return 1e6 * getSeconds(start) / count;
}

}  // namespace kneewear::cli
