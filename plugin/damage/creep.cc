#include "damage/creep.h"

#include <algorithm>
#include <cmath>

namespace kneewear {

double calcCreepStrain(const LeePienkowskiCreep& law, double t, double pbar) {
    if (t <= 0) return 0;
    return std::max(0.0, law.c1 + law.c2 * std::log10(t / law.referenceTime)) * pbar;
}

}  // namespace kneewear
