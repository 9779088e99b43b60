// What the elastic-foundation contact reports at one state (per element and
// summed over regions), and the contact stiffness computed from a report
// alone: value types that the damage analysis and the solver read without
// the force element (contact/README.md, "Outputs" and "Stiffness").
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/simbody.h"
#include "mesh/surface_mesh.h"

namespace kneewear {

/// A labelling of layer elements into named regions (e.g. medial, lateral).
struct ContactRegions {
    std::vector<std::string> names;
    std::vector<int> labels;  ///< per element, index into names

    /// Every element in one region called `name`.
    static ContactRegions makeSingle(const SurfaceMesh& layer, const std::string& name = "all");
    /// Elements whose centroid lies on the negative side of the plane through
    /// p_BP (m) with normal n_B go to `negativeName`, the rest to `positiveName`.
    static ContactRegions splitByPlane(const SurfaceMesh& layer, const SimTK::Vec3& p_BP,
                                       const SimTK::UnitVec3& n_B, const std::string& negativeName,
                                       const std::string& positiveName);
};

/// Aggregates over a set of elements, at one state. Ground frame G.
struct ContactSummary {
    SimTK::Vec3 forceOnLayerInG{0};   ///< sum of element forces on B (N)
    SimTK::Vec3 momentOnLayerInG{0};  ///< about the ground origin (N m)
    double contactArea = 0;           ///< area of elements with p > 0 (m^2)
    SimTK::Vec3 centreOfPressureInG{SimTK::NaN};  ///< p A-weighted mean of Q (m); NaN if no contact
    double peakPressure = 0;          ///< max p (Pa)
    double meanPressure = 0;          ///< sum p A / contact area (Pa)
    int numInContact = 0;
    double strainEnergy = 0;          ///< elastic energy of the layer (J)
};

/// Contact outputs of one layer element at one state.
struct ElementContact {
    int element = -1;                    ///< layer element index
    int triangle = -1;                   ///< rigid triangle its ray hits
    double deflection = 0;               ///< d (m) along the original normal: > 0 interpenetration, < 0 gap
    double pressure = 0;                 ///< p (Pa), including damping; 0 when d <= delta
    SimTK::Vec3 slipVelocityInB{0};      ///< velocity of the rigid surface point relative to the element, tangent to the rigid surface, in B (m/s)
    SimTK::Vec3 forceOnLayerInG{0};      ///< element force on B (N)
    SimTK::Vec3 contactPointInG{0};      ///< Q = ray hit, where the element force acts (m)
    double strainEnergy = 0;             ///< elastic energy of the layer under the element (J)
    SimTK::Vec3 layerNormalInG{0};       ///< n: the element's original unit normal, the ray's direction (-)
    SimTK::Vec3 rigidNormalInG{0};       ///< m: unit normal of the rigid triangle hit, facing the layer (-)
    double normalStiffness = 0;          ///< A dp/dd (N/m): the element force's rate with deflection, in contact; 0 otherwise
    bool isInContact() const { return pressure > 0; }
};

/// Contact outputs at one state. Only elements whose ray meets the rigid
/// surface within [-(h + reach), reach - max(0, delta)] are listed (ascending element
/// index); every other element has no rigid surface in reach, zero pressure
/// and zero slip. Storage and cost follow the contact, not the mesh.
struct ContactReport {
    std::uint64_t damageRevision = 0;     ///< DamageOffsets revision used
    std::vector<ElementContact> proximity;///< elements with the rigid surface in reach
    int numOverPenetrated = 0;            ///< elements with d >= h: pressed through what is left of the layer
    ContactSummary total;
    std::vector<ContactSummary> regions;  ///< one per ContactRegions name
};

/// The contact stiffness of `report` (contact/README.md, "Stiffness"):
///     dw_B = K_G xi,   K_G = sum_e k_e [Q x n; n] [Q x m; m]^T,
///     k_e = A_e (dp/dd) / (n . m)   (ElementContact::normalStiffness over n . m),
/// where w_B = [sum Q x F; sum F] is the wrench on the layer body B about G's
/// origin (N m; N) and xi = [theta; eps] a small rigid motion of A relative
/// to B that moves A's point x by theta x x + eps (rad; m), both in G. Rows
/// and columns are [angular; linear]: units N m/rad, N m/m (= N), N/rad, N/m.
/// Exact for the frictionless, undamped element forces while no element
/// enters or leaves contact and no ray crosses a rigid triangle's edge: the
/// ray from the centroid c along n meets the rigid triangle's plane at
/// t = (p - c) . m / (n . m), so dd = -(theta x Q + eps) . m / (n . m), and Q
/// moves along n, parallel to F, adding no moment. K_G is not symmetric
/// unless n = m: the layer pushes along its own normal, not the rigid one.
SimTK::Mat66 calcContactStiffnessInG(const ContactReport& report);

}  // namespace kneewear
