// Checkpoint of a damage run: the whole damage state and history after a
// simulation, so an interrupted run resumes to bit-identical results.
//
// Format (JSON, one object; doubles printed with 17 significant digits, so
// they read back exactly):
//   format       "kneewear-checkpoint"      version   1
//   fingerprint  string identifying the run (study, meshes, settings)
//   elements     number of layer elements
//   state        { cycles, simulations, wear_depth_m[], creep_depth_m[],
//                  pressure_cycle_sum_Pa_cycles[] }
//   steps[]      { simulation, start_cycles, cycles, measures[] }
//   probes[]     { cycles, measures[] }
//   measures[]   { wear_volume_m3, damage_volume_m3, wear_depth_m,
//                  damage_depth_m, wear_area_m2, damage_area_m2 } per region, then total
//   checksum     FNV-1a 64-bit of the object's dump without this field (hex)
// Written to a temporary file and renamed over the old one, so a crash
// leaves either the previous or the new checkpoint.
#pragma once

#include <string>

#include "driver/damage_driver.h"

namespace kneewear {

struct Checkpoint {
    std::string fingerprint;
    DamageState state;
    std::vector<StepRecord> steps;
    std::vector<ProbeRecord> probes;
};

/// Writes atomically. Throws InputError naming the path if it cannot.
void writeCheckpoint(const std::string& path, const Checkpoint& checkpoint);

/// Reads and verifies format, version, checksum and sizes. Throws InputError
/// naming the path and what is wrong.
Checkpoint readCheckpoint(const std::string& path);

}  // namespace kneewear
