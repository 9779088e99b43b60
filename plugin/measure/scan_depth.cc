#include "measure/scan_depth.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <optional>

#include "measure/point_index.h"

namespace kneewear {
namespace {

// The median distance from a point to its nearest neighbour, over up to
// 2000 evenly spread points (m).
double calcMedianSpacing(const PointIndex& index) {
    const std::vector<SimTK::Vec3>& p = index.getPoints();
    std::vector<double> d;
    const size_t stride = std::max<size_t>(1, p.size() / 2000);
    for (size_t i = 0; i < p.size(); i += stride) {
        double nearest = SimTK::Infinity;
        for (int j : index.findWithin(p[i], 2e-3))
            if (static_cast<size_t>(j) != i) nearest = std::min(nearest, (p[j] - p[i]).norm());
        if (std::isfinite(nearest)) d.push_back(nearest);
    }
    if (d.empty()) return 2e-3;
    std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
    return d[d.size() / 2];
}

double calcCircumradius(const SurfaceMesh& mesh, int e) {
    double r = 0;
    for (int k = 0; k < 3; ++k) r = std::max(r, (mesh.vertices[mesh.triangles[e][k]] - mesh.centroids[e]).norm());
    return r;
}

}  // namespace

namespace {

// A scan point near an element: its height along the normal and its
// position across the element (m).
struct LocalPoint {
    double h, s, t;
};

// Whether (s, t) lies in the triangle with corners a, b, c (same coordinates).
bool isInTriangle(const SimTK::Vec2& p, const SimTK::Vec2& a, const SimTK::Vec2& b, const SimTK::Vec2& c) {
    const auto cross = [](const SimTK::Vec2& u, const SimTK::Vec2& v) { return u[0] * v[1] - u[1] * v[0]; };
    const double d1 = cross(b - a, p - a), d2 = cross(c - b, p - b), d3 = cross(a - c, p - c);
    return (d1 >= 0 && d2 >= 0 && d3 >= 0) || (d1 <= 0 && d2 <= 0 && d3 <= 0);
}

// The height at (0, 0) of the least-squares plane h = a + b s + c t through
// `points`, or nothing when they are too few or lie to one side (mean offset
// over half of `radius`).
std::optional<double> fitHeightAtCentre(const std::vector<LocalPoint>& points, int minPoints, double radius) {
    if (static_cast<int>(points.size()) < minPoints) return std::nullopt;
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    SimTK::Vec2 offset(0);
    for (const LocalPoint& p : points) {
        const Eigen::Vector3d row(1, p.s, p.t);
        A += row * row.transpose();
        b += row * p.h;
        offset += SimTK::Vec2(p.s, p.t) / static_cast<double>(points.size());
    }
    if (offset.norm() > 0.5 * radius) return std::nullopt;
    const Eigen::FullPivLU<Eigen::Matrix3d> lu(A);
    // Points on one line fix no plane: their mean height, then.
    return lu.rank() == 3 ? lu.solve(b)(0) : b(0) / points.size();
}

}  // namespace

ScanDepths calcScanDepths(const SurfaceMesh& reference, const std::vector<SimTK::Vec3>& alignedScan,
                          const DepthOptions& options) {
    const PointIndex index(alignedScan);
    ScanDepths out;
    out.footprintRadius = options.footprintRadius > 0 ? options.footprintRadius : 1.5 * calcMedianSpacing(index);
    const int n = reference.getNumElements();
    out.depth.assign(n, 0.0);
    out.hasData.assign(n, 0);
    out.numPoints.assign(n, 0);
    for (int e = 0; e < n; ++e) {
        const SimTK::Vec3& c = reference.centroids[e];
        const SimTK::UnitVec3& normal = reference.normals[e];
        const SimTK::UnitVec3 u1 = normal.perp();
        const SimTK::Vec3 u2 = SimTK::cross(normal, u1);
        const auto across = [&](const SimTK::Vec3& d) { return SimTK::Vec2(~u1 * d, ~u2 * d); };
        SimTK::Vec2 corner[3];
        for (int k = 0; k < 3; ++k) corner[k] = across(reference.vertices[reference.triangles[e][k]] - c);
        const double circumradius = calcCircumradius(reference, e);
        const double disc = std::max(out.footprintRadius, circumradius);
        std::vector<LocalPoint> inTriangle, inDisc;
        for (int i : index.findWithin(c, std::hypot(disc, options.maxNormalDistance))) {
            const SimTK::Vec3 d = alignedScan[i] - c;
            const LocalPoint p{~normal * d, ~u1 * d, ~u2 * d};
            if (std::abs(p.h) > options.maxNormalDistance || p.s * p.s + p.t * p.t > disc * disc) continue;
            inDisc.push_back(p);
            if (isInTriangle({p.s, p.t}, corner[0], corner[1], corner[2])) inTriangle.push_back(p);
        }
        // The element's own footprint; a disc about it where the scan is too sparse for that.
        const bool own = static_cast<int>(inTriangle.size()) >= options.minPoints;
        const std::optional<double> h = own ? fitHeightAtCentre(inTriangle, options.minPoints, circumradius)
                                            : fitHeightAtCentre(inDisc, options.minPoints, disc);
        out.numPoints[e] = static_cast<int>(own ? inTriangle.size() : inDisc.size());
        if (!h) continue;
        out.depth[e] = -*h;
        out.hasData[e] = 1;
    }
    return out;
}

}  // namespace kneewear
