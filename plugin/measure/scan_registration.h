// Rigid registration of a scanned insert onto its unworn reference surface
// on the regions that did not wear: a coarse alignment, then clipped
// point-to-plane ICP that leaves out every point deeper than the unworn
// surface's scatter and a margin around them (the wear scars), recomputed
// each iteration as the alignment improves.
//
// Residual of scan point x (aligned) against its nearest reference element
// (centroid c, outward normal n): r = n . (x - c), negative below the
// reference (material lost). Each iteration solves the linearized 6x6 least
// squares for a small rotation w about the used points' mean o and a
// translation t: min sum (r + ((x - o) x n) . w + n . t)^2 (Chen & Medioni
// 1992, point-to-plane).
#pragma once

#include <string>
#include <vector>

#include "common/simbody.h"
#include "mesh/surface_mesh.h"

namespace kneewear {

struct RegistrationOptions {
    /// A point is deep (a scar's) when r < median(r) - max(depthThreshold, 3
    /// robust SD of r): m.
    double depthThreshold = 2e-5;
    double growRadius = 1e-3;      ///< m: the scars' margin also left out
    /// The rest is clipped at this many robust SDs of r about its median
    /// (at least 0.1 um): symmetric, so scatter does not bias the fit.
    double clipSds = 3;
    /// m: points farther than this along the normal are other surfaces (the
    /// insert's sides, its underside, a fixture), never wear.
    double maxNormalDistance = 3e-3;
    int maxIterations = 60;
    int maxPoints = 60000;         ///< scan points used (evenly subsampled)
    /// Per reference element, 1 where it is known to be unworn: only points
    /// over those align the scan (empty: every element may).
    std::vector<char> unwornMask;
};

struct ScanRegistration {
    SimTK::Transform X_RS;         ///< the scan's frame S in the reference's R
    double rmsUnworn = 0;          ///< m: RMS of r over the points that aligned it
    /// Of the 6x6 normal matrix, the rotation scaled by the points' RMS
    /// radius: large when the unworn regions do not fix every direction (the
    /// default insert's dished condyles, nearly surfaces of revolution about
    /// one axis: 4e4; a flat plate: 1e15). Over 1e6 is warned of.
    double conditionNumber = 0;
    int iterations = 0;
    int numPoints = 0;             ///< scan points considered
    int numUsed = 0;               ///< that aligned the scan, at the end
    int numDeep = 0;               ///< left out as scars (with their margin)
    int numOtherSurface = 0;       ///< over no reference element, or beyond maxNormalDistance
    std::string start;             ///< the coarse alignment that won
    std::vector<std::string> warnings;
};

/// Registers `scanInS` (m) onto `reference` (m). Throws std::invalid_argument
/// when too few points (under 100) lie over the reference at every start.
ScanRegistration registerScan(const SurfaceMesh& reference, const std::vector<SimTK::Vec3>& scanInS,
                              const RegistrationOptions& options = {});

}  // namespace kneewear
