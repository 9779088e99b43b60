// The per-element damage depths delta_e that offset the contact's layer
// (E2: p = K (d - delta) / (h - delta)), with a revision that changes
// whenever they do, so cached contact results are refreshed. The contact
// only reads them; the damage layer's DamageField is the one writer
// (damage/damage_field.h), which is why this view sits below it.
#pragma once

#include <cstdint>
#include <vector>

namespace kneewear {

class DamageOffsets {
public:
    int getNumElements() const { return static_cast<int>(m_damageDepths.size()); }
    /// delta_e per layer element (m), along its original inward normal.
    const std::vector<double>& getDamageDepths() const { return m_damageDepths; }
    /// Changes with every change of the depths.
    std::uint64_t getRevision() const { return m_revision; }

protected:
    explicit DamageOffsets(int numElements) : m_damageDepths(numElements > 0 ? numElements : 0, 0.0) {}
    std::vector<double> m_damageDepths;
    std::uint64_t m_revision = 0;
};

}  // namespace kneewear
