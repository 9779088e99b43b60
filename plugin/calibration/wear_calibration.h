// Least-squares calibration of a cross-shear wear law from pin-on-plate
// volume losses (issue 16). Each test t contributes its rig's one-cycle
// loading at the unworn pin: per element e its area A_e, cross-shear CS_e and
// the law's integral I_e (Archard's W_e = sum p |v| dt, Pa m, or the area
// law's sliding distance S_e, m), and the cycles N_t it ran. The predicted
// volume loss is
//     V_t(theta) = N_t sum_e A_e f(CS_e; theta) I_e
// with f the law's curve (law_curve.h) of constants theta. The fit minimises
// sum_t (V_t(theta) - V_t,measured)^2 by Levenberg-Marquardt on central-
// difference Jacobians (one step for the forms linear in theta: linear,
// table); standard errors from s^2 (J^T J)^-1, s^2 = RSS / (tests - constants).
// Assumes the pin's geometry barely changes over the test (a flat pin wears
// evenly), so one unworn cycle stands for all.
#pragma once

#include <string>
#include <vector>

#include "damage/cross_shear.h"
#include "damage/law_curve.h"

namespace kneewear {

struct CalibrationTest {
    std::string name;
    double cycles = 0;               ///< N_t
    double measuredVolume = 0;       ///< m^3
    std::vector<double> area;        ///< A_e (m^2)
    std::vector<double> crossShear;  ///< CS_e (-)
    std::vector<double> integral;    ///< I_e (Pa m for Archard, m for the area law)
    std::vector<double> slidingDistance;  ///< S_e per cycle (m), whichever the law
};

struct CalibrationFit {
    LawCurve curve;                       ///< the fitted curve (SI)
    std::vector<std::string> names;       ///< constants, as the curve's study fields name them
    std::vector<double> values;           ///< fitted constants (SI of the curve)
    std::vector<double> standardErrors;   ///< one SE each (SI); NaN when tests <= constants
    std::vector<double> predictedVolume;  ///< V_t at the fit (m^3)
    double residualStandardDeviation = 0; ///< s (m^3); NaN when tests <= constants
    int iterations = 0;
};

class Rig;

/// A test's loading from one cycle of `rig` at its unworn pose, `frames`
/// frames: CS_e in `convention`, I_e = W_e (areaLaw false) or S_e (true).
/// `cycles` and the measured volume (m^3) are the test's.
CalibrationTest calcCalibrationTest(Rig& rig, int frames, CrossShearConvention convention, bool areaLaw,
                                    double cycles, double measuredVolume);

/// V_t for `curve`.
double calcPredictedVolume(const CalibrationTest& test, const LawCurve& curve);

/// Fits the constants of `form` (linear: a, b; power: a, b; saturating: a, c,
/// s; table: the values at `tableNodes`) to the tests. Throws
/// std::invalid_argument with fewer tests than constants or no sliding, and
/// std::runtime_error if the fit does not converge.
CalibrationFit fitWearCurve(LawCurve::Form form, const std::vector<CalibrationTest>& tests,
                            const std::vector<double>& tableNodes = {});

}  // namespace kneewear
