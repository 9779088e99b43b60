// A parametric cruciate-retaining knee implant: femoral condyles and a
// fairly flat tibial insert, from named geometric parameters (docs/method.md
// section 7 gives realistic values; those are the defaults).
//
// Femoral component (frame F: origin on the flexion axis, x anterior, y
// medial-lateral, z superior). Each condyle sweeps its frontal profile along
// its lowest line, a sagittal curve of tangent angle phi from the distal
// point (0) towards posterior (> 0):
//     P(phi, s) = C(phi) - g(s) d(phi) + (yc + l(s)) y,   d = (-sin phi, 0, -cos phi),
// C on arc k: O_k + R_k d, the first (distal) arc about the flexion axis, each
// next centre O_{k+1} = O_k + (R_k - R_{k+1}) d(phi_k) so the J-curve is
// tangent-continuous. By default a single radius (the contact geometry holds
// through flexion) and a circular frontal profile (a torus: l = rf sin psi,
// g = rf (1 - cos psi)); a flat profile of half-width w0 has fillets of
// radius rf at its edges (l = +-(w0 + rf sin psi), g = rf (1 - cos psi)).
//
// Insert (frame I: origin at the centre of its flat underside, x anterior,
// z superior). Articular surface z = t0 + (Rs - sqrt(Rs^2 - x^2)) +
// (Rf - sqrt(Rf^2 - (y - yc)^2)) + e(y), yc = +-dwellSpacing/2 by side; the
// two dishes meet at a ridge on y = 0 (Rf = 0: a flat frontal profile). The
// optional eminence e(y) is a ridge of flat top and straight flanks placed
// so that its flanks meet the femoral fillets after `eminencePlay` of ML
// travel. Backing: the plane z = 0.
//
// Named variants (makeImplantVariant) make the families the solver is
// tested on: flat-on-flat with a tight eminence, low conformity, a
// three-radius J-curve, asymmetric condyles, coarse and fine inserts.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "mesh/surface_mesh.h"

namespace kneewear {

/// Geometry of the implant. Lengths m, angles rad.
struct CruciateRetainingImplantSpec {
    double femoralSagittalRadius = 0.038;   ///< distal-to-posterior radius
    double femoralFrontalRadius = 0.022;    ///< condyle cross-section radius
    double condyleSpacing = 0.050;          ///< between condyle centres (ML)
    double femoralArcAnterior = -0.61;      ///< sagittal patch start (rad; -35 deg)
    double femoralArcPosterior = 2.0;       ///< sagittal patch end (rad; 115 deg)
    double femoralFrontalHalfAngle = 0.55;  ///< cross-section patch half-angle (rad; 31.5 deg)
    int femoralSagittalCells = 160;
    int femoralFrontalCells = 24;
    /// Frontal profile: 0 for a circle of femoralFrontalRadius; > 0 for a flat
    /// of this half-width with fillets of femoralFrontalRadius (m).
    double femoralFrontalFlatHalfWidth = 0;
    /// J-curve arcs after the distal one, in order: each { radius (m), start
    /// angle (rad) }, running to the next one's start (the last to
    /// femoralArcPosterior); empty: a single radius.
    struct Arc {
        double radius, startAngle;
    };
    std::vector<Arc> femoralPosteriorArcs;
    /// The +y condyle's distal radius if > 0 (an asymmetric component); its
    /// dish on the insert is raised so both condyles touch at zero flexion,
    /// on a ramp across the ridge (m).
    double femoralSagittalRadiusPlusY = 0;

    double insertSagittalRadius = 0.058;    ///< at the dwell point
    double insertFrontalRadius = 0.120;     ///< nearly flat (> 100 mm); 0: flat
    double dwellSpacing = 0.049;            ///< between dwell points (ML)
    double insertWidth = 0.080;             ///< ML extent
    double insertLength = 0.053;            ///< AP extent
    double dwellThickness = 0.007;          ///< polyethylene under the dwell points
    int insertCellsMl = 100;
    int insertCellsAp = 66;                 ///< 2 x 100 x 66 = 13,200 articular triangles
    double eminenceHeight = 0;              ///< m above the dishes; 0: none
    double eminenceFlankAngle = 0.6;        ///< rad from the horizontal (34 deg)
    double eminencePlay = 3e-4;             ///< ML travel (m) before a femoral fillet meets a flank

    /// Height of the flexion axis above the insert underside when the distal
    /// points rest on the dwell points (m).
    double calcFlexionAxisHeight() const { return dwellThickness + femoralSagittalRadius; }
};

struct ImplantMeshes {
    SurfaceMesh femoral;        ///< both condyles, frame F, outward (down-facing) normals
    SurfaceMesh insertSurface;  ///< articular surface, frame I, normals up
    SurfaceMesh insertBacking;  ///< underside, frame I, normals down
};

ImplantMeshes makeCruciateRetainingImplant(const CruciateRetainingImplantSpec& spec);

/// "default", "flat-on-flat" (flat frontal profiles, fillets of 5 mm, a 2 mm
/// eminence with 0.3 mm play), "low-conformity" (sagittal 0.5 instead of
/// 0.66), "j-curve" (38 / 30 / 20 mm, changing at 20 and 60 deg),
/// "asymmetric" (the +y condyle 34 mm), "coarse" (~3k insert triangles),
/// "fine" (~60k). Throws std::invalid_argument naming the variants.
CruciateRetainingImplantSpec makeImplantVariant(const std::string& name);
const std::vector<std::string>& getImplantVariantNames();

/// A mesh of the implant and its file name in meshes/default/.
struct ImplantFile {
    const SurfaceMesh& mesh;
    const char* name;
};

/// The three meshes with the file names `kneewear mesh implant` writes.
std::array<ImplantFile, 3> getImplantFiles(const ImplantMeshes& meshes);

}  // namespace kneewear
