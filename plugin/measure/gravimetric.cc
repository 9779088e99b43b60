#include "measure/gravimetric.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "common/input_error.h"
#include "io/waveforms.h"
#include "units/units.h"

namespace kneewear {

std::vector<WeighedWear> readWeighedWear(const std::string& path, double density) {
    const WaveformTable t = readWaveformTable(path);
    const std::vector<double>* cycles = t.findColumn("cycles_Mc");
    const std::vector<double>* mass = t.findColumn("mass_loss_mg");
    const std::vector<double>* volume = t.findColumn("volume_loss_mm3");
    const std::vector<double>* soak = t.findColumn("soak_correction_mg");
    if (!cycles) throw InputError(path, "has no column 'cycles_Mc'", "Give the cycles of each weighing in millions");
    if (!mass == !volume)
        throw InputError(path, mass ? "has both mass_loss_mg and volume_loss_mm3" : "has neither mass_loss_mg nor volume_loss_mm3",
                         "Give the weighed loss as one of them");
    if (soak && !mass) throw InputError(path, "has soak_correction_mg beside volume_loss_mm3", "Correct the mass, then give mass_loss_mg");
    std::map<double, std::vector<double>> byCycles;  // m^3 per insert
    for (size_t i = 0; i < cycles->size(); ++i) {
        if (!((*cycles)[i] >= 0)) throw InputError(t.locateRow(i), "cycles_Mc is negative", "Give cycles since the start");
        const double v = mass ? volumeFromMilligrams((*mass)[i] + (soak ? (*soak)[i] : 0.0), density)
                              : cubicMetresFromCubicMillimetres((*volume)[i]);
        byCycles[(*cycles)[i] * 1e6].push_back(v);
    }
    std::vector<WeighedWear> out;
    for (const auto& [c, v] : byCycles) {
        WeighedWear w{c, 0, 0, static_cast<int>(v.size())};
        for (double x : v) w.meanVolume += x / v.size();
        for (double x : v) w.sdVolume += v.size() > 1 ? (x - w.meanVolume) * (x - w.meanVolume) / (v.size() - 1) : 0.0;
        w.sdVolume = std::sqrt(w.sdVolume);
        out.push_back(w);
    }
    return out;
}

}  // namespace kneewear
