#include "mesh/implant_geometry.h"

#include <cmath>

#include "mesh/mesh_generators.h"

namespace kneewear {
ImplantMeshes makeCruciateRetainingImplant(const CruciateRetainingImplantSpec& s) {
    ImplantMeshes out;
    {
        std::vector<SimTK::Vec3> v;
        std::vector<std::array<int, 3>> t;
        const double Rs = s.femoralSagittalRadius, rf = s.femoralFrontalRadius;
        for (int side : {-1, 1}) {
            const double yc = side * s.condyleSpacing / 2;
            const auto p = [&](double u, double w) {
                const double phi = s.femoralArcAnterior + u * (s.femoralArcPosterior - s.femoralArcAnterior);
                const double psi = (2 * w - 1) * s.femoralFrontalHalfAngle;
                const SimTK::Vec3 d(-std::sin(phi), 0, -std::cos(phi));  // from the axis, in the sagittal plane
                return SimTK::Vec3(0, yc, 0) + (Rs - rf) * d + rf * (std::cos(psi) * d + SimTK::Vec3(0, std::sin(psi), 0));
            };
            appendGridPatch(v, t, s.femoralSagittalCells, s.femoralFrontalCells, p, SimTK::Vec3(0, 0, -1));
        }
        out.femoral = buildSurfaceMesh(v, t, "femoral component (generated)");
    }
    {
        std::vector<SimTK::Vec3> v;
        std::vector<std::array<int, 3>> t;
        const double Rs = s.insertSagittalRadius, Rf = s.insertFrontalRadius;
        const auto p = [&](double u, double w) {
            const double x = (u - 0.5) * s.insertLength, y = (w - 0.5) * s.insertWidth;
            const double yc = (y < 0 ? -1 : 1) * s.dwellSpacing / 2;
            return SimTK::Vec3(x, y,
                               s.dwellThickness + (Rs - std::sqrt(Rs * Rs - x * x)) +
                                   (Rf - std::sqrt(Rf * Rf - (y - yc) * (y - yc))));
        };
        appendGridPatch(v, t, s.insertCellsAp, s.insertCellsMl, p, SimTK::Vec3(0, 0, 1));
        out.insertSurface = buildSurfaceMesh(v, t, "insert articular surface (generated)");
    }
    {
        std::vector<SimTK::Vec3> v;
        std::vector<std::array<int, 3>> t;
        appendGridPatch(v, t, 8, 8,
                    [&](double u, double w) {
                        // Wider than the insert: inward normals at the sloped rim lean outward.
                        return SimTK::Vec3((u - 0.5) * s.insertLength * 2, (w - 0.5) * s.insertWidth * 2, 0);
                    },
                    SimTK::Vec3(0, 0, -1));
        out.insertBacking = buildSurfaceMesh(v, t, "insert backing (generated)");
    }
    return out;
}

std::array<ImplantFile, 3> getImplantFiles(const ImplantMeshes& m) {
    return {ImplantFile{m.femoral, "femoral_component.stl"}, ImplantFile{m.insertSurface, "insert_articular.stl"},
            ImplantFile{m.insertBacking, "insert_backing.stl"}};
}

}  // namespace kneewear
