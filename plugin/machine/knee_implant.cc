#include "machine/knee_implant.h"

#include <algorithm>

namespace kneewear {

double KneeImplant::calcInsertWidth() const {
    const auto [lo, hi] = std::minmax_element(insertInI.vertices.begin(), insertInI.vertices.end(),
                                              [](const SimTK::Vec3& a, const SimTK::Vec3& b) { return a[1] < b[1]; });
    return insertInI.vertices.empty() ? 0 : (*hi)[1] - (*lo)[1];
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
