// A scanned worn insert made here, with the wear known: the default insert's
// articular surface with a scar pressed into each condyle, sampled as a
// scan would be, with scatter, in a frame of its own.
#pragma once

#include <random>

#include "measure/scan_points.h"
#include "mesh/surface_mesh.h"

namespace kneewear::testing {

/// The default insert's articular surface (m, its own frame).
inline SurfaceMesh loadDefaultInsert() {
    return loadSurfaceMesh(std::string(KNEEWEAR_SOURCE_DIR) + "/meshes/default/insert_articular.stl", {});
}

/// The scars' depth (m) at p: a smooth dish (1 - rho^2)^2 of `depth` over an
/// ellipse of 8 x 6 mm semi-axes on each condyle (y = +-20 mm), 2 mm
/// posterior of the insert origin.
inline double calcScarDepth(const SimTK::Vec3& p, double depth) {
    double d = 0;
    for (double y0 : {-0.02, 0.02}) {
        const double rho2 = std::pow((p[0] + 0.002) / 0.008, 2) + std::pow((p[1] - y0) / 0.006, 2);
        if (rho2 < 1) d = std::max(d, depth * (1 - rho2) * (1 - rho2));
    }
    return d;
}

/// The scar's depth (m) of the worn surface below element e's centroid: the
/// mean of its vertices' (the scan is linear between them).
inline double calcElementScarDepth(const SurfaceMesh& reference, int e, double depth) {
    double sum = 0;
    for (int v : reference.triangles[e]) sum += calcScarDepth(reference.vertices[v], depth) / 3;
    return sum;
}

/// The worn surface (each vertex moved down its element-averaged inward
/// normal by the scar depth) sampled every `spacing` (m), each point
/// scattered along z by a normal distribution of SD `noiseSd` (m), then put
/// in the scan's frame: p_S = ~X_RS p_R.
inline std::vector<SimTK::Vec3> makeWornScan(const SurfaceMesh& reference, double depth, double spacing,
                                             double noiseSd, const SimTK::Transform& X_RS, unsigned seed = 7) {
    std::vector<SimTK::Vec3> normal(reference.vertices.size(), SimTK::Vec3(0));
    for (int e = 0; e < reference.getNumElements(); ++e)
        for (int v : reference.triangles[e]) normal[v] += reference.areas[e] * SimTK::Vec3(reference.normals[e]);
    std::vector<SimTK::Vec3> worn = reference.vertices;
    for (size_t v = 0; v < worn.size(); ++v) worn[v] -= calcScarDepth(worn[v], depth) * normal[v].normalize();
    std::vector<SimTK::Vec3> points = sampleTriangles(worn, reference.triangles, spacing);
    std::mt19937 rng(seed);
    std::normal_distribution<double> scatter(0, noiseSd);
    for (SimTK::Vec3& p : points) p = ~X_RS * (p + SimTK::Vec3(0, 0, noiseSd > 0 ? scatter(rng) : 0.0));
    return points;
}

}  // namespace kneewear::testing
