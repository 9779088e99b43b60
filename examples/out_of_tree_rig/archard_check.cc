// The pin-on-disc rig through kneewear's library (DamageDriver): one
// simulation extrapolated over 1 Mc, its wear volume against Archard's
// closed form V = k N F 2 pi rbar (pin_on_disc.h). Exits 1 if they differ by
// more than 0.1 %.
#include <cmath>
#include <cstdio>

#include "driver/damage_driver.h"
#include "pin_on_disc.h"
#include "units/units.h"

int main() {
    const pin_on_disc::PinOnDiscSpec spec;
    pin_on_disc::PinOnDiscRig rig(spec);
    kneewear::DriverSettings settings;
    settings.laws.wearFactor = kneewear::wearFactorSiFromMm3PerNm(2.59e-7);
    settings.laws.creepEnabled = false;
    settings.evolution.method = kneewear::EvolutionRule::Method::None;
    settings.totalCycles = 1e6;
    settings.framesPerCycle = 8;
    const kneewear::DriverResult result = kneewear::DamageDriver(rig, settings).run();
    const double volume = result.steps.back().measures.back().wearVolume;
    const double closedForm =
        settings.laws.wearFactor * settings.totalCycles * spec.load * 2 * SimTK::Pi * spec.calcMeanRadius();
    std::printf("pin on disc, 1 Mc: wear volume %.6f mm^3, Archard closed form %.6f mm^3, ratio %.6f\n",
                volume * 1e9, closedForm * 1e9, volume / closedForm);
    return std::abs(volume / closedForm - 1) <= 1e-3 ? 0 : 1;
}
