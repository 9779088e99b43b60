// Damage measured from a scanned insert, exactly as a run reports its
// prediction (kneewear measure): the scan registered onto the unworn
// reference on its unworn regions (scan_registration.h), each element's depth
// over its footprint (scan_depth.h), then per region the damage depth (max),
// damage area (elements deeper than the detection threshold) and damage
// volume (sum of depth x area; signed, so the scan's scatter does not add up
// to a volume), over the elements the scan covers. A scan cannot tell wear
// from creep: what it measures is the damage, with whatever creep recovered
// between unloading and scanning missing (docs/method.md section 8,
// assumption 4, assumes none recovers).
#pragma once

#include <vector>

#include "contact/contact_report.h"
#include "damage/damage_analysis.h"
#include "measure/scan_depth.h"
#include "measure/scan_registration.h"

namespace kneewear {

struct ScanMeasureOptions {
    RegistrationOptions registration;
    DepthOptions depth;
    double detectionThreshold = 1e-5;  ///< m: deeper elements count toward the area
};

struct ScanMeasure {
    ScanRegistration registration;
    ScanDepths depths;
    /// Per region (regions.names order), then the total: only the damage
    /// fields are measured (wear fields hold the same, since a scan cannot
    /// separate them).
    std::vector<DamageMeasures> measures;
    std::vector<int> elementsWithData;  ///< per region, then the total
    std::vector<int> elements;          ///< per region, then the total
};

/// Measures `scan` (m, in the reference's frame or near it) against
/// `reference` (m) split into `regions`. Throws std::invalid_argument as
/// registerScan does.
ScanMeasure measureScan(const SurfaceMesh& reference, const ContactRegions& regions,
                        const std::vector<SimTK::Vec3>& scan, const ScanMeasureOptions& options = {});

}  // namespace kneewear
