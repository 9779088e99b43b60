#include "mesh/surface_mesh.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <unordered_map>

#include "common/input_error.h"
#include "mesh/ply_header.h"

namespace kneewear {
namespace {

constexpr double kMaxCoordinate = 1e3;  // m

// Welds positions closer than `tol` by hashing onto a grid of that size and
// checking the 27 neighbouring cells, so points straddling a cell face merge.
std::vector<int> weldVertices(const std::vector<SimTK::Vec3>& positions, double tol,
                              std::vector<SimTK::Vec3>& welded) {
    struct KeyHash {
        size_t operator()(const std::array<long long, 3>& k) const {
            // Unsigned arithmetic: wraps instead of overflowing.
            const auto u = [](long long v) { return static_cast<unsigned long long>(v); };
            return static_cast<size_t>(u(k[0]) * 73856093ULL ^ u(k[1]) * 19349663ULL ^
                                       u(k[2]) * 83492791ULL);
        }
    };
    std::unordered_map<std::array<long long, 3>, std::vector<int>, KeyHash> grid;
    std::vector<int> remap(positions.size());
    for (size_t i = 0; i < positions.size(); ++i) {
        const SimTK::Vec3& p = positions[i];
        const std::array<long long, 3> key{std::llround(p[0] / tol), std::llround(p[1] / tol),
                                           std::llround(p[2] / tol)};
        int found = -1;
        for (int dx = -1; dx <= 1 && found < 0; ++dx)
            for (int dy = -1; dy <= 1 && found < 0; ++dy)
                for (int dz = -1; dz <= 1 && found < 0; ++dz) {
                    auto it = grid.find({key[0] + dx, key[1] + dy, key[2] + dz});
                    if (it == grid.end()) continue;
                    for (int w : it->second)
                        if ((welded[w] - p).normSqr() <= tol * tol) {
                            found = w;
                            break;
                        }
                }
        if (found < 0) {
            found = static_cast<int>(welded.size());
            welded.push_back(p);
            grid[key].push_back(found);
        }
        remap[i] = found;
    }
    return remap;
}

}  // namespace

double SurfaceMesh::calcTotalArea() const {
    double sum = 0;
    for (double a : areas) sum += a;
    return sum;
}

double SurfaceMesh::calcExtent() const {
    if (vertices.empty()) return 0;
    SimTK::Vec3 lo = vertices[0], hi = vertices[0];
    for (const SimTK::Vec3& v : vertices)
        for (int k = 0; k < 3; ++k) {
            lo[k] = std::min(lo[k], v[k]);
            hi[k] = std::max(hi[k], v[k]);
        }
    return SimTK::max(hi - lo);
}

SurfaceMesh buildSurfaceMesh(const std::vector<SimTK::Vec3>& positions,
                             const std::vector<std::array<int, 3>>& triangles,
                             const std::string& source, const MeshBuildOptions& options,
                             MeshBuildLog* log) {
    MeshBuildLog local;
    MeshBuildLog& out = log ? *log : local;
    out = MeshBuildLog{};
    out.numInputTriangles = static_cast<int>(triangles.size());

    for (size_t i = 0; i < positions.size(); ++i) {
        if (!positions[i].isFinite()) {
            std::ostringstream msg;
            msg << "vertex " << i << " has a non-finite coordinate (" << positions[i] << ")";
            throw InputError(source, msg.str(), "Re-export the mesh; NaN/Inf are not geometry");
        }
        // Beyond a kilometre no implant is meant, and the weld grid's integer
        // keys (coordinate / tolerance) would overflow.
        if (std::max({std::abs(positions[i][0]), std::abs(positions[i][1]), std::abs(positions[i][2])}) > kMaxCoordinate) {
            std::ostringstream msg;
            msg << "vertex " << i << " at (" << positions[i] << ") m is more than " << kMaxCoordinate
                << " m from the origin";
            throw InputError(source, msg.str(), "Check the mesh unit (mm or m) and that the file is not corrupt");
        }
    }
    for (size_t t = 0; t < triangles.size(); ++t)
        for (int k = 0; k < 3; ++k)
            if (triangles[t][k] < 0 || triangles[t][k] >= static_cast<int>(positions.size()))
                throw InputError(source,
                                 "triangle " + std::to_string(t) + " refers to vertex " +
                                     std::to_string(triangles[t][k]) + " of " +
                                     std::to_string(positions.size()),
                                 "The file is corrupt; re-export it");
    if (!(options.weldTolerance >= 1e-14))
        throw InputError(source, "weld tolerance " + std::to_string(options.weldTolerance) +
                                     " m is below 1e-14 m",
                         "Use a small positive tolerance such as 1e-9 m");

    SurfaceMesh mesh;
    mesh.source = source;
    const std::vector<int> remap = weldVertices(positions, options.weldTolerance, mesh.vertices);
    out.numWeldedVertices = static_cast<int>(positions.size() - mesh.vertices.size());

    // A triangle is degenerate when welded vertices repeat or its area is
    // negligible against its longest edge (a needle or a point).
    for (const auto& tri : triangles) {
        std::array<int, 3> t{remap[tri[0]], remap[tri[1]], remap[tri[2]]};
        if (options.flipNormals) std::swap(t[1], t[2]);
        const SimTK::Vec3 &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]],
                          &c = mesh.vertices[t[2]];
        const SimTK::Vec3 cross = SimTK::cross(b - a, c - a);
        const double twiceArea = cross.norm();
        const double longest =
            std::max({(b - a).normSqr(), (c - b).normSqr(), (a - c).normSqr()});
        if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] || twiceArea <= 1e-12 * longest) {
            ++out.numDegenerateDropped;
            continue;
        }
        mesh.triangles.push_back(t);
        mesh.centroids.push_back((a + b + c) / 3.0);
        mesh.normals.push_back(SimTK::UnitVec3(cross / twiceArea, true));
        mesh.areas.push_back(0.5 * twiceArea);
    }
    if (mesh.triangles.empty())
        throw InputError(source,
                         "no usable triangles (" + std::to_string(out.numInputTriangles) +
                             " read, " + std::to_string(out.numDegenerateDropped) +
                             " degenerate)",
                         "Check that the file holds a surface mesh, not points or lines");

    // Coincident duplicates (the same three vertices, either winding) would
    // count their area twice: an input error, never a silent doubling.
    std::map<std::array<int, 3>, size_t> seen;
    for (size_t i = 0; i < mesh.triangles.size(); ++i) {
        std::array<int, 3> key = mesh.triangles[i];
        std::sort(key.begin(), key.end());
        const auto [it, added] = seen.emplace(key, i);
        if (!added) {
            size_t count = 0;
            std::set<std::array<int, 3>> distinct;
            for (const auto& t : mesh.triangles) {
                std::array<int, 3> k = t;
                std::sort(k.begin(), k.end());
                count += !distinct.insert(k).second;
            }
            throw InputError(source,
                             "holds " + std::to_string(count) + " duplicate triangle(s) on the same vertices (kept triangle " +
                                 std::to_string(i) + " repeats triangle " + std::to_string(it->second) + ")",
                             "Remove the duplicates; each would count its area twice");
        }
    }

    // Consistent orientation: two triangles sharing an edge must traverse it
    // in opposite directions.
    std::map<std::pair<int, int>, std::array<int, 2>> edgeUse;  // (lo,hi) -> {forward, backward}
    for (const auto& t : mesh.triangles)
        for (int k = 0; k < 3; ++k) {
            const int u = t[k], v = t[(k + 1) % 3];
            auto& use = edgeUse[{std::min(u, v), std::max(u, v)}];
            ++use[u < v ? 0 : 1];
        }
    for (const auto& [edge, use] : edgeUse) {
        if (use[0] + use[1] > 2) ++out.numNonManifoldEdges;
        else if (use[0] == 2 || use[1] == 2) ++out.numInconsistentEdges;
    }
    if (out.numDegenerateDropped > 0)
        out.warnings.push_back(source + ": dropped " + std::to_string(out.numDegenerateDropped) +
                               " degenerate triangle(s)");
    if (out.numInconsistentEdges > 0)
        out.warnings.push_back(source + ": " + std::to_string(out.numInconsistentEdges) +
                               " edge(s) where neighbouring triangles have opposite "
                               "orientation; normals are inconsistent. Repair the mesh "
                               "so all triangles wind the same way");
    if (out.numNonManifoldEdges > 0)
        out.warnings.push_back(source + ": " + std::to_string(out.numNonManifoldEdges) +
                               " edge(s) shared by more than two triangles");
    return mesh;
}

namespace {

// Appends the triangles of `node`'s meshes and its children's, in ground
// coordinates (the nodes' transforms composed) scaled to metres; polygons
// as fans. Throws InputError for an index beyond its mesh's vertices.
void appendSceneTriangles(const aiScene& scene, const aiNode& node, aiMatrix4x4 X, int depth, double scale,
                          const std::string& path, std::vector<SimTK::Vec3>& positions,
                          std::vector<std::array<int, 3>>& triangles) {
    if (depth > 64) throw InputError(path, "has a scene graph deeper than 64 nodes", "Export a flat mesh");
    X = X * node.mTransformation;
    for (unsigned k = 0; k < node.mNumMeshes; ++k) {
        if (node.mMeshes[k] >= scene.mNumMeshes) continue;  // ValidateDS rejects these; keep it local
        const aiMesh& am = *scene.mMeshes[node.mMeshes[k]];
        const int base = static_cast<int>(positions.size());
        for (unsigned v = 0; v < am.mNumVertices; ++v) {
            const aiVector3D p = X * am.mVertices[v];
            positions.emplace_back(scale * p.x, scale * p.y, scale * p.z);
        }
        for (unsigned f = 0; f < am.mNumFaces; ++f) {
            const aiFace& face = am.mFaces[f];
            for (unsigned i = 0; i < face.mNumIndices; ++i)
                if (face.mIndices[i] >= am.mNumVertices)
                    throw InputError(path,
                                     "face " + std::to_string(f) + " refers to vertex " + std::to_string(face.mIndices[i]) +
                                         " of " + std::to_string(am.mNumVertices),
                                     "The file is corrupt; re-export it");
            // Points and lines are not surface; polygons become fans.
            for (unsigned i = 2; i < face.mNumIndices; ++i)
                triangles.push_back({base + static_cast<int>(face.mIndices[0]),
                                     base + static_cast<int>(face.mIndices[i - 1]),
                                     base + static_cast<int>(face.mIndices[i])});
        }
    }
    for (unsigned c = 0; c < node.mNumChildren; ++c)
        if (node.mChildren[c])
            appendSceneTriangles(scene, *node.mChildren[c], X, depth + 1, scale, path, positions, triangles);
}

// A binary STL is an 80-byte header, a triangle count and 50 bytes per
// triangle; assimp answers a truncated one with "Failed to determine STL
// storage representation", which names neither the cause nor the sizes.
void checkBinaryStlSize(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext != ".stl") return;
    std::ifstream in(path, std::ios::binary);
    std::string head(84, '\0');
    in.read(&head[0], 84);
    head.resize(static_cast<size_t>(in.gcount()));
    const size_t start = head.find_first_not_of(" \t\r\n");
    if (start != std::string::npos && head.compare(start, 5, "solid") == 0 &&
        head.find('\0') == std::string::npos)
        return;  // ASCII STL: assimp's parser reports its own line errors
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    if (ec) return;
    if (head.size() < 84)
        throw InputError(path, "is " + std::to_string(size) + " bytes, too short for a binary STL (84-byte header) " +
                                   "and not an ASCII STL (no 'solid' at the start)",
                         "The file is truncated or not an STL; re-export it");
    std::uint32_t count = 0;
    for (int i = 0; i < 4; ++i) count |= static_cast<std::uint32_t>(static_cast<unsigned char>(head[80 + i])) << (8 * i);
    const std::uintmax_t expected = 84 + 50ull * count;
    if (size < expected)
        throw InputError(path, "binary STL declares " + std::to_string(count) + " triangles (" +
                                   std::to_string(expected) + " bytes) but has " + std::to_string(size) +
                                   " bytes: it is truncated",
                         "Re-export or re-copy the file");
}

// The file line of the first "nan" or "inf" in a text mesh file, or 0.
int findNonFiniteLine(const std::string& path) {
    std::ifstream in(path);
    std::string line;
    for (int lineNo = 1; std::getline(in, line); ++lineNo) {
        if (line.find('\0') != std::string::npos) return 0;  // binary
        std::string lower = line;
        for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        if (lower.find("nan") != std::string::npos || lower.find("inf") != std::string::npos) return lineNo;
    }
    return 0;
}

// The file through assimp, after the checks that keep assimp from hanging or
// aborting on malformed files. Throws InputError naming the file.
const aiScene& readMeshScene(const std::string& path, Assimp::Importer& importer, unsigned flags) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!fs::exists(path, ec))
        throw InputError(path, "file does not exist", "Check the path");
    if (!fs::is_regular_file(path, ec)) throw InputError(path, "is not a regular file (a directory?)", "Name a mesh file");
    if (!std::ifstream(path).good())
        throw InputError(path, "file cannot be opened for reading", "Check its permissions");

    checkPlyHeader(path);  // before assimp, which can hang on a malformed one
    checkBinaryStlSize(path);
    // Only assimp's validation: its triangulation and pre-transform steps
    // abort the process on some malformed files (found by fuzzing), so
    // polygons are fanned and node transforms applied here.
    const aiScene* scene = importer.ReadFile(path, flags);
    if (!scene || !scene->mRootNode)
        throw InputError(path, std::string("cannot be read as a triangle mesh: ") + importer.GetErrorString(),
                         "Use STL (ASCII or binary), OBJ or PLY");
    return *scene;
}

}  // namespace

std::vector<SimTK::Vec3> loadMeshFileVertices(const std::string& path, LengthUnit unit, int* numFaces) {
    Assimp::Importer importer;
    // Without assimp's validation, which refuses a mesh without faces (a point cloud).
    const aiScene& scene = readMeshScene(path, importer, 0);
    if (numFaces) *numFaces = 0;
    for (unsigned m = 0; m < scene.mNumMeshes && numFaces; ++m) *numFaces += static_cast<int>(scene.mMeshes[m]->mNumFaces);
    const double scale = getMetresPer(unit);
    std::vector<SimTK::Vec3> points;
    for (unsigned m = 0; m < scene.mNumMeshes; ++m)
        for (unsigned v = 0; v < scene.mMeshes[m]->mNumVertices; ++v) {
            const aiVector3D& p = scene.mMeshes[m]->mVertices[v];
            points.emplace_back(scale * p.x, scale * p.y, scale * p.z);
        }
    for (const SimTK::Vec3& p : points)
        if (!p.isFinite()) throw InputError(path, "a vertex coordinate is not finite (NaN or Inf)", "Re-export the file");
    if (points.empty()) throw InputError(path, "contains no vertices", "Export the points or the surface");
    return points;
}

SurfaceMesh loadSurfaceMesh(const std::string& path, const MeshLoadOptions& options,
                            MeshBuildLog* log) {
    Assimp::Importer importer;
    const aiScene* scene = &readMeshScene(path, importer, aiProcess_ValidateDataStructure);

    const double scale = getMetresPer(options.unit);
    std::vector<SimTK::Vec3> positions;
    std::vector<std::array<int, 3>> triangles;
    appendSceneTriangles(*scene, *scene->mRootNode, aiMatrix4x4(), 0, scale, path, positions, triangles);
    if (triangles.empty())
        throw InputError(path, "contains no triangles",
                         "Export the surface as a triangle mesh (STL, OBJ or PLY)");
    for (const SimTK::Vec3& p : positions)
        if (!p.isFinite())
            if (const int line = findNonFiniteLine(path))
                throw InputError(path + ":" + std::to_string(line), "a vertex coordinate is not finite (NaN or Inf)",
                                 "Re-export the mesh; NaN/Inf are not geometry");

    SurfaceMesh mesh = buildSurfaceMesh(positions, triangles, path, options.build, log);

    // An implant is 40-100 mm across. Three orders of magnitude off means the
    // unit is wrong; a smaller discrepancy is only suspicious.
    const double extent = mesh.calcExtent();
    const double extentInFileUnits = extent / scale;
    const LengthUnit other = options.unit == LengthUnit::Millimetre ? LengthUnit::Metre
                                                                     : LengthUnit::Millimetre;
    const std::string fix = std::string("If the file is in ") + getName(other) +
                            ", set its unit to \"" + getName(other) + "\"";
    std::ostringstream what;
    what << "extent " << extentInFileUnits << ' ' << getName(options.unit);
    if (options.unit != LengthUnit::Millimetre) what << " (" << extent * 1e3 << " mm)";
    what << " for a unit of " << getName(options.unit);
    if (extent > 10.0 || extent < 1e-4)
        throw InputError(path, what.str() + " is three orders of magnitude off an implant's 40-100 mm",
                         fix);
    if ((extent > 0.5 || extent < 5e-3) && log)
        log->warnings.push_back(path + ": " + what.str() +
                                " looks unusual for an implant (40-100 mm). " + fix);
    return mesh;
}

SurfaceMesh transformSurfaceMesh(const SurfaceMesh& mesh, const SimTK::Transform& X) {
    SurfaceMesh out = mesh;
    for (SimTK::Vec3& v : out.vertices) v = X * v;
    for (SimTK::Vec3& c : out.centroids) c = X * c;
    for (SimTK::UnitVec3& n : out.normals) n = X.R() * n;
    return out;
}

}  // namespace kneewear
