#include "mesh/implant_geometry.h"

#include <gtest/gtest.h>

#include <cmath>

#include "mesh/layer_thickness.h"
#include "mesh/mesh_writer.h"

namespace kneewear {

TEST(ImplantGeometry, NamedParametersShowInTheMeshes) {
    const CruciateRetainingImplantSpec spec;
    const ImplantMeshes m = makeCruciateRetainingImplant(spec);
    EXPECT_GE(m.insertSurface.getNumElements(), 10000);  // issue 4: >= 10k articular triangles
    // Femoral lowest line: a circle of the sagittal radius about the flexion axis.
    for (int e = 0; e < m.femoral.getNumElements(); ++e) {
        const SimTK::Vec3& c = m.femoral.centroids[e];
        EXPECT_LE(std::hypot(c[0], c[2]), spec.femoralSagittalRadius + 1e-9);
        EXPECT_GT(SimTK::dot(SimTK::Vec3(m.femoral.normals[e]), SimTK::Vec3(c[0], 0, c[2])), 0);  // outward
    }
    // Thickness under the dwell points equals dwellThickness (the backing is z = 0).
    const std::vector<double> h = calcThicknessToBacking(m.insertSurface, m.insertBacking);
    double hMin = 1;
    for (double v : h) hMin = std::min(hMin, v);
    EXPECT_NEAR(hMin, spec.dwellThickness, 2e-5);
    for (const SimTK::UnitVec3& n : m.insertSurface.normals) EXPECT_GT(n[2], 0.8);
}

TEST(ImplantGeometry, CommittedMeshesMatchTheGenerator) {
    // meshes/default/ was written by `kneewear mesh implant`; it must be what
    // the generator makes now (binary STL: float32).
    const ImplantMeshes m = makeCruciateRetainingImplant({});
    for (const ImplantFile& f : getImplantFiles(m)) {
        const SurfaceMesh read = loadSurfaceMesh(std::string(KNEEWEAR_SOURCE_DIR "/meshes/default/") + f.name, {});
        ASSERT_EQ(read.getNumElements(), f.mesh.getNumElements()) << f.name;
        for (int e = 0; e < read.getNumElements(); e += 97)
            EXPECT_NEAR((read.centroids[e] - f.mesh.centroids[e]).norm(), 0, 1e-7) << f.name;
    }
}

}  // namespace kneewear
