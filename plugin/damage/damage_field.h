// Per-element damage of the deformable surface and the history it is
// computed from: wear depth, creep depth (their sum is the damage depth delta
// that offsets the contact law, E2/E6), and the creep sums of E5.
//
// The contact force reads this field (as its DamageOffsets) and never writes it. The damage
// analysis computes a candidate DamageState; only commit() changes what
// contact sees, and each commit bumps the revision so cached contact results
// are refreshed.
#pragma once

#include <cstdint>
#include <vector>

#include "contact/damage_offsets.h"

namespace kneewear {

/// Damage and history of every element after some number of cycles.
struct DamageState {
    explicit DamageState(int numElements = 0)
        : wearDepth(numElements, 0.0), creepDepth(numElements, 0.0),
          pressureCycleSum(numElements, 0.0) {}

    std::vector<double> wearDepth;         ///< delta_wear (m), along the original normal
    std::vector<double> creepDepth;        ///< delta_creep (m); falls on recovery
    std::vector<double> pressureCycleSum;  ///< sum_j N_j pmean_j (Pa cycles), for E5's pbar
    double cycles = 0;                     ///< Ncum = sum_j N_j
    int simulations = 0;                   ///< simulations committed so far

    int getNumElements() const { return static_cast<int>(wearDepth.size()); }
    /// delta_damage = wear + creep of element e (m).
    double getDamageDepth(int e) const { return wearDepth[e] + creepDepth[e]; }
};

class DamageField : public DamageOffsets {
public:
    explicit DamageField(int numElements);

    const DamageState& getState() const { return m_state; }
    const std::vector<double>& getWearDepths() const { return m_state.wearDepth; }
    const std::vector<double>& getCreepDepths() const { return m_state.creepDepth; }

    /// Makes `next` the current damage (and its damage depths, wear + creep,
    /// the contact's offsets; the revision is incremented). Throws std::invalid_argument (and
    /// keeps the current state) if sizes differ, a value is not finite, wear
    /// or a pressure sum is negative, or cycles go backwards.
    void commit(DamageState next);

private:
    DamageState m_state;
};

}  // namespace kneewear
