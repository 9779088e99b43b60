// Closing an open surface into a solid's boundary, for tools that need closed
// meshes (Simbody's ContactGeometry::TriangleMesh, which its
// ElasticFoundationForce requires): the surface, an inner copy of it, and
// side walls along its boundary loops.
#pragma once

#include <vector>

#include "mesh/surface_mesh.h"

namespace kneewear {

/// Unit normal per vertex: the area-weighted mean of its triangles' normals.
std::vector<SimTK::UnitVec3> calcVertexNormals(const SurfaceMesh& surface);

/// The closed, consistently oriented boundary of the solid swept from
/// `surface` (normals pointing out of the solid) to a copy of it whose vertex
/// i is at innerVertices[i] (m): the surface, the copy reversed, and two
/// triangles per boundary edge joining them. The side walls are flat only if
/// the inner vertices lie straight below the outer ones. Throws
/// std::invalid_argument if innerVertices does not match the surface, an
/// edge is shared by more than two triangles or traversed the same way
/// twice, or an inner vertex coincides with its outer one on the boundary.
SurfaceMesh makeClosedSolid(const SurfaceMesh& surface, const std::vector<SimTK::Vec3>& innerVertices);

/// Signed volume enclosed by a closed, outward-oriented mesh (m^3), by the
/// divergence theorem: sum over triangles of a . (b x c) / 6.
double calcEnclosedVolume(const SurfaceMesh& closed);

}  // namespace kneewear
