// Archard1953Wear: sliding wear depth proportional to pressure times
// sliding distance (docs/method.md E4).
//
//     delta_wear += N * k * sum_i p_i |v_i| dt_i
//
// Symbols and units (SI inside kneewear)
//   k        wear factor, m^3/(N m) (= m^2/N); arrives in mm^3/(N m): convert
//            with wearFactorSiFromMm3PerNm (1 mm^3/(N m) = 1e-9 m^3/(N m))
//   p_i      contact pressure at frame i, Pa
//   |v_i|dt_i sliding distance during frame i, m
//   N        cycles the one-cycle increment is extrapolated over
//
// Reference: Archard J.F. (1953), Contact and rubbing of flat surfaces,
// J. Appl. Phys. 24:981-988.
// Pitfall: k in mm^3/(N m) with p in MPa and distance in m gives depth in mm;
// mixing those with SI p silently scales depth by 1e6.
#pragma once

namespace kneewear {

/// Wear depth (m) of one element from wear factor k (m^3/(N m)) and the
/// integral of pressure over sliding distance, sum_i p_i |v_i| dt_i (Pa m).
constexpr double calcArchardWearDepth(double wearFactor, double pressureSlidingIntegral) {
    return wearFactor * pressureSlidingIntegral;
}

}  // namespace kneewear
