// `kneewear mesh implant [--variant NAME]`: writes the parametric
// cruciate-retaining implant or a named variant (plugin/mesh/implant_geometry.h)
// as binary STL in millimetres.
#include <filesystem>

#include "cli/commands.h"
#include "common/input_error.h"
#include "mesh/implant_geometry.h"
#include "mesh/mesh_writer.h"

namespace kneewear::cli {

void writeImplant(const CruciateRetainingImplantSpec& spec, const std::string& outDir, std::ostream& out) {
    std::error_code ec;
    std::filesystem::create_directories(outDir, ec);
    if (ec) throw InputError(outDir, "output folder cannot be created: " + ec.message(), "Choose a writable --out folder");
    const ImplantMeshes m = makeCruciateRetainingImplant(spec);
    for (const ImplantFile& f : getImplantFiles(m)) {
        writeSurfaceMesh(f.mesh, outDir + "/" + f.name, MeshFormat::StlBinary, LengthUnit::Millimetre);
        out << outDir << "/" << f.name << ": " << f.mesh.getNumElements() << " triangles\n";
    }
    out << "flexion axis " << spec.calcFlexionAxisHeight() * 1e3 << " mm above the insert underside\n";
}

int runMeshImplant(const std::string& outDir, const std::string& variant, std::ostream& out) {
    writeImplant(makeImplantVariant(variant), outDir, out);
    return 0;
}

}  // namespace kneewear::cli
