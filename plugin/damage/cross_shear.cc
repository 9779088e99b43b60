#include "damage/cross_shear.h"

#include <algorithm>
#include <cmath>

namespace kneewear {

void CrossShearTensor::add(double w, double d1, double d2) {
    const double norm2 = d1 * d1 + d2 * d2;
    if (!(norm2 > 0) || !(w > 0)) return;
    m11 += w * d1 * d1 / norm2;
    m12 += w * d1 * d2 / norm2;
    m22 += w * d2 * d2 / norm2;
}

CrossShear calcCrossShear(const CrossShearTensor& M) {
    CrossShear cs;
    const double trace = M.m11 + M.m22;
    if (!(trace > 0)) return cs;
    // Eigenvalues trace/2 -+ r, r = sqrt(((m11 - m22)/2)^2 + m12^2).
    const double r = std::hypot(0.5 * (M.m11 - M.m22), M.m12);
    cs.ratio = std::max(0.0, 0.5 - r / trace);
    cs.orientationDefined = r > 1e-9 * trace;
    if (cs.orientationDefined) cs.orientation = 0.5 * std::atan2(2 * M.m12, M.m11 - M.m22);
    return cs;
}

}  // namespace kneewear
