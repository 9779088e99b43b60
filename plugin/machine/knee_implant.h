// The implant of a knee-simulator station: what every knee rig's spec holds
// (each station spec derives from it).
#pragma once

#include <vector>

#include "contact/elastic_foundation_contact.h"

namespace kneewear {

struct KneeImplant {
    SurfaceMesh femoralInF;                   ///< rigid surface, femoral frame F (m)
    SurfaceMesh insertInI;                    ///< layer surface, insert frame I (m)
    std::vector<double> thickness;            ///< h_e (m) per insert element
    SimTK::Transform X_GF0;                   ///< pose of F in G at zero flexion (flexion axis through its origin)
    SimTK::Transform X_GI0;                   ///< pose of I in G with every tibial axis at zero
    FoundationMaterial material = FoundationMaterial::nonlinearUhmwpe();
    ContactRegions regions;                   ///< e.g. medial/lateral
};

}  // namespace kneewear
