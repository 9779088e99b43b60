// Per-element damage of the deformable surface: wear depth, creep depth and
// their sum, the damage depth delta that offsets the contact law (E2, E6).
//
// The contact force reads this field and never writes it. The damage
// analysis computes candidates; only commit() changes what contact sees, and
// each commit bumps the revision so cached contact results are refreshed.
#pragma once

#include <cstdint>
#include <vector>

namespace kneewear {

class DamageField {
public:
    explicit DamageField(int numElements);

    int getNumElements() const { return static_cast<int>(m_wear.size()); }
    /// Wear depth per element (m), along the element's original normal.
    const std::vector<double>& getWearDepths() const { return m_wear; }
    /// Creep depth per element (m); may fall through recovery.
    const std::vector<double>& getCreepDepths() const { return m_creep; }
    /// Damage depth delta = wear + creep per element (m).
    const std::vector<double>& getDamageDepths() const { return m_damage; }
    /// Incremented by every commit.
    std::uint64_t getRevision() const { return m_revision; }

    /// Replaces wear and creep depths (m). Throws std::invalid_argument if a
    /// size differs from getNumElements() or a value is not finite, or wear
    /// is negative.
    void commit(std::vector<double> wearDepths, std::vector<double> creepDepths);

private:
    std::vector<double> m_wear, m_creep, m_damage;
    std::uint64_t m_revision = 0;
};

}  // namespace kneewear
