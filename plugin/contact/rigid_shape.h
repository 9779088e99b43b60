// Analytic rigid counterfaces for the elastic-foundation contact: a solid
// sphere, a solid cylinder and a half-space, in the rigid body's frame A.
// The contact's ray from each layer element meets them exactly where a
// triangle mesh of them would be off by its facets (a 28 mm head as an
// 81,920-triangle icosphere moved a hip's cup by 3 um).
#pragma once

#include "common/simbody.h"
#include "mesh/surface_mesh.h"

namespace kneewear {

struct RigidShape {
    enum class Kind { Sphere, Cylinder, Plane };
    Kind kind = Kind::Sphere;
    SimTK::Vec3 centre{0};            ///< m in A: the sphere's centre, a point on the cylinder's axis or the plane
    SimTK::UnitVec3 axis{0, 0, 1};    ///< the cylinder's axis, or the plane's outward normal (out of the solid)
    double radius = 0;                ///< m: sphere, cylinder
    double halfLength = 0;            ///< m: the cylinder's side spans +-halfLength along its axis from `centre` (0: unbounded)

    /// Throws std::invalid_argument naming the value unless the radius is > 0 (sphere, cylinder).
    static RigidShape makeSphere(const SimTK::Vec3& centre, double radius);
    static RigidShape makeCylinder(const SimTK::Vec3& centre, const SimTK::UnitVec3& axis, double radius, double halfLength = 0);
    static RigidShape makePlane(const SimTK::Vec3& point, const SimTK::UnitVec3& outwardNormal);
};

/// Where the line origin + t dir (dir a unit vector) enters the solid (dir .
/// n < 0 there: the facing the contact's mesh search takes), if that is at a
/// t in [tMin, tMax], with the outward unit normal n there, both in the
/// shape's frame. A segment that starts inside has no entry in it. A
/// cylinder's flat ends are not part of it.
bool intersectRigidShape(const RigidShape& shape, const SimTK::Vec3& origin, const SimTK::Vec3& dir, double tMin, double tMax,
                         double* t, SimTK::Vec3* normal);

/// A triangle mesh of the shape's surface for figures, checks and tools that
/// need a mesh (about `cells` facets across; the plane a square `extent` m
/// wide about its point, an unbounded cylinder `extent` long).
SurfaceMesh tessellateRigidShape(const RigidShape& shape, double extent, int cells = 64);

}  // namespace kneewear
