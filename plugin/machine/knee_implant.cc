#include "machine/knee_implant.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "mesh/triangle_bvh.h"

namespace kneewear {

double KneeImplant::calcInsertWidth() const {
    const auto [lo, hi] = std::minmax_element(insertInI.vertices.begin(), insertInI.vertices.end(),
                                              [](const SimTK::Vec3& a, const SimTK::Vec3& b) { return a[1] < b[1]; });
    return insertInI.vertices.empty() ? 0 : (*hi)[1] - (*lo)[1];
}

ZeroPoseGap calcZeroPoseGap(const KneeImplant& implant) {
    const SurfaceMesh insertInG = transformSurfaceMesh(implant.insertInI, implant.X_GI0);
    double top = -std::numeric_limits<double>::infinity(), bottom = std::numeric_limits<double>::infinity();
    std::vector<SimTK::Vec3> femoralInG;
    for (const SimTK::Vec3& p : implant.femoralInF.vertices) femoralInG.push_back(implant.X_GF0 * p);
    for (const SimTK::Vec3& p : femoralInG) top = std::max(top, p[2]), bottom = std::min(bottom, p[2]);
    for (const SimTK::Vec3& p : insertInG.vertices) top = std::max(top, p[2]), bottom = std::min(bottom, p[2]);
    const double above = top + 1e-3, length = top - bottom + 2e-3;  // every ray starts above both surfaces
    const TriangleBvh bvh(insertInG);
    const size_t regions = std::max<size_t>(1, implant.regions.names.size());
    ZeroPoseGap gap;
    gap.perRegion.assign(regions, std::numeric_limits<double>::infinity());
    gap.least = std::numeric_limits<double>::infinity();
    int hint = -1;
    for (const SimTK::Vec3& p : femoralInG) {
        RayHit hit;
        if (!bvh.findFirstHit(SimTK::Vec3(p[0], p[1], above), SimTK::Vec3(0, 0, -1), 0, length, RayFacing::Any, hint, &hit))
            continue;
        hint = hit.triangle;
        const double height = p[2] - (above - hit.t);
        const size_t r = implant.regions.labels.empty() ? 0 : static_cast<size_t>(implant.regions.labels[hit.triangle]);
        gap.perRegion[r] = std::min(gap.perRegion[r], height);
        gap.least = std::min(gap.least, height);
        ++gap.numOverInsert;
    }
    if (gap.numOverInsert == 0)
        throw std::invalid_argument("calcZeroPoseGap: no femoral vertex is over the insert at the zero pose; expected "
                                    "the femoral component above the insert along the machine's z");
    return gap;
}

std::unique_ptr<ElasticFoundationContact> makeKneeContact(SimTK::GeneralForceSubsystem& forces,
                                                          const SimTK::MobilizedBody& femur,
                                                          const SimTK::MobilizedBody& insert,
                                                          const KneeImplant& implant,
                                                          std::shared_ptr<const DamageField> damage) {
    ElasticFoundationParameters params;
    params.material = implant.material;
    params.thickness = implant.thickness;
    params.regions = implant.regions;
    params.damage = std::move(damage);
    params.numThreads = implant.contactThreads;
    return std::make_unique<ElasticFoundationContact>(forces, femur, implant.femoralInF, insert, implant.insertInI,
                                                      std::move(params));
}

}  // namespace kneewear
