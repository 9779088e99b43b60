// The implant of a knee-simulator station: what every knee rig's spec holds
// (each station spec derives from it), and the contact element between its
// two surfaces.
#pragma once

#include <memory>
#include <vector>

#include "contact/elastic_foundation_contact.h"
#include "damage/damage_field.h"
#include "machine/quasi_static_equilibrium.h"

namespace kneewear {

class MeasuredKinematics;  // machine/relative_kinematics.h

struct KneeImplant {
    SurfaceMesh femoralInF;                   ///< rigid surface, femoral frame F (m)
    SurfaceMesh insertInI;                    ///< layer surface, insert frame I (m)
    std::vector<double> thickness;            ///< h_e (m) per insert element
    SimTK::Transform X_GF0;                   ///< pose of F in G at zero flexion (flexion axis through its origin)
    SimTK::Transform X_GI0;                   ///< pose of I in G with every tibial axis at zero
    /// Pose of the femoral component frame C (the femoral file as
    /// femoral_frame places it) in F: identity unless a flexion axis moves F.
    SimTK::Transform X_FC;
    FoundationMaterial material = FoundationMaterial::nonlinearUhmwpe();
    ContactRegions regions;                   ///< e.g. medial/lateral
    SimTK::UnitVec3 medialInI{0, -1, 0};      ///< towards medial in I: -y for a left knee, +y for a right
    int contactThreads = 0;                   ///< threads per contact evaluation (0: one per processor); speed only
    /// The femur's measured motion in the insert (a study's
    /// waveforms.femur_in_insert), reported beside the predicted one; null
    /// when the study gives the machine's motions.
    std::shared_ptr<const MeasuredKinematics> measuredKinematics;

    /// Pose of I in F at the zero pose (the measurement joint's reference).
    SimTK::Transform calcX_FI0() const { return ~X_GF0 * X_GI0; }
    /// +1 for a right knee, -1 for a left (medialInI's y): the machine's +z,
    /// +x rotations and +y translation of the tibia as internal rotation,
    /// varus and medial translation.
    double getAnatomicalSign() const { return medialInI[1]; }
    /// The insert's medial-lateral width (m): the extent of its surface along I's y.
    double calcInsertWidth() const;
    /// Moment (N m) about the vv axis (I's x) of an axial force `axialForce`
    /// (N, along I's z) whose line sits `medialOffset` (m) medial of I's
    /// origin: r x F = offset F (m x z) . x = offset F m_y.
    double calcAxialOffsetMoment(double axialForce, double medialOffset) const {
        return medialOffset * axialForce * medialInI[1];
    }
};

/// How far the femoral surface sits above the insert surface at the zero
/// pose (X_GF0, X_GI0), along G's z (the machine's superior axis): for each
/// femoral vertex over the insert, its height above the insert surface
/// straight below it (negative: below it, an overlap), the least per region
/// of the insert element under it, and overall.
struct ZeroPoseGap {
    std::vector<double> perRegion;  ///< m, per implant.regions name; +infinity where no vertex is over the region
    double least = 0;               ///< m, over every region
    int numOverInsert = 0;          ///< femoral vertices with the insert below or above them
};

/// The zero-pose gap (ray casts along G's z onto the insert, as the
/// contact's rays). Throws std::invalid_argument when no femoral vertex is
/// over the insert (the surfaces do not face each other).
ZeroPoseGap calcZeroPoseGap(const KneeImplant& implant);

/// The elastic-foundation contact between the femoral surface on `femur`
/// (rigid) and the insert surface on `insert` (the layer), with the
/// implant's thickness, material and regions, reading `damage`.
std::unique_ptr<ElasticFoundationContact> makeKneeContact(SimTK::GeneralForceSubsystem& forces,
                                                          const SimTK::MobilizedBody& femur,
                                                          const SimTK::MobilizedBody& insert,
                                                          const KneeImplant& implant,
                                                          std::shared_ptr<const DamageField> damage);

}  // namespace kneewear
