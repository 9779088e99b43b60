// The elastic foundation against the FE layer at one frame of a rig
// (kneewear verify fe): the FE layer under the rigid surface at the frame's
// pose (the same relative pose), and moved along the layer's z until it
// carries the EF's axial force (the load-matched pose; the VV moment balance
// is not re-solved). Per region and in total: force along the layer's z,
// contact area (the nodal areas of the nodes in contact), peak pressure
// (nodal force over nodal area).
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
};

struct FeVerification {
    std::vector<std::string> regions;     ///< the contact's region names, then "total"
    std::vector<RegionLoad> ef, feSamePose, feLoadMatched;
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

/// At `frame` (realized to Position) of the rig whose contact is `contact`,
/// with `depths` (m per layer-surface vertex, straight down to the backing).
FeVerification verifyFoundation(const ElasticFoundationContact& contact, const SimTK::State& frame,
                                const std::vector<double>& depths, const FeVerificationOptions& options);

}  // namespace kneewear
