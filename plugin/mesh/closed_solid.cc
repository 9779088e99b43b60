#include "mesh/closed_solid.h"

#include <map>
#include <stdexcept>
#include <string>

namespace kneewear {

std::vector<SimTK::UnitVec3> calcVertexNormals(const SurfaceMesh& surface) {
    std::vector<SimTK::Vec3> sum(surface.vertices.size(), SimTK::Vec3(0));
    for (int t = 0; t < surface.getNumElements(); ++t)
        for (int v : surface.triangles[t]) sum[v] += surface.areas[t] * SimTK::Vec3(surface.normals[t]);
    std::vector<SimTK::UnitVec3> normals;
    normals.reserve(sum.size());
    for (size_t v = 0; v < sum.size(); ++v) {
        if (!(sum[v].norm() > 0))
            throw std::invalid_argument("calcVertexNormals: vertex " + std::to_string(v) + " of " +
                                        surface.source + " belongs to no triangle");
        normals.emplace_back(sum[v]);
    }
    return normals;
}

SurfaceMesh makeClosedSolid(const SurfaceMesh& surface, const std::vector<SimTK::Vec3>& innerVertices) {
    const int n = static_cast<int>(surface.vertices.size());
    auto fail = [&](const std::string& what) {
        throw std::invalid_argument("makeClosedSolid(" + surface.source + "): " + what);
    };
    if (static_cast<int>(innerVertices.size()) != n)
        fail("innerVertices has " + std::to_string(innerVertices.size()) + " points; the surface has " +
             std::to_string(n) + " vertices");

    // Directed edges: in an oriented manifold each appears at most once, and
    // those whose reverse is missing form the boundary.
    std::map<std::pair<int, int>, int> uses;
    for (const auto& t : surface.triangles)
        for (int k = 0; k < 3; ++k)
            if (++uses[{t[k], t[(k + 1) % 3]}] > 1)
                fail("edge (" + std::to_string(t[k]) + ", " + std::to_string(t[(k + 1) % 3]) +
                     ") is traversed the same way by two triangles (inconsistent or non-manifold)");

    std::vector<SimTK::Vec3> vertices = surface.vertices;
    vertices.insert(vertices.end(), innerVertices.begin(), innerVertices.end());
    std::vector<std::array<int, 3>> triangles = surface.triangles;
    for (const auto& t : surface.triangles) triangles.push_back({t[0] + n, t[2] + n, t[1] + n});
    for (const auto& [edge, count] : uses) {
        const auto [a, b] = edge;
        if (uses.count({b, a})) continue;
        for (int v : {a, b})
            if ((innerVertices[v] - surface.vertices[v]).norm() == 0)
                fail("boundary vertex " + std::to_string(v) + " has its inner copy at the same point");
        // The wall under edge a->b traverses it b->a, as a closed mesh must.
        triangles.push_back({b, a, a + n});
        triangles.push_back({b, a + n, b + n});
    }
    MeshBuildLog log;
    SurfaceMesh closed = buildSurfaceMesh(vertices, triangles, surface.source + " (closed solid)", {}, &log);
    if (log.numDegenerateDropped > 0 || log.numInconsistentEdges > 0 || log.numNonManifoldEdges > 0)
        fail(std::to_string(log.numDegenerateDropped) + " degenerate triangles, " +
             std::to_string(log.numInconsistentEdges) + " inconsistent and " +
             std::to_string(log.numNonManifoldEdges) + " non-manifold edges in the closed mesh");
    return closed;
}

double calcEnclosedVolume(const SurfaceMesh& closed) {
    double sixV = 0;
    for (const auto& t : closed.triangles)
        sixV += SimTK::dot(closed.vertices[t[0]], SimTK::cross(closed.vertices[t[1]], closed.vertices[t[2]]));
    return sixV / 6;
}

}  // namespace kneewear
