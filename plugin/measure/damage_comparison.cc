#include "measure/damage_comparison.h"

#include <cmath>
#include <stdexcept>

namespace kneewear {

std::vector<RegionComparison> compareDamage(const SurfaceMesh& surface, const ContactRegions& regions,
                                            const std::vector<double>& predicted, const std::vector<double>& measured,
                                            const std::vector<char>& hasData, double detectionThreshold) {
    const size_t n = surface.triangles.size();
    if (predicted.size() != n || measured.size() != n || hasData.size() != n || regions.labels.size() != n)
        throw std::invalid_argument("compareDamage: " + std::to_string(n) + " elements, but " +
                                    std::to_string(predicted.size()) + " predicted and " +
                                    std::to_string(measured.size()) + " measured depths");
    std::vector<RegionComparison> out(regions.names.size() + 1);
    std::vector<double> area(out.size(), 0.0), squares(out.size(), 0.0);
    for (size_t e = 0; e < n; ++e) {
        if (!hasData[e]) continue;
        const double A = surface.areas[e], p = predicted[e], m = measured[e];
        for (const size_t k : {static_cast<size_t>(regions.labels[e]), regions.names.size()}) {
            RegionComparison& r = out[k];
            if (r.elementsCompared == 0 || p > r.predictedDepth) r.predictedDepth = p, r.predictedMaximum = surface.centroids[e];
            if (r.elementsCompared == 0 || m > r.measuredDepth) r.measuredDepth = m, r.measuredMaximum = surface.centroids[e];
            if (p > detectionThreshold) r.predictedArea += A;
            if (m > detectionThreshold) r.measuredArea += A;
            r.predictedVolume += p * A;
            r.measuredVolume += m * A;
            area[k] += A;
            squares[k] += A * (m - p) * (m - p);
            ++r.elementsCompared;
        }
    }
    const auto percent = [](double p, double m) { return m != 0 ? 100 * (p - m) / m : 0.0; };
    for (size_t k = 0; k < out.size(); ++k) {
        RegionComparison& r = out[k];
        r.depthErrorPercent = percent(r.predictedDepth, r.measuredDepth);
        r.areaErrorPercent = percent(r.predictedArea, r.measuredArea);
        r.maximaDistance = (r.predictedMaximum - r.measuredMaximum).norm();
        r.deviationRms = area[k] > 0 ? std::sqrt(squares[k] / area[k]) : 0.0;
    }
    return out;
}

}  // namespace kneewear
