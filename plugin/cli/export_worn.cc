// `kneewear export worn RUN_DIR --out FILE`: the insert's articular surface
// after the run in RUN_DIR (its checkpoint), in the insert file's own frame
// and unit, so it overlays the user's CAD and scans (measure/worn_surface.h).
// The study must be the one the run used (its fingerprint is compared). With
// --simulation N, the surface after that simulation (its .vtp's depths).
#include <filesystem>
#include <iostream>

#include "cli/commands.h"
#include "common/input_error.h"
#include "machine/knee_study.h"
#include "measure/run_damage.h"
#include "measure/worn_surface.h"
#include "mesh/mesh_writer.h"

namespace kneewear::cli {
namespace {

MeshFormat getMeshFormat(const std::string& path) {
    const std::string ext = std::filesystem::path(path).extension().string();
    if (ext == ".stl") return MeshFormat::StlBinary;
    if (ext == ".ply") return MeshFormat::Ply;
    if (ext == ".obj") return MeshFormat::Obj;
    throw InputError(path, "has the extension '" + ext + "'", "Name an .stl, .ply or .obj file");
}

}  // namespace

int runExportWorn(const std::string& runDir, const std::string& studyPath, const std::vector<std::string>& overrides,
                  const std::string& part, bool byElement, int simulation, const std::string& outPath, std::ostream& out) {
    const MeshFormat format = getMeshFormat(outPath);
    const Study study = readStudy(studyPath, overrides);
    if (study.insertMesh.empty())
        throw InputError(studyPath, "names no implant.insert", "Export the worn insert of a knee study's run");
    const KneeImplant implant = loadKneeImplant(study);
    const DamageState state = readRunDamage(runDir, study, implant, simulation);  // checks the run is the study's
    const std::vector<double> depths = getWornDepths(state, parseWornPart(part));
    const SurfaceMesh wornInC =
        byElement ? calcWornSurfaceByElement(implant.insertInI, depths) : calcWornSurfaceByVertex(implant.insertInI, depths);
    // Back into the file's frame (in metres; the writer converts to its unit).
    writeSurfaceMesh(transformSurfaceMesh(wornInC, ~study.insertPlacement.X_CM), outPath, format, study.insertPlacement.unit);
    double deepest = 0;
    for (const double d : depths) deepest = std::max(deepest, d);
    out << "kneewear export worn: " << outPath << ": the insert's articular surface after " << state.cycles / 1e6
        << " Mc (" << state.simulations << " simulations), " << part << " taken off "
        << (byElement ? "element by element" : "by vertex (area-weighted)") << ", deepest " << deepest * 1e3
        << " mm, in " << study.insertMesh << "'s frame and unit\n";
    return 0;
}

}  // namespace kneewear::cli
