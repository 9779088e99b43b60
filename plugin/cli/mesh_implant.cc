// `kneewear mesh implant`: writes the parametric cruciate-retaining implant
// (plugin/mesh/implant_geometry.h) as binary STL in millimetres.
#include <filesystem>

#include "cli/commands.h"
#include "mesh/implant_geometry.h"
#include "mesh/mesh_writer.h"

namespace kneewear::cli {

int runMeshImplant(const std::string& outDir, std::ostream& out) {
    std::filesystem::create_directories(outDir);
    const CruciateRetainingImplantSpec spec;
    const ImplantMeshes m = makeCruciateRetainingImplant(spec);
    const struct {
        const SurfaceMesh& mesh;
        const char* file;
    } files[] = {{m.femoral, "femoral_component.stl"},
                 {m.insertSurface, "insert_articular.stl"},
                 {m.insertBacking, "insert_backing.stl"}};
    for (const auto& f : files) {
        writeSurfaceMesh(f.mesh, outDir + "/" + f.file, MeshFormat::StlBinary, LengthUnit::Millimetre);
        out << outDir << "/" << f.file << ": " << f.mesh.getNumElements() << " triangles\n";
    }
    out << "flexion axis " << spec.calcFlexionAxisHeight() * 1e3 << " mm above the insert underside\n";
    return 0;
}

}  // namespace kneewear::cli
