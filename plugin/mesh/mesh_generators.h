// Analytic test and benchmark geometry as SurfaceMesh (metres, outward
// normals). Used by tests with closed-form answers, the benchmark and demos.
#pragma once

#include <functional>

#include "mesh/surface_mesh.h"

namespace kneewear {

/// Appends the grid surface f(u, v), u, v in [0, 1], of (nu + 1) x (nv + 1)
/// vertices and two triangles per cell. Triangles wind counter-clockwise
/// about df/du x df/dv, or, if `outward` is nonzero, so that their normals
/// agree with it at the patch centre.
void appendGridPatch(std::vector<SimTK::Vec3>& vertices, std::vector<std::array<int, 3>>& triangles,
                     int nu, int nv, const std::function<SimTK::Vec3(double, double)>& f,
                     const SimTK::Vec3& outward = SimTK::Vec3(0));

/// Flat rectangle [-lx/2, lx/2] x [-ly/2, ly/2] in the plane z = 0, normal
/// +z, nx x ny cells of two triangles each.
SurfaceMesh makeRectangleMesh(double lx, double ly, int nx, int ny);

/// Flat disc of `radius` about the origin in the plane z = 0, facing
/// `normal` (+z or -z): a cells x cells square grid mapped onto the disc
/// (x = X sqrt(1 - Y^2/2), y = Y sqrt(1 - X^2/2)), so no triangle degenerates.
SurfaceMesh makeDiscMesh(double radius, int cells, const SimTK::Vec3& normal = SimTK::Vec3(0, 0, 1));

/// Closed box [-lx/2, lx/2] x [-ly/2, ly/2] x [-thickness, 0] whose top face
/// is the nx x ny grid of makeRectangleMesh and whose other faces are coarse;
/// outward normals. For contact models that need a closed manifold.
SurfaceMesh makeSlabMesh(double lx, double ly, double thickness, int nx, int ny);

/// Closed sphere of `radius` about the origin: a subdivided icosahedron
/// (20 * 4^levels triangles) with vertices on the sphere, outward normals.
SurfaceMesh makeIcosphereMesh(double radius, int levels);

/// Closed cylinder of `radius` about the y axis, y in [-length/2, length/2],
/// `around` facets around and `along` rings along, with capped ends.
SurfaceMesh makeCylinderMesh(double radius, double length, int around, int along);

}  // namespace kneewear
