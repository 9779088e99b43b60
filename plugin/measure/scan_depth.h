// Damage measured from an aligned scan as kneewear predicts it: for each
// reference element, the depth along its original inward normal (positive:
// material lost) of the scanned surface, averaged over the element's
// footprint by a least-squares plane through the scan points over it (those
// whose projection falls inside the element; where the scan is too sparse
// for that, those within a disc about the centroid), evaluated on the normal
// through the centroid. The element's own footprint keeps a ridge's other
// flank out of the fit. One ray per element would
// turn the scan's scatter into false damage at the 0.01 mm detection
// threshold; the plane averages it down by the square root of the points.
#pragma once

#include <vector>

#include "common/simbody.h"
#include "mesh/surface_mesh.h"

namespace kneewear {

struct DepthOptions {
    /// m: the disc's radius about the centroid where fewer than minPoints
    /// fall inside the element, at least the element's circumradius (0: 1.5
    /// times the scan's median point spacing).
    double footprintRadius = 0;
    double maxNormalDistance = 3e-3;  ///< m: farther points are other surfaces
    int minPoints = 3;                ///< fewer over an element: no data
};

struct ScanDepths {
    std::vector<double> depth;     ///< m per element (0 where there is no data)
    std::vector<char> hasData;     ///< per element
    std::vector<int> numPoints;    ///< scan points in each footprint
    double footprintRadius = 0;    ///< m, as used
};

/// Depths of `alignedScan` (m, in the reference's frame) under `reference`.
/// An element has no data with too few points over it or when they lie to
/// one side (their mean offset across the surface over half the footprint
/// radius: the scan's edge).
ScanDepths calcScanDepths(const SurfaceMesh& reference, const std::vector<SimTK::Vec3>& alignedScan,
                          const DepthOptions& options = {});

}  // namespace kneewear
