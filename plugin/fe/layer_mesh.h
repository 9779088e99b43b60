// The insert layer as a solid: the articular surface extruded down to the
// backing in K layers of linear wedges (6-node pentahedra), no external
// mesher. Every vertex goes straight down the insert's -z to where that line
// leaves the backing (an open underside, or the closed solid's exit face,
// as the thickness rays find it): vertical columns fill the solid between
// the two surfaces exactly and never cross, where rays along the tilted
// normals do (the default insert's eminence: 34 elements).
#pragma once

#include <array>
#include <vector>

#include "common/simbody.h"
#include "mesh/surface_mesh.h"

namespace kneewear {

struct LayerMesh {
    std::vector<SimTK::Vec3> nodes;           ///< m; node k * V + v is vertex v at depth k / K
    std::vector<std::array<int, 6>> wedges;   ///< top triangle (the surface's order), then the one below it
    std::vector<int> wedgeElement;            ///< the articular element each wedge lies under
    int numVertices = 0, numLayers = 0;

    /// The node of surface vertex v at layer k (0: the articular surface, K: the backing).
    int getNode(int vertex, int layer) const { return layer * numVertices + vertex; }
};

/// Each vertex's depth (m) straight down -z to the backing. Throws
/// std::invalid_argument naming the vertices (up to 20) whose line misses it.
std::vector<double> calcDepthsToBacking(const SurfaceMesh& surface, const SurfaceMesh& backing);

/// Extrudes `surface` (m) down -z by `depth` (m, per vertex, > 0) in
/// `layers` layers, node k at depth (k / K)^grading of the column's (1:
/// even layers; > 1: thinner layers at the surface, where the stresses
/// change fastest). Throws std::invalid_argument for a depth that is not
/// positive (naming the vertex) or a grading below 1.
LayerMesh extrudeLayer(const SurfaceMesh& surface, const std::vector<double>& depth, int layers, double grading = 1);

/// How the backing sits on the tibial tray: bonded (every dof of its nodes
/// held) or sliding without friction (only z held, plus the fewest holds that
/// stop the in-plane rigid motion: x and y of one backing node, y of another;
/// their reactions carry whatever in-plane load the surface's contact has).
enum class TraySupport { Bonded, Sliding };

/// Per dof (3 per node), 1 where `support` holds it; everything else free.
std::vector<char> makeTraySupport(const LayerMesh& mesh, TraySupport support);

}  // namespace kneewear
