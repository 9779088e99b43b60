// Flat surfaces to extrude into test layers.
#pragma once

#include "mesh/mesh_generators.h"

namespace kneewear::testing {

/// A Lx x Ly rectangle at z = 0 with a corner at the origin (x, y >= 0), nx x
/// ny squares each cut in two, normals +z (m).
inline SurfaceMesh makeFlatSurface(double Lx, double Ly, int nx, int ny) {
    return transformSurfaceMesh(makeRectangleMesh(Lx, Ly, nx, ny), SimTK::Transform(SimTK::Vec3(Lx / 2, Ly / 2, 0)));
}

}  // namespace kneewear::testing
