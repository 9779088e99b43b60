#include "measure/worn_surface.h"

#include <stdexcept>

namespace kneewear {
namespace {

void checkDepths(const SurfaceMesh& surface, const std::vector<double>& depths, const char* what) {
    if (depths.size() != static_cast<size_t>(surface.getNumElements()))
        throw std::invalid_argument(std::string(what) + ": " + std::to_string(depths.size()) + " depths for " +
                                    std::to_string(surface.getNumElements()) + " elements; expected one per element");
}

}  // namespace

WornPart parseWornPart(const std::string& name) {
    if (name == "damage") return WornPart::Damage;
    if (name == "wear") return WornPart::Wear;
    if (name == "creep") return WornPart::Creep;
    throw std::invalid_argument("worn part '" + name + "'; expected damage, wear or creep");
}

std::vector<double> getWornDepths(const DamageState& state, WornPart part) {
    std::vector<double> depths(state.getNumElements());
    for (int e = 0; e < state.getNumElements(); ++e)
        depths[e] = part == WornPart::Wear    ? state.wearDepth[e]
                    : part == WornPart::Creep ? state.creepDepth[e]
                                              : state.getDamageDepth(e);
    return depths;
}

SurfaceMesh calcWornSurfaceByVertex(const SurfaceMesh& surface, const std::vector<double>& depths) {
    checkDepths(surface, depths, "calcWornSurfaceByVertex");
    const size_t n = surface.vertices.size();
    std::vector<SimTK::Vec3> normal(n, SimTK::Vec3(0));  // sum of A_e n_e
    std::vector<double> area(n, 0), depthArea(n, 0);       // sums of A_e and A_e delta_e
    for (int e = 0; e < surface.getNumElements(); ++e)
        for (const int v : surface.triangles[e]) {
            normal[v] += surface.areas[e] * SimTK::Vec3(surface.normals[e]);
            area[v] += surface.areas[e];
            depthArea[v] += surface.areas[e] * depths[e];
        }
    std::vector<SimTK::Vec3> moved = surface.vertices;
    for (size_t v = 0; v < n; ++v)
        if (area[v] > 0 && normal[v].norm() > 0) moved[v] -= (depthArea[v] / area[v]) * normal[v].normalize();
    return buildSurfaceMesh(moved, surface.triangles, "worn surface");
}

SurfaceMesh calcWornSurfaceByElement(const SurfaceMesh& surface, const std::vector<double>& depths) {
    checkDepths(surface, depths, "calcWornSurfaceByElement");
    std::vector<SimTK::Vec3> positions;
    std::vector<std::array<int, 3>> triangles;
    for (int e = 0; e < surface.getNumElements(); ++e) {
        const SimTK::Vec3 offset = -depths[e] * SimTK::Vec3(surface.normals[e]);
        const int first = static_cast<int>(positions.size());
        for (const int v : surface.triangles[e]) positions.push_back(surface.vertices[v] + offset);
        triangles.push_back({first, first + 1, first + 2});
    }
    return buildSurfaceMesh(positions, triangles, "worn elements");
}

}  // namespace kneewear
