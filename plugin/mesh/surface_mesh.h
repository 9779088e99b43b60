// Triangle surface meshes for contact: the rigid (femoral) surface and the
// deformable layer (insert) surface. Articular surfaces are open meshes, so
// nothing here requires a closed manifold.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "common/simbody.h"
#include "units/units.h"

namespace kneewear {

/// A welded triangle mesh with per-triangle geometry, in metres, expressed in
/// the frame of whatever body it is fixed to. One triangle = one contact
/// element.
struct SurfaceMesh {
    std::string source;                          ///< file or generator name, for messages
    std::vector<SimTK::Vec3> vertices;           ///< vertex positions (m)
    std::vector<std::array<int, 3>> triangles;   ///< counter-clockwise about the normal
    std::vector<SimTK::Vec3> centroids;          ///< triangle centroids (m)
    std::vector<SimTK::UnitVec3> normals;        ///< unit normals, right-hand rule on triangle order
    std::vector<double> areas;                   ///< triangle areas (m^2)

    int getNumElements() const { return static_cast<int>(triangles.size()); }
    /// Sum of triangle areas (m^2).
    double calcTotalArea() const;
    /// Largest side of the axis-aligned bounding box (m).
    double calcExtent() const;
};

/// What building a mesh found and fixed.
struct MeshBuildLog {
    int numInputTriangles = 0;
    int numWeldedVertices = 0;        ///< duplicate vertices merged
    int numDegenerateDropped = 0;     ///< zero-area or repeated-vertex triangles dropped
    int numInconsistentEdges = 0;     ///< shared edges traversed the same way by both triangles
    int numNonManifoldEdges = 0;      ///< edges shared by more than two triangles
    std::vector<std::string> warnings;
};

/// Options for building a mesh from a triangle soup.
struct MeshBuildOptions {
    /// Vertices closer than this are welded (m). STL soups repeat vertices exactly;
    /// the tolerance only absorbs float round-off.
    double weldTolerance = 1e-9;
    /// Reverse every triangle (and so every normal).
    bool flipNormals = false;
};

/// Builds a SurfaceMesh from positions (m) and triangles: welds duplicates,
/// drops degenerate triangles, computes centroid, area and normal, and checks
/// that neighbouring triangles are oriented consistently (warning if not).
/// Throws InputError (naming `source`) on NaN/Inf coordinates, bad indices or
/// no usable triangles.
SurfaceMesh buildSurfaceMesh(const std::vector<SimTK::Vec3>& positions,
                             const std::vector<std::array<int, 3>>& triangles,
                             const std::string& source,
                             const MeshBuildOptions& options = {},
                             MeshBuildLog* log = nullptr);

/// Options for reading a mesh file.
struct MeshLoadOptions {
    LengthUnit unit = LengthUnit::Millimetre;   ///< unit the file is written in
    MeshBuildOptions build;
};

/// Reads STL (ASCII or binary), OBJ or PLY through assimp, converts to metres
/// and builds the mesh. Warns when the extent looks like the other unit (an
/// implant is 40-100 mm across); throws InputError when it is off by three
/// orders of magnitude, or the file is missing, unreadable or has no
/// triangles.
SurfaceMesh loadSurfaceMesh(const std::string& path, const MeshLoadOptions& options,
                            MeshBuildLog* log = nullptr);

/// Every vertex of a mesh file (STL, OBJ, PLY: also a PLY of points without
/// faces), converted to metres, with loadSurfaceMesh's checks of the file;
/// `numFaces` receives how many faces it has. Throws InputError naming the
/// file.
std::vector<SimTK::Vec3> loadMeshFileVertices(const std::string& path, LengthUnit unit, int* numFaces = nullptr);

/// The mesh with every vertex moved by X (positions and normals re-expressed).
SurfaceMesh transformSurfaceMesh(const SurfaceMesh& mesh, const SimTK::Transform& X);

}  // namespace kneewear
