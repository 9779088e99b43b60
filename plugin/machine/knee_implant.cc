#include "machine/knee_implant.h"

namespace kneewear {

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
