#include "mesh/implant_geometry.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "mesh/mesh_generators.h"

namespace kneewear {
namespace {

// Direction from an arc's centre at sagittal tangent angle phi.
SimTK::Vec3 calcSagittalDirection(double phi) { return SimTK::Vec3(-std::sin(phi), 0, -std::cos(phi)); }

// The lowest line C(phi) of a condyle of distal radius R: the distal arc
// about the flexion axis, then each posterior arc from the centre that keeps
// the curve tangent-continuous, O_{k+1} = O_k + (R_k - R_{k+1}) d(start_{k+1}).
SimTK::Vec3 calcLowestLine(const CruciateRetainingImplantSpec& s, double R, double phi) {
    SimTK::Vec3 centre(0);
    double radius = R;
    for (const CruciateRetainingImplantSpec::Arc& arc : s.femoralPosteriorArcs) {
        if (phi <= arc.startAngle) break;
        centre += (radius - arc.radius) * calcSagittalDirection(arc.startAngle);
        radius = arc.radius;
    }
    return centre + radius * calcSagittalDirection(phi);
}

// Eminence height e(y) (m): a flat top and straight flanks, each flank
// through the point where the inner femoral fillet's tangent has the
// flank's slope, moved `eminencePlay` towards the centre.
double calcEminence(const CruciateRetainingImplantSpec& s, double y) {
    if (!(s.eminenceHeight > 0)) return 0;
    const double a = s.eminenceFlankAngle, rf = s.femoralFrontalRadius;
    // Fillet point with slope tan(a): lateral w0 + rf sin a from the condyle
    // centre, risen rf (1 - cos a) above its lowest point.
    const double yTouch = s.condyleSpacing / 2 - (s.femoralFrontalFlatHalfWidth + rf * std::sin(a)) - s.eminencePlay;
    const double zTouch = rf * (1 - std::cos(a));
    // Flank: e = zTouch + (yTouch - |y|) tan a, clamped to [0, height].
    return std::clamp(zTouch + (yTouch - std::abs(y)) * std::tan(a), 0.0, s.eminenceHeight);
}

}  // namespace

ImplantMeshes makeCruciateRetainingImplant(const CruciateRetainingImplantSpec& s) {
    ImplantMeshes out;
    {
        std::vector<SimTK::Vec3> v;
        std::vector<std::array<int, 3>> t;
        const double rf = s.femoralFrontalRadius, w0 = s.femoralFrontalFlatHalfWidth;
        // Frontal profile parameter: the flat, then the fillet's arc length.
        const double halfLength = w0 + rf * s.femoralFrontalHalfAngle;
        for (int side : {-1, 1}) {
            const double yc = side * s.condyleSpacing / 2;
            const double R = side > 0 && s.femoralSagittalRadiusPlusY > 0 ? s.femoralSagittalRadiusPlusY
                                                                           : s.femoralSagittalRadius;
            const auto p = [&](double u, double w) {
                const double phi = s.femoralArcAnterior + u * (s.femoralArcPosterior - s.femoralArcAnterior);
                const double arc = (2 * w - 1) * halfLength;
                const double psi = std::max(0.0, std::abs(arc) - w0) / rf;
                const double lateral = std::copysign(std::min(std::abs(arc), w0) + rf * std::sin(psi), arc);
                const double rise = rf * (1 - std::cos(psi));
                return calcLowestLine(s, R, phi) - rise * calcSagittalDirection(phi) + SimTK::Vec3(0, yc + lateral, 0);
            };
            appendGridPatch(v, t, s.femoralSagittalCells, s.femoralFrontalCells, p, SimTK::Vec3(0, 0, -1));
        }
        out.femoral = buildSurfaceMesh(v, t, "femoral component (generated)");
    }
    {
        std::vector<SimTK::Vec3> v;
        std::vector<std::array<int, 3>> t;
        const double Rs = s.insertSagittalRadius, Rf = s.insertFrontalRadius;
        // A smaller +y condyle sits higher: its dish rises by the difference,
        // on a ramp across the ridge (|y| < 8 mm, between the condyles) so
        // the surface stays a height field with upward normals.
        const double raisePlusY =
            s.femoralSagittalRadiusPlusY > 0 ? s.femoralSagittalRadius - s.femoralSagittalRadiusPlusY : 0.0;
        const auto calcRaise = [&](double y) { return raisePlusY * std::clamp((y + 0.008) / 0.016, 0.0, 1.0); };
        const auto p = [&](double u, double w) {
            const double x = (u - 0.5) * s.insertLength, y = (w - 0.5) * s.insertWidth;
            const double yc = (y < 0 ? -1 : 1) * s.dwellSpacing / 2;
            const double frontal = Rf > 0 ? Rf - std::sqrt(Rf * Rf - (y - yc) * (y - yc)) : 0.0;
            return SimTK::Vec3(x, y,
                               s.dwellThickness + calcRaise(y) + (Rs - std::sqrt(Rs * Rs - x * x)) +
                                   frontal + calcEminence(s, y));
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

CruciateRetainingImplantSpec makeImplantVariant(const std::string& name) {
    CruciateRetainingImplantSpec s;
    const double deg = SimTK::Pi / 180;
    if (name == "default") return s;
    if (name == "flat-on-flat") {
        // Flat condyles on flat dishes (frontal plane), 5 mm fillets, the
        // notch riding on a 2 mm eminence with 0.3 mm of side play.
        s.femoralFrontalFlatHalfWidth = 0.008;
        s.femoralFrontalRadius = 0.005;
        s.femoralFrontalHalfAngle = 60 * deg;
        s.femoralFrontalCells = 32;
        s.insertFrontalRadius = 0;
        s.eminenceHeight = 0.002;
        s.eminencePlay = 3e-4;
        return s;
    }
    if (name == "low-conformity") {
        s.insertSagittalRadius = s.femoralSagittalRadius / 0.5;
        return s;
    }
    if (name == "j-curve") {
        s.femoralPosteriorArcs = {{0.030, 20 * deg}, {0.020, 60 * deg}};
        s.femoralSagittalCells = 200;
        return s;
    }
    if (name == "asymmetric") {
        s.femoralSagittalRadiusPlusY = 0.034;
        return s;
    }
    if (name == "coarse" || name == "fine") {
        s.insertCellsMl = name == "coarse" ? 42 : 220;  // 2 x 42 x 35 = 2,940; 2 x 220 x 140 = 61,600
        s.insertCellsAp = name == "coarse" ? 35 : 140;
        return s;
    }
    std::string names;
    for (const std::string& n : getImplantVariantNames()) names += (names.empty() ? "" : ", ") + n;
    throw std::invalid_argument("makeImplantVariant: unknown variant '" + name + "'; expected one of " + names);
}

const std::vector<std::string>& getImplantVariantNames() {
    static const std::vector<std::string> names = {"default",    "flat-on-flat", "low-conformity", "j-curve",
                                                   "asymmetric", "coarse",       "fine"};
    return names;
}

std::array<ImplantFile, 3> getImplantFiles(const ImplantMeshes& m) {
    return {ImplantFile{m.femoral, "femoral_component.stl"}, ImplantFile{m.insertSurface, "insert_articular.stl"},
            ImplantFile{m.insertBacking, "insert_backing.stl"}};
}

}  // namespace kneewear
