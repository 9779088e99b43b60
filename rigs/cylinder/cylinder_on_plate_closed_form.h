// Closed-form wear of a rigid cylinder spinning on an elastic-foundation
// plate (docs/method.md section 6, A1-A6), the reference for the damage method.
//
//   A1  V = k N S F_n                         wear volume after N cycles
//   A2  delta = R_w (1 - cos th')             wear depth
//   A3  A = 2 R_c w sin th                    wear area (= contact area)
//   A4  a = R_c sin th = R_w sin th'          contact half-width
//   A5  V = R_w^2 (th' - sin th' cos th') w   worn segment
//   A6  F_n = C (R_c^2 (th - sin th cos th) w - V),  C = K / h
//
// Symbols (SI): k wear factor (m^3/(N m)); S sliding distance per cycle (m);
// F_n load (N); R_c cylinder radius (m); w plate width (m); h plate
// thickness (m); K confined modulus (Pa); th, th' half-angles on the
// cylinder and on the worn surface (rad); R_w worn-surface radius (m).
// Assumptions: plate thickness change negligible; worn surface cylindrical.
// A6 alone gives th (monotone on (0, pi/2)); then A4-A5 give th' and R_w.
// At N = 0 the worn surface is flat: th' = 0, R_w infinite, delta = 0.
#pragma once

namespace kneewear {

struct CylinderWearInputs {
    double cylinderRadius;   ///< R_c (m)
    double plateWidth;       ///< w (m)
    double plateThickness;   ///< h (m)
    double confinedModulus;  ///< K (Pa)
    double load;             ///< F_n (N)
    double wearFactor;       ///< k (m^3/(N m))
    double slidingDistance;  ///< S per cycle (m)
};

struct CylinderWearSolution {
    double wearVolume = 0;        ///< V (m^3), A1
    double wearDepth = 0;         ///< delta (m), A2
    double wearArea = 0;          ///< A (m^2), A3
    double halfWidth = 0;         ///< a (m), A4
    double contactHalfAngle = 0;  ///< th (rad)
    double wornHalfAngle = 0;     ///< th' (rad)
    double wornRadius = 0;        ///< R_w (m); +inf at N = 0
};

/// Solves A1-A6 after `cycles` (>= 0) cycles.
CylinderWearSolution calcCylinderWearClosedForm(const CylinderWearInputs& inputs, double cycles);

/// th - sin th cos th, accurate for small th (series below 0.05 rad).
double calcSegmentFunction(double halfAngle);

}  // namespace kneewear
