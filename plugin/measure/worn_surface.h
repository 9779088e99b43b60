// The insert's articular surface as a run leaves it, for overlaying on CAD
// and scans: each element's damage depth (wear, creep or both) taken off
// along the surface's original inward normal, the method's convention
// (docs/method.md section 8, assumption 2). Two rules:
//   - by vertex (the default, a closed surface): each vertex moves along its
//     inward normal (the area-weighted mean of its elements' original
//     normals) by the area-weighted mean of its elements' depths. On a flat
//     surface the volume taken off equals the damage volume sum_e A_e delta_e
//     exactly; a peak is rounded off (a vertex of the deepest element shares
//     it with shallower neighbours);
//   - by element: every element on three vertices of its own, moved by its
//     own depth along its own normal: each depth exactly, the surface torn at
//     edges where neighbours differ.
#pragma once

#include <string>
#include <vector>

#include "damage/damage_field.h"
#include "mesh/surface_mesh.h"

namespace kneewear {

enum class WornPart { Damage, Wear, Creep };

/// "damage", "wear" or "creep"; throws std::invalid_argument for another.
WornPart parseWornPart(const std::string& name);

/// Each element's depth (m) of `part` in `state`.
std::vector<double> getWornDepths(const DamageState& state, WornPart part);

/// The surface with each vertex moved by the by-vertex rule above.
/// Throws std::invalid_argument unless there is one depth per element.
SurfaceMesh calcWornSurfaceByVertex(const SurfaceMesh& surface, const std::vector<double>& depths);

/// The surface with each element moved by its own depth (the by-element rule).
SurfaceMesh calcWornSurfaceByElement(const SurfaceMesh& surface, const std::vector<double>& depths);

}  // namespace kneewear
