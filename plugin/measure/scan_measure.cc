#include "measure/scan_measure.h"

namespace kneewear {

ScanMeasure measureScan(const SurfaceMesh& reference, const ContactRegions& regions,
                        const std::vector<SimTK::Vec3>& scan, const ScanMeasureOptions& options) {
    ScanMeasure out;
    out.registration = registerScan(reference, scan, options.registration);
    std::vector<SimTK::Vec3> aligned(scan.size());
    for (size_t i = 0; i < scan.size(); ++i) aligned[i] = out.registration.X_RS * scan[i];
    out.depths = calcScanDepths(reference, aligned, options.depth);
    DamageState measured(reference.getNumElements());
    measured.wearDepth = out.depths.depth;  // 0 where there is no data
    out.measures = calcDamageMeasures(measured, reference, regions, options.detectionThreshold);
    out.elementsWithData.assign(regions.names.size() + 1, 0);
    out.elements.assign(regions.names.size() + 1, 0);
    for (int e = 0; e < reference.getNumElements(); ++e)
        for (const size_t k : {static_cast<size_t>(regions.labels[e]), regions.names.size()}) {
            ++out.elements[k];
            out.elementsWithData[k] += out.depths.hasData[e];
        }
    return out;
}

}  // namespace kneewear
