// A scan of an insert as points: a triangle mesh (a laser or micro-CT scan,
// STL, OBJ or PLY) sampled uniformly over its area, or a point cloud (a CMM's
// or a laser's: PLY without faces, or text rows of x y z in .xyz, .txt or
// .csv).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "common/simbody.h"
#include "units/units.h"

namespace kneewear {

struct ScanPoints {
    std::vector<SimTK::Vec3> points;  ///< m, in the file's frame
    bool fromMesh = false;            ///< sampled from triangles (else the file's points)
    int numTriangles = 0;             ///< of a mesh scan
};

/// Reads `path` in `unit`. A mesh is sampled at the centroids of its
/// triangles each split into n^2 similar ones, n = ceil(longest side /
/// `spacing` (m)): one point per spacing^2 of surface, none repeated. Text
/// rows: three numbers separated by spaces, tabs, commas or semicolons
/// (further columns ignored; '#' comments and one header line allowed).
/// Throws InputError naming the file and line.
ScanPoints loadScanPoints(const std::string& path, LengthUnit unit, double spacing);

/// Points at the centroids of each triangle split into n^2 (as above).
std::vector<SimTK::Vec3> sampleTriangles(const std::vector<SimTK::Vec3>& vertices,
                                         const std::vector<std::array<int, 3>>& triangles, double spacing);

}  // namespace kneewear
