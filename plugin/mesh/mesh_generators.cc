#include "mesh/mesh_generators.h"

#include <cmath>
#include <functional>
#include <map>

namespace kneewear {
void appendGridPatch(std::vector<SimTK::Vec3>& vertices, std::vector<std::array<int, 3>>& triangles,
                     int nu, int nv, const std::function<SimTK::Vec3(double, double)>& f,
                     const SimTK::Vec3& outward) {
    const int base = static_cast<int>(vertices.size());
    for (int j = 0; j <= nv; ++j)
        for (int i = 0; i <= nu; ++i) vertices.push_back(f(double(i) / nu, double(j) / nv));
    bool flip = false;
    if (outward.normSqr() > 0) {
        const SimTK::Vec3 du = f(0.51, 0.5) - f(0.49, 0.5), dv = f(0.5, 0.51) - f(0.5, 0.49);
        flip = SimTK::dot(SimTK::cross(du, dv), outward) < 0;
    }
    auto at = [&](int i, int j) { return base + j * (nu + 1) + i; };
    for (int j = 0; j < nv; ++j)
        for (int i = 0; i < nu; ++i) {
            std::array<int, 3> a{at(i, j), at(i + 1, j), at(i + 1, j + 1)};
            std::array<int, 3> b{at(i, j), at(i + 1, j + 1), at(i, j + 1)};
            if (flip) {
                std::swap(a[1], a[2]);
                std::swap(b[1], b[2]);
            }
            triangles.push_back(a);
            triangles.push_back(b);
        }
}

SurfaceMesh makeRectangleMesh(double lx, double ly, int nx, int ny) {
    std::vector<SimTK::Vec3> v;
    std::vector<std::array<int, 3>> t;
    appendGridPatch(v, t, nx, ny, [&](double u, double w) {
        return SimTK::Vec3((u - 0.5) * lx, (w - 0.5) * ly, 0);
    });
    return buildSurfaceMesh(v, t, "rectangle");
}

SurfaceMesh makeDiscMesh(double radius, int cells, const SimTK::Vec3& normal) {
    std::vector<SimTK::Vec3> v;
    std::vector<std::array<int, 3>> t;
    appendGridPatch(v, t, cells, cells, [&](double u, double w) {
        const double X = 2 * u - 1, Y = 2 * w - 1;
        return SimTK::Vec3(radius * X * std::sqrt(1 - Y * Y / 2), radius * Y * std::sqrt(1 - X * X / 2), 0);
    }, normal);
    return buildSurfaceMesh(v, t, "disc");
}

SurfaceMesh makeSlabMesh(double lx, double ly, double thickness, int nx, int ny) {
    std::vector<SimTK::Vec3> v;
    std::vector<std::array<int, 3>> t;
    const double x0 = -lx / 2, y0 = -ly / 2, z0 = -thickness;
    auto lerp = [](double a, double b, double s) { return a + (b - a) * s; };
    // Each face is parameterised so that (d/du x d/dv) points outward; the
    // shared boundary vertices coincide and are welded.
    appendGridPatch(v, t, nx, ny, [&](double u, double w) {  // top, +z
        return SimTK::Vec3(lerp(x0, -x0, u), lerp(y0, -y0, w), 0);
    });
    appendGridPatch(v, t, ny, nx, [&](double u, double w) {  // bottom, -z
        return SimTK::Vec3(lerp(x0, -x0, w), lerp(y0, -y0, u), z0);
    });
    appendGridPatch(v, t, nx, 1, [&](double u, double w) {  // -y
        return SimTK::Vec3(lerp(x0, -x0, u), y0, lerp(z0, 0, w));
    });
    appendGridPatch(v, t, nx, 1, [&](double u, double w) {  // +y
        return SimTK::Vec3(lerp(x0, -x0, u), -y0, lerp(0, z0, w));
    });
    appendGridPatch(v, t, ny, 1, [&](double u, double w) {  // -x
        return SimTK::Vec3(x0, lerp(y0, -y0, u), lerp(0, z0, w));
    });
    appendGridPatch(v, t, ny, 1, [&](double u, double w) {  // +x
        return SimTK::Vec3(-x0, lerp(y0, -y0, u), lerp(z0, 0, w));
    });
    return buildSurfaceMesh(v, t, "slab");
}

SurfaceMesh makeIcosphereMesh(double radius, int levels) {
    const double g = (1 + std::sqrt(5.0)) / 2;
    std::vector<SimTK::Vec3> v = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0},
                                  {0, -1, g}, {0, 1, g}, {0, -1, -g}, {0, 1, -g},
                                  {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
    std::vector<std::array<int, 3>> t = {
        {0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
        {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
        {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
    for (SimTK::Vec3& p : v) p = p.normalize();
    for (int level = 0; level < levels; ++level) {
        std::map<std::pair<int, int>, int> midpoint;
        auto mid = [&](int a, int b) {
            auto key = std::minmax(a, b);
            auto it = midpoint.find(key);
            if (it != midpoint.end()) return it->second;
            v.push_back((v[a] + v[b]).normalize());
            return midpoint[key] = static_cast<int>(v.size()) - 1;
        };
        std::vector<std::array<int, 3>> finer;
        finer.reserve(4 * t.size());
        for (const auto& f : t) {
            const int ab = mid(f[0], f[1]), bc = mid(f[1], f[2]), ca = mid(f[2], f[0]);
            finer.push_back({f[0], ab, ca});
            finer.push_back({f[1], bc, ab});
            finer.push_back({f[2], ca, bc});
            finer.push_back({ab, bc, ca});
        }
        t = std::move(finer);
    }
    for (SimTK::Vec3& p : v) p *= radius;
    return buildSurfaceMesh(v, t, "icosphere");
}

SurfaceMesh makeCylinderMesh(double radius, double length, int around, int along) {
    std::vector<SimTK::Vec3> v;
    std::vector<std::array<int, 3>> t;
    // Side: u around the y axis, w along +y; (d/du x d/dw) points outward
    // when the angle runs from +z towards +x.
    appendGridPatch(v, t, around, along, [&](double u, double w) {
        const double a = 2 * SimTK::Pi * u;
        return SimTK::Vec3(radius * std::sin(a), (w - 0.5) * length, radius * std::cos(a));
    });
    for (int end : {-1, 1}) {
        const int centre = static_cast<int>(v.size());
        v.emplace_back(0, end * length / 2, 0);
        for (int i = 0; i < around; ++i) {
            const double a0 = 2 * SimTK::Pi * i / around, a1 = 2 * SimTK::Pi * (i + 1) / around;
            const int p0 = static_cast<int>(v.size());
            v.emplace_back(radius * std::sin(a0), end * length / 2, radius * std::cos(a0));
            v.emplace_back(radius * std::sin(a1), end * length / 2, radius * std::cos(a1));
            if (end > 0) t.push_back({centre, p0, p0 + 1});
            else t.push_back({centre, p0 + 1, p0});
        }
    }
    return buildSurfaceMesh(v, t, "cylinder", MeshBuildOptions{1e-12 * std::max(radius, length) + 1e-15, false});
}

}  // namespace kneewear
