// `kneewear mesh implant [--variant NAME]`: writes the parametric
// cruciate-retaining implant or a named variant (plugin/mesh/implant_geometry.h)
// as binary STL in millimetres.
#include <filesystem>

#include "cli/commands.h"
#include "common/folder_lock.h"
#include "common/input_error.h"
#include "mesh/implant_geometry.h"
#include "mesh/mesh_writer.h"

namespace kneewear::cli {

void writeImplant(const CruciateRetainingImplantSpec& spec, const std::string& outDir, bool overwrite,
                  std::ostream& out) {
    const FolderLock lock(outDir);
    std::error_code ec;
    const ImplantMeshes m = makeCruciateRetainingImplant(spec);
    // As `kneewear run`: files of an earlier export are replaced only when asked.
    std::string existing;
    for (const ImplantFile& f : getImplantFiles(m))
        if (std::filesystem::exists(outDir + "/" + f.name, ec)) existing += (existing.empty() ? "" : ", ") + std::string(f.name);
    if (!existing.empty() && !overwrite)
        throw InputError(outDir, "holds files the export would replace (" + existing + ")",
                         "Choose another --out, or pass --overwrite to replace them");
    for (const ImplantFile& f : getImplantFiles(m)) {
        writeSurfaceMesh(f.mesh, outDir + "/" + f.name, MeshFormat::StlBinary, LengthUnit::Millimetre);
        out << outDir << "/" << f.name << ": " << f.mesh.getNumElements() << " triangles\n";
    }
    out << "flexion axis " << spec.calcFlexionAxisHeight() * 1e3 << " mm above the insert underside\n";
}

int runMeshImplant(const std::string& outDir, const std::string& variant, bool overwrite, std::ostream& out) {
    writeImplant(makeImplantVariant(variant), outDir, overwrite, out);
    return 0;
}

}  // namespace kneewear::cli
