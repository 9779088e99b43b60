// Elastic-foundation contact between a rigid surface mesh fixed on body A
// (femoral component) and a deformable layer mesh fixed on body B (insert).
// See contact/README.md for equations, parameters, validation and limits.
//
// For layer element e (centroid p_BC, original unit normal n_B, area A_e,
// thickness h_e, damage depth delta_e from a DamageField it only reads):
//   - cast a ray from p_BC along n_B, find the first rigid triangle facing it
//     with t in [-(h_e + reach), reach - max(0, delta_e)] (the segment ends
//     `reach` past the worn surface); the deflection is d = -t;
//   - pressure p = law((d - delta) / (h - delta))  (method.md E1-E3);
//   - optional damping p <- p (1 + c_d ddot), ddot = -(v_rel . n) (approach rate);
//   - slip v_t: the relative velocity of the rigid surface point at Q with
//     respect to B, minus its component along the rigid surface normal;
//   - force on B at the hit point Q: F_B = -p A n + friction, with regularised
//     Coulomb friction mu p A tanh(|v_t| / v_s) v_t/|v_t| (off by default);
//   - A receives -F_B at Q, so forces and moments are equal and opposite.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "common/simbody.h"
#include "damage/damage_field.h"
#include "material/foundation_material.h"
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

/// Parameters of the contact element. Lengths m, pressures Pa, speeds m/s.
struct ElasticFoundationParameters {
    FoundationMaterial material;          ///< pressure law E1-E3
    std::vector<double> thickness;        ///< undeformed layer thickness h_e (m), one per element
    double reach = 1e-5;                  ///< ray search beyond the worn surface (m), > 0: gaps up to this are reported
    double dampingCoefficient = 0;        ///< c_d (s/m); p scales by (1 + c_d ddot); 0 = off
    double frictionCoefficient = 0;       ///< mu (-); 0 = off
    double frictionTransitionSpeed = 1e-3;///< v_s (m/s) of the tanh regularisation, > 0
    ContactRegions regions;               ///< empty: one region "all"
    std::shared_ptr<const DamageField> damage;  ///< null: undamaged
    int numThreads = 0;                   ///< threads sharing one evaluation (0: one per processor); results do not depend on it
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
    std::uint64_t damageRevision = 0;     ///< DamageField revision used
    std::vector<ElementContact> proximity;///< elements with the rigid surface in reach
    int numOverPenetrated = 0;            ///< elements with d >= h: pressed through what is left of the layer
    ContactSummary total;
    std::vector<ContactSummary> regions;  ///< one per ContactRegions name

    /// The entry for `element`, or nullptr if its ray meets nothing in reach.
    const ElementContact* findElement(int element) const;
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

/// Simbody force element for elastic-foundation contact (thin handle).
class ElasticFoundationContact : public SimTK::Force::Custom {
public:
    /// `rigidSurfaceInA` is expressed in body A's frame, `layerSurfaceInB` in
    /// B's. Throws std::invalid_argument (naming the parameter, value and
    /// legal range) on inconsistent parameters.
    ElasticFoundationContact(SimTK::GeneralForceSubsystem& forces,
                             const SimTK::MobilizedBody& rigidBody, SurfaceMesh rigidSurfaceInA,
                             const SimTK::MobilizedBody& layerBody, SurfaceMesh layerSurfaceInB,
                             ElasticFoundationParameters parameters);

    int getNumElements() const;
    const SurfaceMesh& getLayerSurface() const;
    const SurfaceMesh& getRigidSurface() const;
    const ElasticFoundationParameters& getParameters() const;
    /// Body A, which carries the rigid surface.
    const SimTK::MobilizedBody& getRigidBody() const;
    /// Body B, which carries the layer.
    const SimTK::MobilizedBody& getLayerBody() const;

    /// Per-element outputs; state realized to Velocity. Computed once per
    /// state (cached) with warm-started ray casts; recomputed if the damage
    /// field was committed since. The reference lives in the state's cache:
    /// it is valid while `state` exists and is not changed.
    const ContactReport& getContactReport(const SimTK::State& state) const;

    /// The same outputs computed without the cache, the layer-tree broad phase
    /// or warm starts: one full ray cast per element. The reference the fast
    /// path must reproduce exactly.
    ContactReport calcContactReportUncached(const SimTK::State& state) const;

    /// The contact's stiffness at `state` (realized to Velocity): the change
    /// of the wrench on B per small rigid motion of A relative to B, both in G
    /// about G's origin, in Simbody's [rotation; translation] order (see
    /// calcContactStiffnessInG). Costs one pass over the cached report.
    SimTK::Mat66 calcStiffnessInG(const SimTK::State& state) const;

    /// How many contact reports (ray casts over the layer) this element has
    /// computed so far, cached and uncached: the unit of a solver's cost.
    long getNumEvaluations() const;
    /// Of the cached evaluations' layer subtrees (64 per evaluation), how many
    /// were searched afresh (a tree traversal that also gathers each ray's
    /// candidate triangles) and how many reused their candidates (A moved by
    /// less than 0.05 mm relative to B there since they were gathered).
    long getNumSubtreeSearches() const;
    long getNumSubtreeReuses() const;

    class Impl;

private:
    const Impl& getImpl() const;
};

}  // namespace kneewear
