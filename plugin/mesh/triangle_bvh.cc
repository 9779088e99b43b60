#include "mesh/triangle_bvh.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kneewear {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<Aabb> calcTriangleBoxes(const SurfaceMesh& mesh) {
    std::vector<Aabb> boxes;
    boxes.reserve(mesh.getNumElements());
    for (const auto& t : mesh.triangles) {
        SimTK::Vec3 lo = mesh.vertices[t[0]], hi = lo;
        for (int k = 1; k < 3; ++k)
            for (int i = 0; i < 3; ++i) {
                lo[i] = std::min(lo[i], mesh.vertices[t[k]][i]);
                hi[i] = std::max(hi[i], mesh.vertices[t[k]][i]);
            }
        boxes.push_back(Aabb::fromCorners(lo, hi));
    }
    return boxes;
}

}  // namespace

BoxCorners::BoxCorners(const std::vector<Aabb>& boxes) {
    for (int k = 0; k < 3; ++k) {
        m_lo[k].reserve(boxes.size());
        m_hi[k].reserve(boxes.size());
        for (const Aabb& b : boxes) {  // as enterBox forms them, so the answers are its own
            m_lo[k].push_back(b.centre[k] - b.half[k]);
            m_hi[k].push_back(b.centre[k] + b.half[k]);
        }
    }
}

void BoxCorners::findRayOverlaps(int first, int count, const SimTK::Vec3& origin, const SimTK::Vec3& dir,
                                 const SimTK::Vec3& invDir, double tMin, double tMax, double* slack) const {
    // A zero (or subnormal: 1/dir infinite) component is enterBox's special
    // case (inside the slab or not, and (lo - o) inf is NaN on its face);
    // the contact's rays meet it on axis-aligned test meshes only.
    if (!(std::abs(invDir[0]) < kInf && std::abs(invDir[1]) < kInf && std::abs(invDir[2]) < kInf)) {
        for (int i = 0; i < count; ++i) {
            const int j = first + i;
            const SimTK::Vec3 lo(m_lo[0][j], m_lo[1][j], m_lo[2][j]), hi(m_hi[0][j], m_hi[1][j], m_hi[2][j]);
            slack[i] = TriangleBvh::enterCorners(lo, hi, origin, dir, invDir, tMin, tMax) < kInf ? 0 : -1;
        }
        return;
    }
    const double *lo0 = &m_lo[0][first], *lo1 = &m_lo[1][first], *lo2 = &m_lo[2][first];
    const double *hi0 = &m_hi[0][first], *hi1 = &m_hi[1][first], *hi2 = &m_hi[2][first];
    const double o0 = origin[0], o1 = origin[1], o2 = origin[2];
    const double i0 = invDir[0], i1 = invDir[1], i2 = invDir[2];
    // enterBox's arithmetic: finite factors, so no NaN or inf, and !(t0 > t1)
    // is t1 - t0 >= 0.
    // std::min and max by value (they return references, which keep GCC from vectorizing).
    const auto min = [](double a, double b) { return b < a ? b : a; };
    const auto max = [](double a, double b) { return a < b ? b : a; };
    for (int i = 0; i < count; ++i) {
        const double a0 = (lo0[i] - o0) * i0, b0 = (hi0[i] - o0) * i0;
        const double a1 = (lo1[i] - o1) * i1, b1 = (hi1[i] - o1) * i1;
        const double a2 = (lo2[i] - o2) * i2, b2 = (hi2[i] - o2) * i2;
        const double t0 = max(max(max(tMin, min(a0, b0)), min(a1, b1)), min(a2, b2));
        const double t1 = min(min(min(tMax, max(a0, b0)), max(a1, b1)), max(a2, b2));
        slack[i] = t1 - t0;
    }
}

AabbTree::AabbTree(const std::vector<Aabb>& items, double pad, int maxLeafSize) {
    const int n = static_cast<int>(items.size());
    m_order.resize(n);
    for (int i = 0; i < n; ++i) m_order[i] = i;
    if (n > 0) {
        m_nodes.reserve(n / 2 + 2);
        build(0, n, items, pad, maxLeafSize);
    }
}

int AabbTree::build(int begin, int end, const std::vector<Aabb>& items, double pad, int maxLeafSize) {
    const int index = static_cast<int>(m_nodes.size());
    m_nodes.emplace_back();
    SimTK::Vec3 lo(kInf), hi(-kInf), clo(kInf), chi(-kInf);
    for (int i = begin; i < end; ++i) {
        const Aabb& b = items[m_order[i]];
        for (int k = 0; k < 3; ++k) {
            lo[k] = std::min(lo[k], b.centre[k] - b.half[k]);
            hi[k] = std::max(hi[k], b.centre[k] + b.half[k]);
            clo[k] = std::min(clo[k], b.centre[k]);
            chi[k] = std::max(chi[k], b.centre[k]);
        }
    }
    m_nodes[index].box = Aabb::fromCorners(lo - SimTK::Vec3(pad), hi + SimTK::Vec3(pad));
    m_nodes[index].spread = 0.5 * SimTK::max(chi - clo);
    if (end - begin <= maxLeafSize) {
        m_nodes[index].first = begin;
        m_nodes[index].count = end - begin;
        return index;
    }
    const SimTK::Vec3 span = chi - clo;
    const int axis =
        span[0] >= span[1] ? (span[0] >= span[2] ? 0 : 2) : (span[1] >= span[2] ? 1 : 2);
    const int mid = (begin + end) / 2;
    std::nth_element(m_order.begin() + begin, m_order.begin() + mid, m_order.begin() + end,
                     [&](int a, int b) { return items[a].centre[axis] < items[b].centre[axis]; });
    build(begin, mid, items, pad, maxLeafSize);  // left child = index + 1
    const int right = build(mid, end, items, pad, maxLeafSize);
    m_nodes[index].first = right;
    m_nodes[index].count = 0;
    return index;
}

double calcMaxDisplacement(const SimTK::Transform& X_0, const SimTK::Transform& X_1, const Aabb& box) {
    const SimTK::Mat33 dR = X_1.R().asMat33() - X_0.R().asMat33();
    const SimTK::Vec3 dp = dR * box.centre + (X_1.p() - X_0.p());
    double largest = 0;
    for (int corner = 0; corner < 8; ++corner) {
        SimTK::Vec3 q = box.half;
        for (int i = 0; i < 3; ++i)
            if (corner & (1 << i)) q[i] = -q[i];
        largest = std::max(largest, (dp + dR * q).normSqr());
    }
    return std::sqrt(largest);
}

TriangleBvh::TriangleBvh(const SurfaceMesh& mesh)
    : m_boxes(calcTriangleBoxes(mesh)), m_tree(m_boxes, 1e-9 * std::max(mesh.calcExtent(), 1e-3), kMaxTrianglesPerLeaf) {
    m_tri.reserve(mesh.getNumElements());
    for (int i = 0; i < mesh.getNumElements(); ++i) {
        const auto& t = mesh.triangles[i];
        const SimTK::Vec3& a = mesh.vertices[t[0]];
        m_tri.push_back({a, mesh.vertices[t[1]] - a, mesh.vertices[t[2]] - a,
                         SimTK::Vec3(mesh.normals[i])});
    }
}

bool TriangleBvh::findFirstHit(const SimTK::Vec3& origin, const SimTK::Vec3& dir, double tMin,
                               double tMax, RayFacing facing, int hint, RayHit* hit) const {
    RayHit best;
    best.t = tMax;
    auto consider = [&](int tri) {
        double t;
        if (intersectTriangle(tri, origin, dir, tMin, best.t, facing, &t) && isBetter(t, tri, best)) {
            best.triangle = tri;
            best.t = t;
        }
    };
    if (hint >= 0 && hint < getNumTriangles()) consider(hint);
    const auto& nodes = m_tree.getNodes();
    const auto& order = m_tree.getOrder();
    if (nodes.empty()) return false;

    SimTK::Vec3 inv;
    for (int k = 0; k < 3; ++k) inv[k] = dir[k] != 0 ? 1.0 / dir[k] : kInf;
    std::pair<int, double> stack[64];  // (node, entry t); depth is log2(n / 4)
    int top = 0;
    if (const double t0 = enterBox(nodes[0].box, origin, dir, inv, tMin, best.t); t0 < kInf)
        stack[top++] = {0, t0};
    while (top > 0) {
        const auto [index, tEnter] = stack[--top];
        if (tEnter > best.t) continue;  // a closer hit was found since the push
        const AabbTree::Node& nd = nodes[index];
        if (nd.count > 0) {
            for (int i = nd.first; i < nd.first + nd.count; ++i) consider(order[i]);
            continue;
        }
        // Nearer child on top of the stack so best.t tightens early.
        int near = index + 1, far = nd.first;
        double tNear = enterBox(nodes[near].box, origin, dir, inv, tMin, best.t);
        double tFar = enterBox(nodes[far].box, origin, dir, inv, tMin, best.t);
        if (tFar < tNear) {
            std::swap(near, far);
            std::swap(tNear, tFar);
        }
        if (tFar < kInf) stack[top++] = {far, tFar};
        if (tNear < kInf) stack[top++] = {near, tNear};
    }
    if (best.triangle < 0) return false;
    *hit = best;
    return true;
}

}  // namespace kneewear
