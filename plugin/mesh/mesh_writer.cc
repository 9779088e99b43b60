#include "mesh/mesh_writer.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iomanip>

#include "common/input_error.h"

namespace kneewear {

void writeSurfaceMesh(const SurfaceMesh& mesh, const std::string& path, MeshFormat format,
                      LengthUnit unit) {
    const double s = 1.0 / getMetresPer(unit);
    std::ofstream out(path, format == MeshFormat::StlBinary ? std::ios::binary : std::ios::out);
    if (!out) throw InputError(path, "cannot be opened for writing", "Check the folder exists and is writable");
    out << std::setprecision(17);
    switch (format) {
    case MeshFormat::StlAscii:
        out << "solid kneewear\n";
        for (int e = 0; e < mesh.getNumElements(); ++e) {
            const SimTK::UnitVec3& n = mesh.normals[e];
            out << " facet normal " << n[0] << ' ' << n[1] << ' ' << n[2] << "\n  outer loop\n";
            for (int v : mesh.triangles[e]) {
                const SimTK::Vec3 p = s * mesh.vertices[v];
                out << "   vertex " << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
            }
            out << "  endloop\n endfacet\n";
        }
        out << "endsolid kneewear\n";
        break;
    case MeshFormat::StlBinary: {
        char header[80] = {};
        std::strncpy(header, "kneewear binary STL", sizeof header - 1);
        out.write(header, sizeof header);
        const std::uint32_t count = static_cast<std::uint32_t>(mesh.getNumElements());
        out.write(reinterpret_cast<const char*>(&count), 4);
        for (int e = 0; e < mesh.getNumElements(); ++e) {
            float rec[12];
            for (int k = 0; k < 3; ++k) rec[k] = static_cast<float>(mesh.normals[e][k]);
            for (int j = 0; j < 3; ++j)
                for (int k = 0; k < 3; ++k)
                    rec[3 + 3 * j + k] = static_cast<float>(s * mesh.vertices[mesh.triangles[e][j]][k]);
            out.write(reinterpret_cast<const char*>(rec), sizeof rec);
            const std::uint16_t attributes = 0;
            out.write(reinterpret_cast<const char*>(&attributes), 2);
        }
        break;
    }
    case MeshFormat::Obj:
        out << "# kneewear, unit " << getName(unit) << '\n';
        for (const SimTK::Vec3& v : mesh.vertices)
            out << "v " << s * v[0] << ' ' << s * v[1] << ' ' << s * v[2] << '\n';
        for (const auto& t : mesh.triangles)
            out << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
        break;
    case MeshFormat::Ply:
        out << "ply\nformat ascii 1.0\ncomment kneewear, unit " << getName(unit)
            << "\nelement vertex " << mesh.vertices.size()
            << "\nproperty double x\nproperty double y\nproperty double z\nelement face "
            << mesh.getNumElements() << "\nproperty list uchar int vertex_indices\nend_header\n";
        for (const SimTK::Vec3& v : mesh.vertices)
            out << s * v[0] << ' ' << s * v[1] << ' ' << s * v[2] << '\n';
        for (const auto& t : mesh.triangles) out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
        break;
    }
    out.close();  // the last buffered bytes are written here: check after
    if (!out) throw InputError(path, "write failed (disk full?)", "Free space or choose another folder");
}

}  // namespace kneewear
