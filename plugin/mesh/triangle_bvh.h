// Bounding-volume hierarchies for the contact proximity queries: an
// axis-aligned box tree over arbitrary boxes (used for the layer's ray
// segments), and a triangle tree with ray casts (the rigid surface, and the
// backing surface for layer thickness).
#pragma once

#include <algorithm>
#include <limits>
#include <vector>

#include "mesh/surface_mesh.h"

namespace kneewear {

/// An axis-aligned box as centre and half-widths (m).
struct Aabb {
    SimTK::Vec3 centre{0}, half{0};
    static Aabb fromCorners(const SimTK::Vec3& lo, const SimTK::Vec3& hi) {
        return {0.5 * (lo + hi), 0.5 * (hi - lo)};
    }
};

/// Median-split tree over boxes, leaves of up to `maxLeafSize` items, nodes in
/// pre-order: an inner node's left child is the next node, its right child
/// `first`.
class AabbTree {
public:
    struct Node {
        Aabb box;
        int first = 0;  ///< leaf: first index into getOrder(); inner: right child
        int count = 0;  ///< leaf: number of items; inner: 0
        double spread = 0;  ///< largest half-width of the box around the items' centres (m)
    };
    /// `pad` (m) widens every node so round-off never excludes a true contact.
    AabbTree(const std::vector<Aabb>& items, double pad, int maxLeafSize);
    const std::vector<Node>& getNodes() const { return m_nodes; }
    /// Item indices, grouped by leaf.
    const std::vector<int>& getOrder() const { return m_order; }

private:
    int build(int begin, int end, const std::vector<Aabb>& items, double pad, int maxLeafSize);
    std::vector<Node> m_nodes;
    std::vector<int> m_order;
};

/// The largest distance (m) any point of `box` moves when the transform
/// applied to it changes from X_0 to X_1: max |X_1 p - X_0 p| over p in box,
/// attained at a corner (the displacement is affine in p, its norm convex).
double calcMaxDisplacement(const SimTK::Transform& X_0, const SimTK::Transform& X_1, const Aabb& box);

/// Boxes stored as corner arrays (structure of arrays, m), for one ray
/// against a run of consecutive boxes at a time: the slab tests of the run
/// vectorize, where a loop of TriangleBvh::enterBox calls branches per box
/// (the candidate tests of the contact's gathers, 88 % of them misses).
class BoxCorners {
public:
    BoxCorners() = default;
    explicit BoxCorners(const std::vector<Aabb>& boxes);
    int size() const { return static_cast<int>(m_lo[0].size()); }
    /// For i < count, slack[i] >= 0 exactly where the ray origin + t dir, t in
    /// [tMin, tMax], meets box first + i (closed): the answers of enterBox(box,
    /// ...) < inf. (A double, not a bool: SSE2 vectorizes a comparison of
    /// doubles only into a double's mask.) `invDir` is 1/dir per component
    /// (inf where dir is 0).
    void findRayOverlaps(int first, int count, const SimTK::Vec3& origin, const SimTK::Vec3& dir,
                         const SimTK::Vec3& invDir, double tMin, double tMax, double* slack) const;

private:
    std::vector<double> m_lo[3], m_hi[3];
};

/// Which triangles a ray may hit.
enum class RayFacing {
    Any,       ///< every triangle
    Opposing,  ///< only triangles whose normal points against the ray (n . dir < 0)
    Along,     ///< only triangles whose normal points along the ray (n . dir > 0): where it leaves a closed solid
};

/// A ray hit: the point origin + t * dir on `triangle`.
struct RayHit {
    int triangle = -1;   ///< index into the mesh's triangles; -1 for no hit
    double t = 0;        ///< ray parameter (m when dir is a unit vector)
};

/// Triangle tree with ray casts over a mesh whose geometry it copies.
/// Queries are const and thread-safe.
class TriangleBvh {
public:
    /// Triangles per leaf: see kMaxSegmentsPerLeaf in the contact element,
    /// whose gathers this tree serves (12 against 4: a flat-on-flat cycle 23 %
    /// faster).
    static constexpr int kMaxTrianglesPerLeaf = 12;

    explicit TriangleBvh(const SurfaceMesh& mesh);

    /// Finds the hit with the smallest t in [tMin, tMax] along origin + t dir
    /// among triangles allowed by `facing`; ties go to the lower triangle
    /// index, so the result does not depend on traversal order. `hint` (a
    /// triangle index, or -1) is tested first to tighten the search; it
    /// changes speed only, never the result. Returns false if nothing is hit.
    bool findFirstHit(const SimTK::Vec3& origin, const SimTK::Vec3& dir, double tMin,
                      double tMax, RayFacing facing, int hint, RayHit* hit) const;

    /// Ray/triangle test (Moller-Trumbore) that findFirstHit uses: true and t
    /// if the ray hits triangle `tri` with t in [tMin, tMax].
    bool intersectTriangle(int tri, const SimTK::Vec3& origin, const SimTK::Vec3& dir,
                           double tMin, double tMax, RayFacing facing, double* t) const;

    /// Keeps `best` the (t, triangle) lexicographic minimum: the rule that
    /// makes every search order give the same answer.
    static bool isBetter(double t, int tri, const RayHit& best) {
        return best.triangle < 0 || t < best.t || (t == best.t && tri < best.triangle);
    }

    /// Entry parameter of the ray into `box` clipped to [tMin, tMax], or +inf
    /// if it misses. `invDir` is 1/dir per component (inf where dir is 0).
    static double enterBox(const Aabb& box, const SimTK::Vec3& origin, const SimTK::Vec3& dir,
                           const SimTK::Vec3& invDir, double tMin, double tMax) {
        return enterCorners(box.centre - box.half, box.centre + box.half, origin, dir, invDir, tMin, tMax);
    }
    /// enterBox for the box of corners lo and hi.
    static double enterCorners(const SimTK::Vec3& lo, const SimTK::Vec3& hi, const SimTK::Vec3& origin,
                               const SimTK::Vec3& dir, const SimTK::Vec3& invDir, double tMin, double tMax);

    const AabbTree& getTree() const { return m_tree; }
    int getNumTriangles() const { return static_cast<int>(m_tri.size()); }
    /// The bounding box of triangle `tri` (m, in the mesh's frame).
    const Aabb& getTriangleBox(int tri) const { return m_boxes[tri]; }

private:
    struct Tri {
        SimTK::Vec3 a, e1, e2, normal;
    };
    std::vector<Tri> m_tri;
    std::vector<Aabb> m_boxes;
    AabbTree m_tree;
};

// Inline: the contact's candidate gathering calls these per ray and box.
inline bool TriangleBvh::intersectTriangle(int tri, const SimTK::Vec3& origin, const SimTK::Vec3& dir,
                                           double tMin, double tMax, RayFacing facing, double* t) const {
    const Tri& T = m_tri[tri];
    if (facing == RayFacing::Opposing && SimTK::dot(T.normal, dir) >= 0) return false;
    if (facing == RayFacing::Along && SimTK::dot(T.normal, dir) <= 0) return false;
    const SimTK::Vec3 p = SimTK::cross(dir, T.e2);
    const double det = SimTK::dot(T.e1, p);
    if (det == 0) return false;
    const double inv = 1.0 / det;
    const SimTK::Vec3 s = origin - T.a;
    const double u = SimTK::dot(s, p) * inv;
    if (u < 0 || u > 1) return false;
    const SimTK::Vec3 q = SimTK::cross(s, T.e1);
    const double v = SimTK::dot(dir, q) * inv;
    if (v < 0 || u + v > 1) return false;
    const double tt = SimTK::dot(T.e2, q) * inv;
    if (tt < tMin || tt > tMax) return false;
    *t = tt;
    return true;
}

inline double TriangleBvh::enterCorners(const SimTK::Vec3& lo, const SimTK::Vec3& hi, const SimTK::Vec3& origin,
                                        const SimTK::Vec3& dir, const SimTK::Vec3& invDir, double tMin,
                                        double tMax) {
    double t0 = tMin, t1 = tMax;
    for (int k = 0; k < 3; ++k) {
        if (dir[k] == 0) {  // parallel to this slab: inside or out
            if (origin[k] < lo[k] || origin[k] > hi[k]) return std::numeric_limits<double>::infinity();
            continue;
        }
        // No early exit: a miss shows after any slab as after the last, and
        // the branch per slab was the gathers' most mispredicted one.
        const double a = (lo[k] - origin[k]) * invDir[k], b = (hi[k] - origin[k]) * invDir[k];
        t0 = std::max(t0, std::min(a, b));
        t1 = std::min(t1, std::max(a, b));
    }
    return t0 > t1 ? std::numeric_limits<double>::infinity() : t0;
}

}  // namespace kneewear
