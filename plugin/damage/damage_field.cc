#include "damage/damage_field.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace kneewear {

DamageField::DamageField(int numElements)
    : m_wear(numElements, 0.0), m_creep(numElements, 0.0), m_damage(numElements, 0.0) {
    if (numElements < 0)
        throw std::invalid_argument("DamageField: numElements = " + std::to_string(numElements) +
                                    " must be >= 0");
}

void DamageField::commit(std::vector<double> wear, std::vector<double> creep) {
    const size_t n = m_wear.size();
    if (wear.size() != n || creep.size() != n)
        throw std::invalid_argument("DamageField::commit(): got " + std::to_string(wear.size()) +
                                    " wear and " + std::to_string(creep.size()) +
                                    " creep depths for " + std::to_string(n) + " elements");
    for (size_t e = 0; e < n; ++e)
        if (!std::isfinite(wear[e]) || !std::isfinite(creep[e]) || wear[e] < 0)
            throw std::invalid_argument(
                "DamageField::commit(): element " + std::to_string(e) + " has wear " +
                std::to_string(wear[e]) + " m, creep " + std::to_string(creep[e]) +
                " m; expected finite values and wear >= 0");
    m_wear = std::move(wear);
    m_creep = std::move(creep);
    for (size_t e = 0; e < n; ++e) m_damage[e] = m_wear[e] + m_creep[e];
    ++m_revision;
}

}  // namespace kneewear
