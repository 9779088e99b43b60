// Flat surfaces to extrude into test layers.
#pragma once

#include <cmath>

#include "fe/layer_mesh.h"
#include "mesh/mesh_generators.h"

namespace kneewear::testing {

/// A Lx x Ly rectangle at z = 0 with a corner at the origin (x, y >= 0), nx x
/// ny squares each cut in two, normals +z (m).
inline SurfaceMesh makeFlatSurface(double Lx, double Ly, int nx, int ny) {
    return transformSurfaceMesh(makeRectangleMesh(Lx, Ly, nx, ny), SimTK::Transform(SimTK::Vec3(Lx / 2, Ly / 2, 0)));
}

/// The quarter [0, L] x [0, L] at z = 0 (m), n x n cells each cut in two,
/// its grid lines at L sinh(beta u) / sinh(beta), u = 0..1: spacing
/// (L / n) beta / sinh(beta) at the origin, growing outward (beta = 0: even).
inline SurfaceMesh makeGradedQuarter(double L, int n, double beta) {
    const SurfaceMesh even = makeRectangleMesh(1, 1, n, n);
    const auto f = [&](double u) { return beta > 0 ? L * std::sinh(beta * (u + 0.5)) / std::sinh(beta) : L * (u + 0.5); };
    std::vector<SimTK::Vec3> v;
    for (const SimTK::Vec3& p : even.vertices) v.emplace_back(f(p[0]), f(p[1]), 0);
    return buildSurfaceMesh(v, even.triangles, "graded quarter");
}

/// `held` with the quarter's symmetry planes x = 0 and y = 0 added: u_x = 0
/// on the first, u_y = 0 on the second, at every depth.
inline std::vector<char> addQuarterSymmetry(const LayerMesh& mesh, std::vector<char> held) {
    for (size_t n = 0; n < mesh.nodes.size(); ++n)
        for (int axis : {0, 1})
            if (std::abs(mesh.nodes[n][axis]) < 1e-12) held[3 * n + axis] = 1;
    return held;
}

}  // namespace kneewear::testing
