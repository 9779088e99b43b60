// LeePienkowskiCreep: creep of UHMWPE under cyclic load, a curve fit to Lee &
// Pienkowski's creep data (docs/method.md E5), with recovery through the
// all-frames, all-cycles average pressure.
//
//     eps_creep = max(0, C1 + C2 log10(t / t_ref)) * pbar
//     delta_creep = eps_creep * h
//     t    = T * Ncum               total test time so far (s)
//     pbar = sum_j N_j pmean_j / Ncum   (Pa), pmean_j = sum_i p_i / n
//
// Symbols and units (SI; docs/method.md's paper units in brackets)
//   C1    3.491e-9 1/Pa   [3.491e-3 per MPa]
//   C2    7.966e-10 1/Pa per decade of time [7.966e-4 per MPa]
//   t_ref 6e5 s: E5 reads log10(T Ncum) - 4 with T in minutes, i.e. 1e4 min
//   h     undeformed layer thickness of the element (m)
//
// Creep is not incremental: recompute the total from the running sums and
// take the difference from the stored total (negative = recovery).
// Reference: Lee K.Y., Pienkowski D. (1998), Compressive creep
// characteristics of extruded ultrahigh-molecular-weight polyethylene,
// J. Biomed. Mater. Res. 39:261-265.
// Pitfall: the bracket is negative for t below about 25 s (the fit's range
// ends there); it is clamped at zero, so creep starts after a few cycles.
//
// TabulatedCreep: the user's measured creep strain eps(t, p) at times t_j
// (s, ascending, > 0) and pressures p_k (Pa, ascending, > 0), used in place of
// the fit: linear in log10 t between rows (the fit's own form) and linear in
// p between columns; beyond the last time extrapolated along the last two
// rows' log-slope, before the first time proportional to t / t_0, below the
// first pressure proportional to p / p_0 (zero strain without load), beyond
// the last held proportional to p. Never negative.
#pragma once

#include <vector>

namespace kneewear {

/// Parameters of the creep law, SI.
struct LeePienkowskiCreep {
    double c1 = 3.491e-9;          ///< C1 (1/Pa)
    double c2 = 7.966e-10;         ///< C2 (1/Pa per decade)
    double referenceTime = 6e5;    ///< t_ref (s)
};

/// Creep strain (-) after total time t (s) under time-averaged pressure
/// pbar (Pa). Zero for t <= 0 and where the bracket is negative.
double calcCreepStrain(const LeePienkowskiCreep& law, double totalTime, double meanPressure);

/// Measured creep strain (-) against time (s) and pressure (Pa).
struct TabulatedCreep {
    std::vector<double> time;                  ///< t_j (s), ascending, > 0
    std::vector<double> pressure;              ///< p_k (Pa), ascending, > 0
    std::vector<std::vector<double>> strain;   ///< strain[j][k] at (t_j, p_k) (-), >= 0
    /// Throws std::invalid_argument naming the row, column and value.
    void validate() const;
};

double calcCreepStrain(const TabulatedCreep& law, double totalTime, double meanPressure);

}  // namespace kneewear
