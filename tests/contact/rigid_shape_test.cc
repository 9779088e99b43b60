// The analytic counterfaces' ray kernel (rigid_shape.h): for random rays the
// entry point lies on the surface with the outward normal there, facing the
// ray; segments that start inside, rays that miss, run parallel to a
// cylinder's axis or leave a plane from behind find nothing; the
// tessellations lie on their surfaces.
#include "contact/rigid_shape.h"

#include <gtest/gtest.h>

#include <random>

namespace kneewear {
namespace {

SimTK::Vec3 randomUnit(std::mt19937& rng) {
    std::normal_distribution<double> g;
    return SimTK::UnitVec3(g(rng), g(rng), g(rng));
}

// Rays from points around the shape towards random targets near it.
void expectEntriesOnTheSurface(const RigidShape& shape, double (*distance)(const RigidShape&, const SimTK::Vec3&)) {
    std::mt19937 rng(7);
    int hits = 0;
    for (int i = 0; i < 2000; ++i) {
        const SimTK::Vec3 origin = shape.centre + 0.05 * randomUnit(rng);
        const SimTK::Vec3 target = shape.centre + 0.015 * randomUnit(rng);
        const SimTK::Vec3 dir = SimTK::UnitVec3(target - origin);
        double t;
        SimTK::Vec3 n;
        if (!intersectRigidShape(shape, origin, dir, -1, 1, &t, &n)) continue;
        ++hits;
        const SimTK::Vec3 p = origin + t * dir;
        EXPECT_NEAR(distance(shape, p), 0, 1e-15);
        EXPECT_NEAR(n.norm(), 1, 1e-12);
        EXPECT_LT(SimTK::dot(dir, n), 0);
        // Just before the entry the point is outside, just after inside.
        EXPECT_GT(distance(shape, p - 1e-9 * dir), 0);
        EXPECT_LT(distance(shape, p + 1e-9 * dir), 0);
        // A segment that starts past the entry has none.
        double later;
        SimTK::Vec3 m;
        EXPECT_FALSE(intersectRigidShape(shape, origin, dir, t + 1e-9, 1, &later, &m));
    }
    EXPECT_GT(hits, 500);
}

// Signed distance to each surface (> 0 outside).
double sphereDistance(const RigidShape& s, const SimTK::Vec3& p) { return (p - s.centre).norm() - s.radius; }
double cylinderDistance(const RigidShape& s, const SimTK::Vec3& p) {
    const SimTK::Vec3 r = p - s.centre;
    return (r - SimTK::dot(r, s.axis) * s.axis).norm() - s.radius;
}
double planeDistance(const RigidShape& s, const SimTK::Vec3& p) { return SimTK::dot(p - s.centre, s.axis); }

TEST(RigidShape, EntriesLieOnTheSurfaceFacingTheRay) {
    const SimTK::Vec3 c(0.01, -0.02, 0.03);
    expectEntriesOnTheSurface(RigidShape::makeSphere(c, 0.014), sphereDistance);
    expectEntriesOnTheSurface(RigidShape::makeCylinder(c, SimTK::UnitVec3(1, 2, -0.5), 0.012), cylinderDistance);
    expectEntriesOnTheSurface(RigidShape::makePlane(c, SimTK::UnitVec3(0.3, -1, 0.2)), planeDistance);
}

TEST(RigidShape, MissesAndTheCylindersBounds) {
    const RigidShape sphere = RigidShape::makeSphere(SimTK::Vec3(0), 0.01);
    double t;
    SimTK::Vec3 n;
    ASSERT_TRUE(intersectRigidShape(sphere, SimTK::Vec3(0, 0, -0.05), SimTK::Vec3(0, 0, 1), 0, 1, &t, &n));
    EXPECT_NEAR(t, 0.04, 1e-15);
    EXPECT_NEAR((n - SimTK::Vec3(0, 0, -1)).norm(), 0, 1e-14);
    EXPECT_FALSE(intersectRigidShape(sphere, SimTK::Vec3(0.011, 0, -0.05), SimTK::Vec3(0, 0, 1), 0, 1, &t, &n));
    EXPECT_FALSE(intersectRigidShape(sphere, SimTK::Vec3(0, 0, -0.05), SimTK::Vec3(0, 0, 1), 0, 0.039, &t, &n));
    // The segment may start behind its origin: the contact's rays start inside the layer.
    ASSERT_TRUE(intersectRigidShape(sphere, SimTK::Vec3(0, 0, -0.009), SimTK::Vec3(0, 0, 1), -0.002, 0.001, &t, &n));
    EXPECT_NEAR(t, -0.001, 1e-15);
    const RigidShape cylinder = RigidShape::makeCylinder(SimTK::Vec3(0), SimTK::UnitVec3(0, 1, 0), 0.01, 0.02);
    EXPECT_FALSE(intersectRigidShape(cylinder, SimTK::Vec3(0, -0.05, 0.005), SimTK::Vec3(0, 1, 0), -1, 1, &t, &n));
    EXPECT_TRUE(intersectRigidShape(cylinder, SimTK::Vec3(0, 0.015, -0.05), SimTK::Vec3(0, 0, 1), -1, 1, &t, &n));
    EXPECT_FALSE(intersectRigidShape(cylinder, SimTK::Vec3(0, 0.025, -0.05), SimTK::Vec3(0, 0, 1), -1, 1, &t, &n));
    const RigidShape plane = RigidShape::makePlane(SimTK::Vec3(0), SimTK::UnitVec3(0, 0, -1));
    EXPECT_TRUE(intersectRigidShape(plane, SimTK::Vec3(0, 0, -0.01), SimTK::Vec3(0, 0, 1), -1, 1, &t, &n));
    EXPECT_FALSE(intersectRigidShape(plane, SimTK::Vec3(0, 0, 0.01), SimTK::Vec3(0, 0, -1), -1, 1, &t, &n));
    EXPECT_THROW(RigidShape::makeSphere(SimTK::Vec3(0), 0), std::invalid_argument);
    EXPECT_THROW(RigidShape::makeCylinder(SimTK::Vec3(0), SimTK::UnitVec3(1, 0, 0), 0.01, -1), std::invalid_argument);
}

TEST(RigidShape, TessellationsLieOnTheirSurfaces) {
    const SimTK::Vec3 c(0.01, 0.02, -0.03);
    const RigidShape shapes[] = {RigidShape::makeSphere(c, 0.014), RigidShape::makeCylinder(c, SimTK::UnitVec3(1, 1, 0), 0.012, 0.02),
                                 RigidShape::makePlane(c, SimTK::UnitVec3(0, 1, 1))};
    double (*distance[])(const RigidShape&, const SimTK::Vec3&) = {sphereDistance, cylinderDistance, planeDistance};
    for (int k = 0; k < 3; ++k) {
        const SurfaceMesh mesh = tessellateRigidShape(shapes[k], 0.05);
        ASSERT_GT(mesh.getNumElements(), 100);
        double worst = 0;
        for (const SimTK::Vec3& v : mesh.vertices)
            if (k != 1 || std::abs(SimTK::dot(v - c, shapes[k].axis)) < 0.02 - 1e-9) worst = std::max(worst, std::abs(distance[k](shapes[k], v)));
        EXPECT_LT(worst, 1e-12) << k;
    }
}

}  // namespace
}  // namespace kneewear
