// A parametric cruciate-retaining knee implant: femoral condyles and a
// fairly flat tibial insert, from named geometric parameters (method.md
// section 7 gives realistic values; those are the defaults).
//
// Femoral component (frame F: origin on the flexion axis, x anterior, y
// medial-lateral, z superior). Each condyle is a torus patch: its lowest
// line is a circle of the sagittal radius about the flexion axis (a
// single-radius design, so the contact geometry holds through flexion), its
// cross-section a circle of the frontal radius. Sagittal angle phi runs from
// the distal point (0) towards posterior (> 0).
//
// Insert (frame I: origin at the centre of its flat underside, x anterior,
// z superior). Articular surface z = t0 + (Rs - sqrt(Rs^2 - x^2)) +
// (Rf - sqrt(Rf^2 - (y - yc)^2)), yc = +-dwellSpacing/2 by side; the two
// dishes meet at a ridge on y = 0. Backing: the plane z = 0.
#pragma once

#include <array>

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

    double insertSagittalRadius = 0.058;    ///< at the dwell point
    double insertFrontalRadius = 0.120;     ///< nearly flat (> 100 mm)
    double dwellSpacing = 0.049;            ///< between dwell points (ML)
    double insertWidth = 0.080;             ///< ML extent
    double insertLength = 0.053;            ///< AP extent
    double dwellThickness = 0.007;          ///< polyethylene under the dwell points
    int insertCellsMl = 100;
    int insertCellsAp = 66;                 ///< 2 x 100 x 66 = 13,200 articular triangles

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

/// A mesh of the implant and its file name in meshes/default/.
struct ImplantFile {
    const SurfaceMesh& mesh;
    const char* name;
};

/// The three meshes with the file names `kneewear mesh implant` writes.
std::array<ImplantFile, 3> getImplantFiles(const ImplantMeshes& meshes);

}  // namespace kneewear
