// Predicted against measured kinematics: a run whose study gives the femur's
// measured pose in the insert (waveforms.femur_in_insert) writes, at every
// frame, its own kinematics (flexion_deg, ap_mm, ...) and the measured ones
// (measured_flexion_deg, ...); this compares them.
#pragma once

#include <nlohmann/json.hpp>

#include "io/waveforms.h"

namespace kneewear {

/// For each column X of a simulation's frames (simulation_NNN.csv) with a
/// measured_X beside it: {"X": {"rms": .., "max_abs": ..}} of X - measured_X
/// over the frames, in X's unit. Null when no column has a measured one.
nlohmann::json compareMeasuredKinematics(const WaveformTable& frames);

}  // namespace kneewear
