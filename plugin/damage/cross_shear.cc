#include "damage/cross_shear.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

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

CrossShear calcDistanceSplitCrossShear(const std::vector<SlidingStep>& steps) {
    CrossShearTensor byDistance;
    for (const SlidingStep& st : steps) byDistance.add(st.distance, st.d1, st.d2);
    CrossShear cs = calcCrossShear(byDistance);
    const double c = std::cos(cs.orientation), s = std::sin(cs.orientation);
    double across = 0, split = 0;
    for (const SlidingStep& st : steps) {
        const double along = std::abs(st.d1 * c + st.d2 * s), perpendicular = std::abs(st.d2 * c - st.d1 * s);
        across += st.distance * perpendicular;
        split += st.distance * (along + perpendicular);
    }
    cs.ratio = split > 0 ? across / split : 0;
    return cs;
}

const char* getName(CrossShearConvention convention) {
    return convention == CrossShearConvention::DistanceSplit ? "distance-split" : "work-weighted-tensor";
}

CrossShearConvention parseCrossShearConvention(const std::string& name) {
    if (name == "work-weighted-tensor") return CrossShearConvention::WorkWeightedTensor;
    if (name == "distance-split") return CrossShearConvention::DistanceSplit;
    throw std::invalid_argument("cross-shear convention '" + name +
                                "' is not known; expected \"work-weighted-tensor\" or \"distance-split\"");
}

}  // namespace kneewear
