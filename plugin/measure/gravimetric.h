// Weighed wear of simulator-tested inserts (ISO 14243-2 gravimetry): a CSV
// with cycles_Mc and mass_loss_mg or volume_loss_mm3 per weighing, an
// optional insert column (several inserts: mean and SD per weighing) and an
// optional soak_correction_mg (the soak control's fluid uptake over the same
// interval, added to the measured loss as the standard corrects it). Mass
// becomes volume by the polyethylene's density.
#pragma once

#include <string>
#include <vector>

namespace kneewear {

struct WeighedWear {
    double cycles = 0;      ///< cycles at the weighing
    double meanVolume = 0;  ///< m^3, mean over the inserts weighed then
    double sdVolume = 0;    ///< m^3, their sample SD (0 for one insert)
    int inserts = 0;
};

/// The file's weighings, by cycles (equal cycles_Mc rows are one weighing of
/// several inserts). `density` (kg/m^3) converts mass. Throws InputError
/// naming the file and column for a missing column, both loss columns, or a
/// negative cycle count.
std::vector<WeighedWear> readWeighedWear(const std::string& path, double density);

}  // namespace kneewear
