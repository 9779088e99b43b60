// libFuzzer: the mesh loader (assimp STL/OBJ/PLY, weld, checks) on any bytes.
#include "common/input_error.h"
#include "fuzz_input.h"
#include "mesh/surface_mesh.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string path = kneewear::fuzz::writeInput(data, size, {".stl", ".obj", ".ply"});
    if (path.empty()) return 0;
    try {
        kneewear::MeshBuildLog log;
        kneewear::loadSurfaceMesh(path, {kneewear::LengthUnit::Millimetre, {}}, &log);
    } catch (const kneewear::InputError&) {
    }
    return 0;
}
