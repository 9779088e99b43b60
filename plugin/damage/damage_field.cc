#include "damage/damage_field.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace kneewear {

DamageField::DamageField(int numElements)
    : DamageOffsets(numElements), m_state(numElements >= 0 ? numElements : 0) {
    if (numElements < 0)
        throw std::invalid_argument("DamageField: numElements = " + std::to_string(numElements) +
                                    " must be >= 0");
}

void DamageField::commit(DamageState next) {
    const size_t n = m_state.wearDepth.size();
    auto fail = [](const std::string& what) {
        throw std::invalid_argument("DamageField::commit(): " + what);
    };
    if (next.wearDepth.size() != n || next.creepDepth.size() != n || next.pressureCycleSum.size() != n)
        fail("got " + std::to_string(next.wearDepth.size()) + " wear, " +
             std::to_string(next.creepDepth.size()) + " creep and " +
             std::to_string(next.pressureCycleSum.size()) + " pressure-sum values for " +
             std::to_string(n) + " elements");
    if (!(next.cycles >= m_state.cycles) || !std::isfinite(next.cycles))
        fail("cycles " + std::to_string(next.cycles) + " must be finite and >= the current " +
             std::to_string(m_state.cycles));
    for (size_t e = 0; e < n; ++e)
        if (!std::isfinite(next.wearDepth[e]) || !std::isfinite(next.creepDepth[e]) ||
            next.wearDepth[e] < 0 || !(next.pressureCycleSum[e] >= 0))
            fail("element " + std::to_string(e) + " has wear " + std::to_string(next.wearDepth[e]) +
                 " m, creep " + std::to_string(next.creepDepth[e]) + " m, pressure sum " +
                 std::to_string(next.pressureCycleSum[e]) +
                 " Pa cycles; expected finite values, wear >= 0 and sum >= 0");
    m_state = std::move(next);
    for (size_t e = 0; e < n; ++e) m_damageDepths[e] = m_state.getDamageDepth(static_cast<int>(e));
    ++m_revision;
}

}  // namespace kneewear
