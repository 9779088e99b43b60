#include "mesh/triangle_bvh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <tuple>

#include "mesh/mesh_generators.h"

namespace kneewear {
namespace {

// Reference: test every triangle, keep the (t, index) minimum.
bool findFirstHitBruteForce(const TriangleBvh& bvh, const SimTK::Vec3& o, const SimTK::Vec3& d,
                            double tMin, double tMax, RayFacing facing, RayHit* hit) {
    RayHit best;
    for (int tri = 0; tri < bvh.getNumTriangles(); ++tri) {
        double t;
        if (bvh.intersectTriangle(tri, o, d, tMin, tMax, facing, &t) &&
            TriangleBvh::isBetter(t, tri, best)) {
            best.triangle = tri;
            best.t = t;
        }
    }
    *hit = best;
    return best.triangle >= 0;
}

}  // namespace

TEST(TriangleBvh, RayThroughSphereHitsBothSides) {
    const double R = 0.02;
    const SurfaceMesh sphere = makeIcosphereMesh(R, 4);
    const TriangleBvh bvh(sphere);
    RayHit hit;
    // From below along +z: the near side at t = 0.03 - sqrt(R^2 - x^2 - y^2),
    // to within the facets' sag inside the sphere (< 2e-5 m at 5120 facets).
    const double z = std::sqrt(R * R - 0.001 * 0.001 - 0.002 * 0.002);
    ASSERT_TRUE(bvh.findFirstHit({0.001, 0.002, -0.03}, {0, 0, 1}, -1, 1, RayFacing::Any, -1, &hit));
    EXPECT_NEAR(hit.t, 0.03 - z, 2e-5);
    // Facing filter: from inside, only the far side would be hit, and it faces away.
    EXPECT_FALSE(bvh.findFirstHit({0.001, 0.002, 0}, {0, 0, 1}, 0, 1, RayFacing::Opposing, -1, &hit));
    ASSERT_TRUE(bvh.findFirstHit({0.001, 0.002, 0}, {0, 0, 1}, 0, 1, RayFacing::Any, -1, &hit));
    EXPECT_NEAR(hit.t, z, 2e-5);
    EXPECT_FALSE(bvh.findFirstHit({0.03, 0.03, -0.03}, {0, 0, 1}, -1, 1, RayFacing::Any, -1, &hit));
}

TEST(TriangleBvh, MatchesBruteForceAndHintsChangeNothing) {
    const SurfaceMesh sphere = makeIcosphereMesh(0.02, 3);
    const TriangleBvh bvh(sphere);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-0.03, 0.03);
    std::uniform_int_distribution<int> tri(-1, bvh.getNumTriangles() - 1);
    int hits = 0;
    for (int i = 0; i < 3000; ++i) {
        const SimTK::Vec3 o(u(rng), u(rng), u(rng));
        // Include axis-parallel rays, which exercise the zero-direction slab case.
        const SimTK::Vec3 d = i % 5 == 0 ? SimTK::Vec3(0, 0, 1) : SimTK::Vec3(u(rng), u(rng), u(rng)).normalize();
        const RayFacing facing = i % 2 ? RayFacing::Any : RayFacing::Opposing;
        RayHit ref, fast, hinted;
        const bool hitRef = findFirstHitBruteForce(bvh, o, d, -0.01, 0.02, facing, &ref);
        ASSERT_EQ(bvh.findFirstHit(o, d, -0.01, 0.02, facing, -1, &fast), hitRef);
        ASSERT_EQ(bvh.findFirstHit(o, d, -0.01, 0.02, facing, tri(rng), &hinted), hitRef);
        if (!hitRef) continue;
        ++hits;
        EXPECT_EQ(fast.triangle, ref.triangle);
        EXPECT_EQ(fast.t, ref.t);
        EXPECT_EQ(hinted.triangle, ref.triangle);
        EXPECT_EQ(hinted.t, ref.t);
    }
    EXPECT_GT(hits, 500);  // the comparison saw real hits
}

TEST(TriangleBvh, MaxDisplacementBoundsEveryPointAndIsAttained) {
    // max over the box of |X_1 p - X_0 p|: no sampled point moves farther, a
    // corner moves exactly that far, and a pure translation moves all by |dp|.
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1, 1);
    const Aabb box{SimTK::Vec3(0.01, -0.02, 0.005), SimTK::Vec3(0.03, 0.02, 0.004)};
    for (int trial = 0; trial < 20; ++trial) {
        const SimTK::Transform X_0(SimTK::Rotation(u(rng), SimTK::UnitVec3(u(rng), u(rng), u(rng))),
                                   SimTK::Vec3(u(rng), u(rng), u(rng)) * 0.01);
        const SimTK::Transform X_1(SimTK::Rotation(1e-3 * u(rng), SimTK::UnitVec3(u(rng), u(rng), u(rng))) * X_0.R(),
                                   X_0.p() + SimTK::Vec3(u(rng), u(rng), u(rng)) * 1e-4);
        const double bound = calcMaxDisplacement(X_0, X_1, box);
        double largest = 0;
        for (int i = 0; i < 2000; ++i) {
            SimTK::Vec3 p = box.centre;
            for (int k = 0; k < 3; ++k) p[k] += box.half[k] * (i < 8 ? ((i >> k) & 1 ? 1 : -1) : u(rng));
            const double moved = (X_1 * p - X_0 * p).norm();
            EXPECT_LE(moved, bound * (1 + 1e-12));
            largest = std::max(largest, moved);
        }
        EXPECT_NEAR(largest / bound, 1, 1e-12);  // the first eight points are the corners
    }
    const SimTK::Transform X(SimTK::Rotation(0.3, SimTK::ZAxis), SimTK::Vec3(0.1, 0, 0));
    const SimTK::Transform Y(X.R(), X.p() + SimTK::Vec3(3e-5, -4e-5, 0));
    EXPECT_NEAR(calcMaxDisplacement(X, Y, box), 5e-5, 1e-15);  // X.p + dp rounds at 0.1 m
    EXPECT_EQ(calcMaxDisplacement(X, X, box), 0);
}

TEST(BoxCorners, RayOverlapsAreEnterBoxsAnswers) {
    // Against enterBox, box by box, in runs of 1 to 12 (the vectorized loop and
    // its remainders): random rays, rays with zero direction components (the
    // scalar path), rays along a face and through an edge (t0 == t1), and flat
    // boxes.
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<Aabb> boxes;
    for (int i = 0; i < 60; ++i) {
        SimTK::Vec3 half(std::abs(u(rng)), std::abs(u(rng)), std::abs(u(rng)));
        if (i % 10 == 0) half[i % 3] = 0;
        boxes.push_back({SimTK::Vec3(u(rng), u(rng), u(rng)), 0.5 * half});
    }
    boxes.push_back({SimTK::Vec3(0), SimTK::Vec3(0.5)});  // box 60: the unit cube
    const BoxCorners corners(boxes);
    ASSERT_EQ(corners.size(), 61);
    auto inverse = [](const SimTK::Vec3& d) {
        SimTK::Vec3 inv;
        for (int k = 0; k < 3; ++k) inv[k] = d[k] != 0 ? 1 / d[k] : SimTK::Infinity;
        return inv;
    };
    std::vector<std::pair<SimTK::Vec3, SimTK::Vec3>> rays;  // origin, direction
    for (int i = 0; i < 200; ++i) {
        SimTK::Vec3 d(u(rng), u(rng), u(rng));
        if (i % 4 == 0) d[i % 3] = 0;
        if (i % 16 == 0) d[(i + 1) % 3] = 0;
        rays.emplace_back(SimTK::Vec3(u(rng), u(rng), u(rng)), d.normalize());
    }
    rays.emplace_back(SimTK::Vec3(0.5, 0.2, -2), SimTK::Vec3(0, 0, 1));                       // on the x = 0.5 face
    rays.emplace_back(SimTK::Vec3(1.5, 0, -0.5), SimTK::Vec3(-1, 0, 1).normalize());          // through an edge only
    rays.emplace_back(SimTK::Vec3(0.2, 0.1, -2), SimTK::Vec3(1e-3, 2e-3, 1).normalize());     // steep, inside
    int numHits = 0, numMisses = 0;
    for (const auto& [o, d] : rays) {
        const SimTK::Vec3 inv = inverse(d);
        for (int first = 0, count = 1; first < corners.size(); first += count, count = count % 12 + 1) {
            count = std::min(count, corners.size() - first);
            double slack[12];
            corners.findRayOverlaps(first, count, o, d, inv, -1.2, 1.7, slack);
            for (int i = 0; i < count; ++i) {
                const bool expected = TriangleBvh::enterBox(boxes[first + i], o, d, inv, -1.2, 1.7) < SimTK::Infinity;
                EXPECT_EQ(slack[i] >= 0, expected) << "box " << first + i << " ray " << o << " " << d;
                (expected ? numHits : numMisses)++;
            }
        }
    }
    EXPECT_GT(numHits, 500);  // both answers well represented
    EXPECT_GT(numMisses, 1000);
    // The unit cube: the face ray and the edge ray meet it, a parallel ray off it does not.
    double slack[1];
    for (const auto& [o, d, meets] : {std::tuple{SimTK::Vec3(0.5, 0.2, -2), SimTK::Vec3(0, 0, 1), true},
                                      std::tuple{SimTK::Vec3(1.5, 0, -0.5), SimTK::Vec3(-1, 0, 1).normalize(), true},
                                      std::tuple{SimTK::Vec3(0.5 + 1e-12, 0.2, -2), SimTK::Vec3(0, 0, 1), false}}) {
        corners.findRayOverlaps(60, 1, o, d, inverse(d), -10, 10, slack);
        EXPECT_EQ(slack[0] >= 0, meets) << o << " " << d;
    }
}

}  // namespace kneewear
