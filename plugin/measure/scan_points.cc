#include "measure/scan_points.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/input_error.h"
#include "mesh/surface_mesh.h"

namespace kneewear {
namespace {

std::string getLowerExtension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    return ext;
}

// Rows of x y z (m after `scale`); the first row may be a header.
std::vector<SimTK::Vec3> readTextPoints(const std::string& path, double scale) {
    std::ifstream in(path);
    if (!in) throw InputError(path, "cannot be opened for reading", "Check the path and its permissions");
    std::vector<SimTK::Vec3> points;
    int lineNumber = 0;
    bool headerAllowed = true;
    for (std::string line; std::getline(in, line);) {
        ++lineNumber;
        if (const size_t hash = line.find('#'); hash != std::string::npos) line.resize(hash);
        std::replace_if(line.begin(), line.end(), [](char c) { return c == ',' || c == ';' || c == '\t' || c == '\r'; }, ' ');
        std::istringstream row(line);
        std::string first;
        if (!(row >> first)) continue;
        row.seekg(0);
        double x, y, z;
        if (!(row >> x >> y >> z)) {
            if (headerAllowed) {
                headerAllowed = false;
                continue;
            }
            throw InputError(path + ":" + std::to_string(lineNumber), "is not a row of three numbers (x y z)",
                             "Give each point as x y z, separated by spaces, tabs, commas or semicolons");
        }
        headerAllowed = false;
        const SimTK::Vec3 p(scale * x, scale * y, scale * z);
        if (!p.isFinite())
            throw InputError(path + ":" + std::to_string(lineNumber), "holds a coordinate that is not finite", "Remove it");
        points.push_back(p);
    }
    if (points.empty()) throw InputError(path, "holds no points", "Give one point per row: x y z");
    return points;
}

}  // namespace

std::vector<SimTK::Vec3> sampleTriangles(const std::vector<SimTK::Vec3>& vertices,
                                         const std::vector<std::array<int, 3>>& triangles, double spacing) {
    std::vector<SimTK::Vec3> points;
    for (const std::array<int, 3>& t : triangles) {
        const SimTK::Vec3 &a = vertices[t[0]], &b = vertices[t[1]], &c = vertices[t[2]];
        const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
        const int n = std::max(1, static_cast<int>(std::ceil(longest / spacing)));
        const SimTK::Vec3 u = (b - a) / n, v = (c - a) / n;
        for (int i = 0; i < n; ++i)
            for (int j = 0; i + j < n; ++j) {
                points.push_back(a + (i + 1.0 / 3) * u + (j + 1.0 / 3) * v);                        // upward
                if (i + j < n - 1) points.push_back(a + (i + 2.0 / 3) * u + (j + 2.0 / 3) * v);  // downward
            }
    }
    return points;
}

ScanPoints loadScanPoints(const std::string& path, LengthUnit unit, double spacing) {
    const std::string ext = getLowerExtension(path);
    ScanPoints scan;
    if (ext == ".xyz" || ext == ".txt" || ext == ".csv") {
        scan.points = readTextPoints(path, getMetresPer(unit));
        return scan;
    }
    if (ext != ".stl" && ext != ".obj" && ext != ".ply")
        throw InputError(path, "has extension '" + ext + "', which is not a scan format kneewear reads",
                         "Give a mesh (.stl, .obj, .ply) or points (.ply without faces, .xyz, .txt, .csv)");
    int numFaces = 0;
    if (ext == ".ply") scan.points = loadMeshFileVertices(path, unit, &numFaces);
    if (ext == ".ply" && numFaces == 0) return scan;  // a point cloud
    MeshLoadOptions options;
    options.unit = unit;
    const SurfaceMesh mesh = loadSurfaceMesh(path, options);
    scan.points = sampleTriangles(mesh.vertices, mesh.triangles, spacing);
    scan.fromMesh = true;
    scan.numTriangles = mesh.getNumElements();
    return scan;
}

}  // namespace kneewear
