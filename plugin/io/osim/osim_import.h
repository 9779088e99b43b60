// `kneewear import osim`: a study from an OpenSim 4 knee model whose
// articular contact is in the style of OpenSim JAM (Smith et al. 2018,
// Smith2018ArticularContactForce between two Smith2018ContactMesh).
//
// What is read, and where it goes:
//   Smith2018ArticularContactForce  the contact pair: casting and target
//                                   meshes (socket_casting_mesh,
//                                   socket_target_mesh)
//   Smith2018ContactMesh            mesh_file, socket_frame, location (m),
//                                   orientation (body-fixed XYZ, rad);
//                                   thickness (m) or use_variable_thickness
//                                   with mesh_back_file, min_thickness and
//                                   max_thickness (m); elastic_modulus (Pa),
//                                   poissons_ratio of the deformable mesh
//   the Joint between the two       its parent/child frames (body or
//   meshes' bodies (PinJoint,       PhysicalOffsetFrame: translation m,
//   CustomJoint)                    orientation body-fixed XYZ rad): the
//                                   flexion axis, z of the parent frame for a
//                                   PinJoint, the first rotation axis of a
//                                   CustomJoint's SpatialTransform
// The mesh on the joint's parent body is the rigid femoral component, the
// one on its child body the deformable insert. Both are expressed in the
// joint frame J (the parent frame; the child's coincides with it at zero
// coordinates) and OpenSim's axes (x anterior, y superior, z to the right)
// become kneewear's (x anterior, y to the left, z superior): R_CJ = axes
// [x, -z, y]. The femoral frame sits on the joint's flexion axis and the
// insert frame at J's origin, so both poses are zero.
//
// Pitfalls: OpenSim 3 models (Version < 40000) are refused; mesh files
// resolve beside the model or in its Geometry/ folder; .vtp meshes must be
// converted to STL or OBJ first; scale_factors other than 1 are refused.
// The XML is read with Simbody's own SimTK::Xml (the TinyXML-based reader
// OpenSim's own .osim serialization is built on), so no other parser is
// needed.
#pragma once

#include <string>

namespace kneewear {

struct OsimImportOptions {
    /// The Smith2018ArticularContactForce to import; "" for the model's only one.
    std::string contactForce;
    /// "left" or "right"; "" to take it from the joint's name (suffix _l or _r).
    std::string side;
    std::string rig = "amti";   ///< the study's rig
    /// The study's waveform file (required; `kneewear import osim` gives the
    /// rig's example waveforms unless told otherwise).
    std::string waveforms;
};

/// Reads `modelPath` and writes the study `studyPath` (paths in it relative
/// to its folder). Returns a summary line, then a "warning: ..." line for
/// each thing it questions (a mesh outside the model's folder). Model text
/// is written only as escaped TOML strings or comments without control
/// characters; names holding control characters are refused. Throws InputError naming the
/// model, the element and what was expected.
std::string importOsimModel(const std::string& modelPath, const std::string& studyPath, const OsimImportOptions& options);

}  // namespace kneewear
