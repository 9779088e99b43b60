// The cylinder-on-plate validation (docs/method.md section 6): runs of the damage
// driver on the cylinder rig, scored against the closed form A1-A6.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "cylinder/cylinder_on_plate.h"
#include "cylinder/cylinder_on_plate_closed_form.h"
#include "driver/damage_driver.h"
#include "units/units.h"

namespace kneewear {

/// Closed-form inputs of the rig's case with wear factor k (m^3/(N m)).
CylinderWearInputs makeCylinderWearInputs(const CylinderOnPlateSpec& spec, double wearFactor);

/// Wear factor of the validation case, k = 1e-7 mm^3/(N m), in m^3/(N m).
inline double getCylinderValidationWearFactor() { return wearFactorSiFromMm3PerNm(1e-7); }

/// Run length and sampling of one cylinder validation run.
struct CylinderSweepOptions {
    double totalCycles = 5e6;
    int framesPerCycle = 4;  ///< every frame sees the same contact (axisymmetric)
    int numProbes = 5;       ///< errors at totalCycles * i / numProbes, i = 1..numProbes
};

/// One run of the sweep and its errors against the closed form (%).
struct CylinderRun {
    EvolutionRule rule;
    DriverResult result;
    double depthRmsPct = 0, areaRmsPct = 0, volumeRmsPct = 0;
    double depthFinalPct = 0, areaFinalPct = 0;
    std::vector<std::pair<double, double>> profile;  ///< (x m, wear depth m) per element at the end
};

CylinderRun runCylinderCase(const EvolutionRule& rule, const CylinderSweepOptions& options);
/// Runs the rules on `threads` threads (each run is independent).
std::vector<CylinderRun> runCylinderSweep(const std::vector<EvolutionRule>& rules,
                                          const CylinderSweepOptions& options, int threads);
/// The bounds a run of the sweep must meet (issue 3's acceptance, the
/// verdict of `kneewear validate cylinder`): wear volume within 0.01 % rms
/// of A1 for every criterion; depth and area within 5 % rms of A2/A3 for the
/// criteria the method chose (fixed <= 0.25 Mc, variable <= 0.5 %). Returns
/// the bounds missed, in words; empty when the run passes.
std::vector<std::string> findCylinderBoundsMissed(const CylinderRun& run);

/// "0.25 Mc", "0.5 %" or "-".
std::string describeCriterion(const EvolutionRule& rule);

}  // namespace kneewear
