// Flat surfaces to extrude into test layers.
#pragma once

#include "mesh/surface_mesh.h"

namespace kneewear::testing {

/// A Lx x Ly rectangle at z = 0 from the origin, nx x ny squares each cut in
/// two, normals +z (m).
inline SurfaceMesh makeFlatSurface(double Lx, double Ly, int nx, int ny) {
    std::vector<SimTK::Vec3> v;
    std::vector<std::array<int, 3>> t;
    for (int i = 0; i <= nx; ++i)
        for (int j = 0; j <= ny; ++j) v.emplace_back(Lx * i / nx, Ly * j / ny, 0);
    for (int i = 0; i < nx; ++i)
        for (int j = 0; j < ny; ++j) {
            const int a = i * (ny + 1) + j;
            t.push_back({a, a + ny + 1, a + ny + 2});
            t.push_back({a, a + ny + 2, a + 1});
        }
    return buildSurfaceMesh(v, t, "flat");
}

}  // namespace kneewear::testing
