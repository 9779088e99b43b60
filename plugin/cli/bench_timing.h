// Timing shared by the `kneewear bench` commands.
#pragma once

#include <chrono>

#include "common/simbody.h"

namespace kneewear::cli {

/// Seconds of wall time since `since`.
inline double getSeconds(std::chrono::steady_clock::time_point since) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

/// Mean wall time (us) of one contact evaluation: set q[qIndex] + realize(Dynamics),
/// for at least `seconds` and 5 evaluations. q[qIndex] alternates between its
/// value in `s` and that plus `dq`, so every evaluation recomputes the caches.
inline double timeEvaluation(const SimTK::MultibodySystem& system, SimTK::State s, int qIndex, double dq,
                             double seconds) {
    const auto start = std::chrono::steady_clock::now();
    const double q0 = s.getQ()[qIndex];
    long count = 0;
    do {
        for (int i = 0; i < 4; ++i, ++count) {
            s.updQ()[qIndex] = q0 + (count % 2) * dq;
            system.realize(s, SimTK::Stage::Dynamics);
        }
    } while (getSeconds(start) < seconds || count < 5);
    return 1e6 * getSeconds(start) / count;
}

}  // namespace kneewear::cli
