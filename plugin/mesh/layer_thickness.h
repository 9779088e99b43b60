// Undeformed layer thickness h per element of the deformable surface:
// a constant, or the distance along the inward normal to a backing surface
// (for an insert, its underside).
#pragma once

#include <optional>
#include <vector>

#include "mesh/surface_mesh.h"

namespace kneewear {

/// h_e = thickness (m) for every element. Throws InputError unless
/// thickness > 0 and finite.
std::vector<double> makeUniformThickness(const SurfaceMesh& layer, double thickness);

/// Options for measuring thickness against a backing surface.
struct BackingThicknessOptions {
    /// Longest distance searched along the inward normal (m).
    double maxDistance = 0.05;
    /// Thickness (m) for elements whose ray misses the backing surface. Unset
    /// (default): a miss is an error listing the elements.
    std::optional<double> fallbackThickness;
};

/// h_e = distance from element e's centroid along -n_e to the first hit on
/// `backing` (both meshes in the same frame, metres). Throws InputError
/// naming how many elements missed and where, unless a fallback is given.
std::vector<double> calcThicknessToBacking(const SurfaceMesh& layer, const SurfaceMesh& backing,
                                           const BackingThicknessOptions& options = {});

}  // namespace kneewear
