// Writes a SurfaceMesh as STL (ASCII or binary), OBJ or PLY (ASCII), in a
// chosen length unit. Used by the implant-geometry generator and by tests
// that read the same surface back through every supported format.
#pragma once

#include <string>

#include "mesh/surface_mesh.h"

namespace kneewear {

enum class MeshFormat { StlAscii, StlBinary, Obj, Ply };

/// Writes `mesh` (metres) to `path` with coordinates in `unit`. STL repeats
/// vertices per triangle (a soup), as real exporters do. Throws InputError
/// if the file cannot be written.
void writeSurfaceMesh(const SurfaceMesh& mesh, const std::string& path, MeshFormat format,
                      LengthUnit unit = LengthUnit::Millimetre);

}  // namespace kneewear
