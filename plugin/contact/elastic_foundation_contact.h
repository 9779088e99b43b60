// Elastic-foundation contact between a rigid surface mesh fixed on body A
// (femoral component) and a deformable layer mesh fixed on body B (insert).
// See contact/README.md for equations, parameters, validation and limits.
//
// For layer element e (centroid p_BC, original unit normal n_B, area A_e,
// thickness h_e, damage depth delta_e from DamageOffsets it only reads):
//   - cast a ray from p_BC along n_B, find the first rigid triangle facing it
//     (or the analytic shape's entry point, contact/rigid_shape.h) with t in
//     [-(h_e + reach), reach - max(0, delta_e)] (the segment ends `reach`
//     past the worn surface); the deflection is d = -t;
//   - pressure p = law((d - delta) / (h - delta))  (docs/method.md E1-E3);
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
#include "contact/contact_report.h"
#include "contact/damage_offsets.h"
#include "contact/rigid_shape.h"
#include "material/foundation_material.h"
#include "mesh/surface_mesh.h"

namespace kneewear {

/// Parameters of the contact element. Lengths m, pressures Pa, speeds m/s.
struct ElasticFoundationParameters {
    FoundationMaterial material;          ///< pressure law E1-E3
    std::vector<double> thickness;        ///< undeformed layer thickness h_e (m), one per element
    double reach = 1e-5;                  ///< ray search beyond the worn surface (m), > 0: gaps up to this are reported
    double dampingCoefficient = 0;        ///< c_d (s/m); p scales by (1 + c_d ddot); 0 = off
    double frictionCoefficient = 0;       ///< mu (-); 0 = off
    double frictionTransitionSpeed = 1e-3;///< v_s (m/s) of the tanh regularisation, > 0
    ContactRegions regions;               ///< empty: one region "all"
    std::shared_ptr<const DamageOffsets> damage;  ///< null: undamaged (a DamageField in a run)
    int numThreads = 0;                   ///< threads sharing one evaluation (0: one per processor); results do not depend on it
};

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
    /// The same with an analytic counterface `rigidShapeInA` (contact/
    /// rigid_shape.h): each element's ray meets it exactly. Its surface is
    /// tessellated for getRigidSurface() (figures, checks), a plane or an
    /// unbounded cylinder `drawnExtent` m across.
    ElasticFoundationContact(SimTK::GeneralForceSubsystem& forces,
                             const SimTK::MobilizedBody& rigidBody, RigidShape rigidShapeInA,
                             const SimTK::MobilizedBody& layerBody, SurfaceMesh layerSurfaceInB,
                             ElasticFoundationParameters parameters, double drawnExtent = 0.05);

    int getNumElements() const;
    const SurfaceMesh& getLayerSurface() const;
    /// The rigid surface in A: the mesh given, or an analytic shape's tessellation.
    const SurfaceMesh& getRigidSurface() const;
    /// The analytic counterface, or null for a mesh.
    const RigidShape* getRigidShape() const;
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
    /// Of the cached evaluations' layer subtrees (contact/README.md,
    /// "Proximity search"), how many were searched afresh (a tree traversal
    /// that also gathers each ray's candidate triangles) and how many reused
    /// their candidates (A moved less than the candidate margin relative to B
    /// there since they were gathered).
    long getNumSubtreeSearches() const;
    long getNumSubtreeReuses() const;
    /// Wall time spent computing contact reports so far (s), for benchmarks.
    double getEvaluationSeconds() const;

    class Impl;

private:
    const Impl& getImpl() const;
};

}  // namespace kneewear
