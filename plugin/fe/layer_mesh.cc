#include "fe/layer_mesh.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "mesh/layer_thickness.h"
#include "mesh/triangle_bvh.h"

namespace kneewear {

std::vector<double> calcDepthsToBacking(const SurfaceMesh& surface, const SurfaceMesh& backing) {
    const TriangleBvh bvh(backing);
    // A closed solid's exit faces, as calcThicknessToBacking takes them.
    const RayFacing facing = isClosedSurface(backing) ? RayFacing::Along : RayFacing::Any;
    const SimTK::Vec3 down(0, 0, -1);
    std::vector<double> depth(surface.vertices.size());
    std::string missed;
    int numMissed = 0;
    for (size_t v = 0; v < depth.size(); ++v) {
        RayHit hit;
        if (bvh.findFirstHit(surface.vertices[v], down, 1e-9, SimTK::Infinity, facing, -1, &hit)) {
            depth[v] = hit.t;
            continue;
        }
        if (++numMissed <= 20) missed += (missed.empty() ? "" : ", ") + std::to_string(v);
    }
    if (numMissed > 0)
        throw std::invalid_argument("calcDepthsToBacking: the line straight down from " + std::to_string(numMissed) +
                                    " vertices of the articular surface misses the backing (vertices " + missed +
                                    "): the surface overhangs it there");
    return depth;
}

LayerMesh extrudeLayer(const SurfaceMesh& surface, const std::vector<double>& depth, int layers, double grading) {
    const int V = static_cast<int>(surface.vertices.size());
    if (static_cast<int>(depth.size()) != V || layers < 1 || !(grading >= 1))
        throw std::invalid_argument("extrudeLayer: " + std::to_string(depth.size()) + " depths for " + std::to_string(V) +
                                    " vertices, " + std::to_string(layers) + " layers, grading " + std::to_string(grading) +
                                    "; expected one depth per vertex, at least one layer and a grading >= 1");
    LayerMesh mesh;
    mesh.numVertices = V;
    mesh.numLayers = layers;
    mesh.nodes.resize(static_cast<size_t>(V) * (layers + 1));
    for (int v = 0; v < V; ++v) {
        if (!(depth[v] > 0))
            throw std::invalid_argument("extrudeLayer: vertex " + std::to_string(v) + " has depth " +
                                        std::to_string(depth[v]) + " m to the backing; expected > 0");
        for (int k = 0; k <= layers; ++k)
            mesh.nodes[mesh.getNode(v, k)] = surface.vertices[v] - SimTK::Vec3(0, 0, depth[v] * std::pow(double(k) / layers, grading));
    }
    for (int e = 0; e < surface.getNumElements(); ++e) {
        const auto& t = surface.triangles[e];
        for (int k = 0; k < layers; ++k) {
            mesh.wedges.push_back({mesh.getNode(t[0], k), mesh.getNode(t[1], k), mesh.getNode(t[2], k),
                                   mesh.getNode(t[0], k + 1), mesh.getNode(t[1], k + 1), mesh.getNode(t[2], k + 1)});
            mesh.wedgeElement.push_back(e);
        }
    }
    return mesh;
}

std::vector<char> makeTraySupport(const LayerMesh& mesh, TraySupport support) {
    std::vector<char> held(3 * mesh.nodes.size(), 0);
    int farthest = 0;  // the backing node farthest from the first: the second in-plane hold
    const int first = mesh.getNode(0, mesh.numLayers);
    for (int v = 0; v < mesh.numVertices; ++v) {
        const int n = mesh.getNode(v, mesh.numLayers);
        held[3 * n + 2] = 1;
        if (support == TraySupport::Bonded) held[3 * n] = held[3 * n + 1] = 1;
        if ((mesh.nodes[n] - mesh.nodes[first]).normSqr() > (mesh.nodes[farthest] - mesh.nodes[first]).normSqr()) farthest = n;
    }
    if (support == TraySupport::Sliding) {
        held[3 * first] = held[3 * first + 1] = 1;
        // The second hold across the line between the two nodes, so it stops the turn about z.
        const SimTK::Vec3 d = mesh.nodes[farthest] - mesh.nodes[first];
        held[3 * farthest + (std::abs(d[0]) >= std::abs(d[1]) ? 1 : 0)] = 1;
    }
    return held;
}

}  // namespace kneewear
