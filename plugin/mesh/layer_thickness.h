// Undeformed layer thickness h per element of the deformable surface:
// a constant, or the distance along the inward normal to a backing surface
// (for an insert, its underside).
//
// The backing may be what an implant maker ships: the insert's underside as
// an open surface, or the closed insert solid (articular surface, sides and
// underside). In a closed solid the layer's own faces are part of the
// backing, so a ray from an element would stop at once on the face it starts
// from; there the ray's first exit from the solid counts (a face whose
// outward normal points along the ray), never an entry.
#pragma once

#include <optional>
#include <string>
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
    /// Floor (m): thinner elements are raised to it, with a warning that
    /// counts them. 0: no floor.
    double minThickness = 0;
    /// Ceiling (m): thicker elements are lowered to it, with a warning that
    /// counts them (OpenSim JAM's max_thickness). Infinity: none.
    double maxThickness = SimTK::Infinity;
};

/// True when every edge of `mesh` is shared by exactly two triangles (the
/// boundary of a solid).
bool isClosedSurface(const SurfaceMesh& mesh);

/// h_e = distance from element e's centroid along -n_e to the first hit on
/// `backing` (both meshes in the same frame, metres): any face of an open
/// backing, an exit face of a closed one. Throws InputError naming how many
/// elements missed and where, unless a fallback is given. Appends to
/// `warnings` how many misses took the fallback, how many elements the floor
/// raised or the ceiling lowered, and when over 1 % of the elements are under a tenth of the median
/// thickness (implausibly thin: rays grazing a rim, or a backing that cuts
/// the layer), and how many are thicker than 1.25 times the two surfaces'
/// height along z (rays along steeply tilted normals). A layer wound inside
/// out (its rays find the backing along their normals) is an InputError
/// saying so.
std::vector<double> calcThicknessToBacking(const SurfaceMesh& layer, const SurfaceMesh& backing,
                                           const BackingThicknessOptions& options = {},
                                           std::vector<std::string>* warnings = nullptr);

}  // namespace kneewear
