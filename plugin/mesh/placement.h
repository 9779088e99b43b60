// Placing a mesh file in the frame a rig expects.
//
// An implant maker stores each component in its own CAD frame M (any axes,
// metres or millimetres). A rig expects each component in its component
// frame C; for the knee rigs C is ground's axes at the zero pose: x anterior,
// y to the patient's left, z superior (rigs/README.md). A placement is the
// file frame seen from C:
//     p_C = R_CM (s p_M) + p_CM,
// s the file unit in metres. It moves the mesh, never the machine: where the
// rig holds C (a study's femoral_pose, insert_pose) is a separate transform,
// and the machine's axes stay ground's.
#pragma once

#include <array>
#include <string>

#include "mesh/surface_mesh.h"

namespace kneewear {

struct MeshPlacement {
    LengthUnit unit = LengthUnit::Millimetre;  ///< unit the file is written in
    SimTK::Transform X_CM;                     ///< file frame M in component frame C (translation m)

    /// A point of the file (in the file's own unit) in C (m).
    SimTK::Vec3 calcPointInC(const SimTK::Vec3& p_M) const;
};

/// R_CM from the file axes that point along C's x, y and z, each "x", "-x",
/// "y", ... (e.g. {"-x", "-z", "y"} for a CAD frame with x posterior, y
/// superior, z to the right). Throws std::invalid_argument naming the axes
/// unless they are three different axes forming a right-handed frame.
SimTK::Rotation calcRotationFromAxisNames(const std::array<std::string, 3>& axes);

/// The mesh file at `path`, read in placement.unit and moved into C.
SurfaceMesh loadPlacedSurfaceMesh(const std::string& path, const MeshPlacement& placement,
                                  MeshBuildLog* log = nullptr);

}  // namespace kneewear
