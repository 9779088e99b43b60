// Inverse and damage analysis (docs/method.md section 1, steps 3-4; section 4).
//
// Inverse analysis: from the states at n frames of one cycle, each element's
// one-cycle Archard integral W_e = sum_i p_i |v_i| dt_i (Pa m), mean
// pressure pmean_e = sum_i p_i / n (Pa, over all frames, loaded or not) and
// cross-shear tensor M_e = sum_i p_i |v_i| dt_i t_i t_i^T (damage/cross_shear.h)
// of the slip directions t_i in the element's tangent basis.
// Damage analysis: the state after N more cycles,
//     wear'  = wear + N k W_e                                   (E4)
//              or factor_e (N integral_e) of another wear law (wear_law.h)
//     S'     = S + N pmean_e,  Ncum' = Ncum + N
//     creep' = eps_creep(T Ncum', S' / Ncum') h_e               (E5, or a table)
// Measures: per region and total, wear/damage volume sum delta_e A_e, depth
// max delta_e, area sum A_e over elements deeper than a detection threshold.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "contact/contact_report.h"
#include "damage/creep.h"
#include "damage/cross_shear.h"
#include "damage/damage_field.h"
#include "damage/wear_law.h"

namespace kneewear {

class ElasticFoundationContact;

/// One element's loading over one simulated cycle, from the inverse analysis.
struct CycleLoading {
    double cycleDuration = 0;                    ///< T (s)
    std::vector<double> archardIntegral;         ///< W_e = sum_i p_i |v_i| dt_i (Pa m)
    std::vector<double> meanPressure;            ///< pmean_e = sum_i p_i / n (Pa)
    /// M_e in the element's basis (e1, e2) of calcTangentBasis (Pa m).
    std::vector<CrossShearTensor> crossShear;
    /// S_e = sum over frames in contact of |v_i| dt (m): the area law's integral.
    std::vector<double> slidingDistance;
    /// Each element's frames in contact, in frame order (wear_law.h's laws
    /// that need more than the sums above).
    std::vector<std::vector<SlidingStep>> sliding;
};

/// An element's tangent basis in the layer body's frame B: e1 is B's x axis
/// projected on the element's plane (B's y where the element faces x), e2 =
/// n x e1. Cross-shear orientations are angles from e1.
std::pair<SimTK::UnitVec3, SimTK::UnitVec3> calcTangentBasis(const SimTK::UnitVec3& normalInB);

/// Damage laws of a run. SI units.
struct DamageLaws {
    double wearFactor = 0;        ///< Archard1953Wear's k (m^3/(N m)); convert mm^3/(N m) at the edge
    /// Another wear law in place of the constant k (null: Archard1953Wear).
    std::shared_ptr<const WearLaw> wearLaw;
    bool creepEnabled = true;     ///< add creep to the damage
    LeePienkowskiCreep creep;     ///< E5's constants, unless creepTable is set
    std::optional<TabulatedCreep> creepTable;  ///< measured creep in place of E5
};

/// Creep strain (-) of `laws` after total time t (s) under mean pressure pbar (Pa).
double calcCreepStrain(const DamageLaws& laws, double totalTime, double meanPressure);
/// The cross-shear convention `laws` use (the work-weighted tensor for laws
/// that use none).
CrossShearConvention getCrossShearConvention(const DamageLaws& laws);

/// Inverse analysis: frames are states realized to Velocity at
/// t_i = t_0 + i T / n, i = 0..n-1, of one periodic cycle of duration T (s);
/// each frame weighs dt = T / n.
CycleLoading calcCycleLoading(const ElasticFoundationContact& contact,
                              const std::vector<SimTK::State>& frames, double cycleDuration);

/// One cycle's wear terms per element, wear depth per cycle = factor_e x
/// integral_e (WearLaw::calcWearRates): they depend on the loading only, so
/// a search over cycle counts computes them once. Both empty for the
/// constant-k Archard law (laws.wearLaw null), which uses k and the
/// loading's Archard integral.
struct CycleWearRates {
    std::vector<double> factor;    ///< k_e (m^2/N) or C_e (-)
    std::vector<double> integral;  ///< (Pa m) or (m), as the law defines it
};
CycleWearRates calcCycleWearRates(const CycleLoading& loading, const DamageLaws& laws);

/// Damage analysis: the candidate state `cycles` (>= 0) cycles after
/// `current` at the loading of one cycle, whose wear terms are `rates`
/// (calcCycleWearRates(loading, laws)). `thickness` is h_e (m).
DamageState calcDamageCandidate(const DamageState& current, const CycleLoading& loading,
                                const CycleWearRates& rates, double cycles, const DamageLaws& laws,
                                const std::vector<double>& thickness);
/// The same, computing the wear terms on the way (one-off candidates).
DamageState calcDamageCandidate(const DamageState& current, const CycleLoading& loading,
                                double cycles, const DamageLaws& laws,
                                const std::vector<double>& thickness);

/// One cycle's sliding of a region, weighted by each element's Archard
/// integral W_e (its share of the frictional work).
struct CycleSlidingSummary {
    double crossShear = 0;       ///< sum W_e CS_e / sum W_e (-)
    double slidingDistance = 0;  ///< sum W_e S_e / sum W_e (m): distance slid in contact per cycle
};

/// Per region (in `regions.names` order) followed by the total; `crossShears`
/// are the loading's, one per element (calcCrossShears, in any convention).
std::vector<CycleSlidingSummary> calcCycleSlidingSummaries(const CycleLoading& loading, const ContactRegions& regions,
                                                           const std::vector<CrossShear>& crossShears);

/// Reported measures of one region (SI: m^3, m, m^2).
struct DamageMeasures {
    double wearVolume = 0;    ///< sum delta_wear,e A_e (m^3)
    double damageVolume = 0;  ///< sum delta_damage,e A_e (m^3)
    double wearDepth = 0;     ///< max delta_wear,e (m)
    double damageDepth = 0;   ///< max delta_damage,e (m)
    double wearArea = 0;      ///< sum A_e where delta_wear,e > threshold (m^2)
    double damageArea = 0;    ///< sum A_e where delta_damage,e > threshold (m^2)
};

/// Measures per region (in `regions.names` order) followed by the total.
/// An element counts toward an area when its depth exceeds `detectionThreshold`
/// (m): 0 counts any nonzero depth; a CMM of 0.01 mm accuracy suggests 1e-5.
std::vector<DamageMeasures> calcDamageMeasures(const DamageState& state, const SurfaceMesh& layer,
                                               const ContactRegions& regions,
                                               double detectionThreshold);

}  // namespace kneewear
