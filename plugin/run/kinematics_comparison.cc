#include "run/kinematics_comparison.h"

#include <algorithm>
#include <cmath>

namespace kneewear {

nlohmann::json compareMeasuredKinematics(const WaveformTable& frames) {
    nlohmann::json out;
    const std::vector<std::string>& names = frames.columns;
    for (size_t m = 0; m < names.size(); ++m) {
        const std::string prefix = "measured_";
        if (names[m].rfind(prefix, 0) != 0) continue;
        const std::string predicted = names[m].substr(prefix.size());
        if (!frames.findColumn(predicted)) continue;
        const std::vector<double>& p = *frames.findColumn(predicted);
        const std::vector<double>& q = frames.data[m];
        double sumSquares = 0, maxAbs = 0;
        for (size_t i = 0; i < p.size(); ++i) {
            sumSquares += (p[i] - q[i]) * (p[i] - q[i]);
            maxAbs = std::max(maxAbs, std::abs(p[i] - q[i]));
        }
        out[predicted] = {{"rms", p.empty() ? 0.0 : std::sqrt(sumSquares / p.size())}, {"max_abs", maxAbs}};
    }
    return out;
}

}  // namespace kneewear
