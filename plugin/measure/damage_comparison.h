// Prediction against measurement, per condyle, as the method's paper
// compares them (its Table 2 and Fig. 8): damage depth (max) and area
// (elements deeper than the detection threshold) predicted and measured with
// the error in % of the measured, the damage volumes, where each maximum lies
// and how far apart they are, and the deviation (measured minus predicted
// depth) as an area-weighted RMS. Only elements the scan covers count, for
// both, so an unscanned rim does not favour either.
#pragma once

#include <vector>

#include "contact/contact_report.h"
#include "mesh/surface_mesh.h"

namespace kneewear {

struct RegionComparison {
    double predictedDepth = 0, measuredDepth = 0;      ///< m (max)
    double predictedArea = 0, measuredArea = 0;        ///< m^2 (over the threshold)
    double predictedVolume = 0, measuredVolume = 0;    ///< m^3 (sum depth x area)
    double depthErrorPercent = 0, areaErrorPercent = 0;  ///< (predicted - measured) / measured x 100
    SimTK::Vec3 predictedMaximum{0}, measuredMaximum{0};  ///< centroids of the deepest elements (m)
    double maximaDistance = 0;                         ///< m
    double deviationRms = 0;                           ///< m: sqrt(sum A (measured - predicted)^2 / sum A)
    int elementsCompared = 0;
};

/// Per region (regions.names order), then the total. `predicted` and
/// `measured` are depths per element (m); `hasData` marks the measured ones.
/// Throws std::invalid_argument for sizes that do not match the surface.
std::vector<RegionComparison> compareDamage(const SurfaceMesh& surface, const ContactRegions& regions,
                                            const std::vector<double>& predicted, const std::vector<double>& measured,
                                            const std::vector<char>& hasData, double detectionThreshold);

}  // namespace kneewear
