#include "contact/rigid_shape.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "mesh/mesh_generators.h"

namespace kneewear {
namespace {

void checkRadius(const char* method, double radius) {
    if (!(radius > 0) || !std::isfinite(radius))
        throw std::invalid_argument(std::string("RigidShape::") + method + ": radius " + std::to_string(radius) +
                                    " m; expected a finite radius > 0");
}

// The smaller root of a t^2 + 2 b t + c = 0 (a > 0) when the two are real
// and apart: where the line enters the quadric solid (heading in there).
bool findEntry(double a, double b, double c, double* t) {
    const double disc = b * b - a * c;
    if (!(disc > 0) || !(a > 0)) return false;
    // Without cancellation: q = -(b + sign(b) sqrt(disc)), roots q / a and c / q.
    const double q = -(b + std::copysign(std::sqrt(disc), b));
    *t = b > 0 ? q / a : c / q;
    return true;
}

}  // namespace

RigidShape RigidShape::makeSphere(const SimTK::Vec3& centre, double radius) {
    checkRadius("makeSphere", radius);
    RigidShape s;
    s.kind = Kind::Sphere, s.centre = centre, s.radius = radius;
    return s;
}

RigidShape RigidShape::makeCylinder(const SimTK::Vec3& centre, const SimTK::UnitVec3& axis, double radius, double halfLength) {
    checkRadius("makeCylinder", radius);
    if (!(halfLength >= 0))
        throw std::invalid_argument("RigidShape::makeCylinder: halfLength " + std::to_string(halfLength) +
                                    " m; expected >= 0 (0: unbounded)");
    RigidShape s;
    s.kind = Kind::Cylinder, s.centre = centre, s.axis = axis, s.radius = radius, s.halfLength = halfLength;
    return s;
}

RigidShape RigidShape::makePlane(const SimTK::Vec3& point, const SimTK::UnitVec3& outwardNormal) {
    RigidShape s;
    s.kind = Kind::Plane, s.centre = point, s.axis = outwardNormal;
    return s;
}

bool intersectRigidShape(const RigidShape& shape, const SimTK::Vec3& origin, const SimTK::Vec3& dir, double tMin, double tMax,
                         double* t, SimTK::Vec3* normal) {
    const SimTK::Vec3 oc = origin - shape.centre;
    const SimTK::Vec3& a = shape.axis;
    double hit = 0;
    switch (shape.kind) {
        case RigidShape::Kind::Plane: {
            const double along = SimTK::dot(dir, a);
            if (!(along < 0)) return false;
            hit = -SimTK::dot(oc, a) / along;
            if (!(hit >= tMin && hit <= tMax)) return false;
            *normal = a;
            break;
        }
        case RigidShape::Kind::Sphere: {
            if (!findEntry(1, SimTK::dot(oc, dir), oc.normSqr() - shape.radius * shape.radius, &hit)) return false;
            if (!(hit >= tMin && hit <= tMax)) return false;
            *normal = (oc + hit * dir) / shape.radius;
            break;
        }
        case RigidShape::Kind::Cylinder: {
            // In the plane across the axis the cylinder is a circle.
            const SimTK::Vec3 o = oc - SimTK::dot(oc, a) * a, d = dir - SimTK::dot(dir, a) * a;
            if (!findEntry(d.normSqr(), SimTK::dot(o, d), o.normSqr() - shape.radius * shape.radius, &hit)) return false;
            if (!(hit >= tMin && hit <= tMax)) return false;
            if (shape.halfLength > 0 && std::abs(SimTK::dot(oc + hit * dir, a)) > shape.halfLength) return false;
            *normal = (o + hit * d) / shape.radius;
            break;
        }
    }
    *t = hit;
    return true;
}

SurfaceMesh tessellateRigidShape(const RigidShape& shape, double extent, int cells) {
    switch (shape.kind) {
        case RigidShape::Kind::Sphere: {
            int levels = 1;  // 20 * 4^levels triangles: about cells^2
            while (20 * std::pow(4, levels) < cells * cells && levels < 8) ++levels;
            return transformSurfaceMesh(makeIcosphereMesh(shape.radius, levels), SimTK::Transform(shape.centre));
        }
        case RigidShape::Kind::Cylinder: {
            const double length = shape.halfLength > 0 ? 2 * shape.halfLength : extent;
            // makeCylinderMesh's axis is y.
            const SimTK::Rotation R(SimTK::UnitVec3(shape.axis), SimTK::YAxis);
            return transformSurfaceMesh(makeCylinderMesh(shape.radius, length, 4 * cells, std::max(1, cells / 4)),
                                        SimTK::Transform(R, shape.centre));
        }
        case RigidShape::Kind::Plane: {
            const SimTK::Rotation R(SimTK::UnitVec3(shape.axis), SimTK::ZAxis);
            return transformSurfaceMesh(makeRectangleMesh(extent, extent, cells, cells), SimTK::Transform(R, shape.centre));
        }
    }
    return {};
}

}  // namespace kneewear
