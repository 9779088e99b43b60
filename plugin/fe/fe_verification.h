// The elastic foundation against the FE layer at one frame of a rig
// (kneewear verify fe): the FE layer under the rigid surface at the frame's
// pose (the same relative pose), and moved along the layer's z until it
// carries the EF's axial force (the load-matched pose; the VV moment balance
// is not re-solved). Per region and in total: force along the layer's z,
// contact area (EF: the elements in contact; FE: the nodal areas, a third of
// each triangle around a node, of the nodes in contact), peak and mean
// pressure (FE: nodal force over nodal area), centre of pressure; for the
// load-matched FE layer also its subsurface stresses (von Mises and maximum
// shear at each wedge's centre).
#pragma once

#include <string>
#include <vector>

#include "contact/elastic_foundation_contact.h"
#include "fe/layer_contact.h"

namespace kneewear {

struct RegionLoad {
    double force = 0;          ///< N along the layer's -z (pressing it)
    double contactArea = 0;    ///< m^2
    double peakPressure = 0;   ///< Pa
    double meanPressure = 0;   ///< Pa: force over contact area (0 without contact)
    SimTK::Vec2 centreOfPressure{SimTK::NaN};  ///< m: the pressure-weighted mean of x, y in the layer's frame
};

/// The elastic foundation at a frame: per region (the contact's names) then
/// the total, and each layer element's pressure (Pa).
struct FoundationField {
    std::vector<RegionLoad> loads;
    std::vector<double> elementPressure;
};

/// One FE contact solution: per region then the total, each top vertex's
/// pressure (Pa, nodal force over nodal area) and each articular element's
/// (the mean of its three vertices').
struct FeContactField {
    std::vector<RegionLoad> loads;
    std::vector<double> nodalPressure, elementPressure;
};

/// The largest von Mises and maximum shear stresses (Pa) over the wedges of
/// a region, and how deep (m, the wedge centre below the articular surface
/// straight above it) and where (m, the layer's frame) they are.
struct SubsurfaceStress {
    double vonMises = 0, vonMisesDepth = 0;
    double maxShear = 0, maxShearDepth = 0;
    SimTK::Vec3 vonMisesAt{SimTK::NaN};
};

struct FeLayerVerification {
    TraySupport tray = TraySupport::Bonded;
    LayerMesh mesh;
    FeContactField samePose, loadMatched;
    std::vector<SubsurfaceStress> subsurface;     ///< of loadMatched, per region then the total
    std::vector<double> wedgeVonMises, wedgeMaxShear, wedgeDepth;  ///< Pa, Pa, m per wedge, of loadMatched
    double approach = 0;                  ///< m: the load-matched pose's move along -z from the frame's
    double factorSeconds = 0, solveSeconds = 0, factorNonzeros = 0;
    int numCandidates = 0, freeDofs = 0;
};

struct FeVerificationOptions {
    int layers = 6;
    TraySupport tray = TraySupport::Bonded;
    double youngsModulus = 463e6, poissonsRatio = 0.46;  ///< Pa, -
    double candidateMargin = 0.3e-3;      ///< m: top nodes within this of the rigid surface are candidates
};

/// The elastic foundation's loads at `frame` (realized to Velocity).
FoundationField summarizeFoundation(const ElasticFoundationContact& contact, const SimTK::State& frame);

/// The contact's rigid surface at `frame` in the layer body's frame (m).
SurfaceMesh findRigidSurfaceInLayer(const ElasticFoundationContact& contact, const SimTK::State& frame);

/// The FE layer below `topInI` (the articular surface, m, the layer's frame;
/// `regions` label its elements), `depths` deep (m per vertex, straight down
/// to the backing), under `rigidInI` as it stands and moved down to carry
/// `load` (N > 0). Throws std::runtime_error when no top node is within
/// the candidate margin of the rigid surface (naming the closest gap), when
/// a node outside the margin ends up pressed through it (the contact
/// outgrew its candidates), and as LayerContactProblem does.
FeLayerVerification verifyFeLayer(const SurfaceMesh& topInI, const ContactRegions& regions,
                                  const std::vector<double>& depths, const SurfaceMesh& rigidInI, double load,
                                  const FeVerificationOptions& options);

}  // namespace kneewear
