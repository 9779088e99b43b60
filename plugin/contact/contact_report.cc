#include "contact/contact_report.h"

namespace kneewear {

ContactRegions ContactRegions::makeSingle(const SurfaceMesh& layer, const std::string& name) {
    return {{name}, std::vector<int>(layer.getNumElements(), 0)};
}

ContactRegions ContactRegions::splitByPlane(const SurfaceMesh& layer, const SimTK::Vec3& p_BP,
                                            const SimTK::UnitVec3& n_B,
                                            const std::string& negativeName,
                                            const std::string& positiveName) {
    ContactRegions r{{negativeName, positiveName}, {}};
    r.labels.reserve(layer.getNumElements());
    for (const SimTK::Vec3& c : layer.centroids)
        r.labels.push_back(SimTK::dot(c - p_BP, n_B) < 0 ? 0 : 1);
    return r;
}

SimTK::Mat66 calcContactStiffnessInG(const ContactReport& report) {
    SimTK::Mat66 K(0);
    for (const ElementContact& c : report.proximity) {
        if (!c.isInContact()) continue;
        const SimTK::Vec3& n = c.layerNormalInG;
        const SimTK::Vec3& m = c.rigidNormalInG;
        const SimTK::Vec3& Q = c.contactPointInG;
        // Rays hit only triangles facing them, so n . m < 0; a grazing hit
        // (n . m -> 0) is a steep wall the element slides along.
        const double k = c.normalStiffness / SimTK::dot(n, m);
        const SimTK::Vec3 Qn = SimTK::cross(Q, n), Qm = SimTK::cross(Q, m);
        const SimTK::Vec6 g(Qn[0], Qn[1], Qn[2], n[0], n[1], n[2]);
        const SimTK::Vec6 h(Qm[0], Qm[1], Qm[2], m[0], m[1], m[2]);
        K += (k * g) * ~h;
    }
    return K;
}

}  // namespace kneewear
