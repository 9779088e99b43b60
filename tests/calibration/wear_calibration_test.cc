// Wear-law calibration (calibration/wear_calibration.h): volumes the
// pin-on-plate rig itself predicts from known constants, with added noise,
// give those constants back within the reported standard errors; without
// noise exactly. Paths of different cross-shear (linear 0, rectangles
// 1/6 .. 1/2, a circle 1/2) make the constants identifiable.
#include "calibration/wear_calibration.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "pin_on_plate/pin_on_plate.h"

namespace kneewear {
namespace {

std::vector<CalibrationTest> makeTests(bool areaLaw) {
    std::vector<CalibrationTest> tests;
    auto add = [&](PlatePath::Shape shape, double a, double b, double load) {
        PinOnPlateSpec spec;
        spec.path.shape = shape, spec.path.a = a, spec.path.b = b;
        spec.load = load;
        spec.pinCells = 8;
        PinOnPlateRig rig(spec);
        const int frames = static_cast<int>(std::lround(spec.path.calcSlidingDistancePerCycle() / 1e-3));
        tests.push_back(calcCalibrationTest(rig, frames, CrossShearConvention::WorkWeightedTensor, areaLaw,
                                            50e3 / spec.path.calcSlidingDistancePerCycle(), 0));  // 50 km
    };
    add(PlatePath::Shape::Linear, 25e-3, 0, 80);
    add(PlatePath::Shape::Rectangle, 25e-3, 5e-3, 80);
    add(PlatePath::Shape::Rectangle, 25e-3, 10e-3, 120);
    add(PlatePath::Shape::Rectangle, 20e-3, 20e-3, 80);
    add(PlatePath::Shape::Circle, 20e-3, 0, 160);
    add(PlatePath::Shape::Rectangle, 15e-3, 10e-3, 60);
    return tests;
}

LawCurve saturating(double a, double c, double s) {
    LawCurve k;
    k.form = LawCurve::Form::Saturating, k.a = a, k.c = c, k.s = s;
    return k;
}

void setMeasured(std::vector<CalibrationTest>& tests, const LawCurve& truth, double noise, unsigned seed) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> z(0, 1);
    for (CalibrationTest& t : tests) t.measuredVolume = calcPredictedVolume(t, truth) * (1 + noise * z(rng));
}

TEST(WearCalibration, ExactVolumesGiveTheConstantsBack) {
    std::vector<CalibrationTest> tests = makeTests(false);
    LawCurve truth;
    truth.a = 1.0e-16, truth.b = 6.0e-16;  // k = k0 + k1 CS (m^3/(N m))
    setMeasured(tests, truth, 0, 1);
    const CalibrationFit fit = fitWearCurve(LawCurve::Form::Linear, tests);
    EXPECT_NEAR(fit.values[0], truth.a, 1e-8 * truth.a);
    EXPECT_NEAR(fit.values[1], truth.b, 1e-8 * truth.b);
    EXPECT_LT(fit.residualStandardDeviation, 1e-8 * tests[0].measuredVolume);
}

TEST(WearCalibration, NoisyVolumesGiveTheConstantsWithinTheirStandardErrors) {
    const struct {
        LawCurve::Form form;
        LawCurve truth;
        bool areaLaw;
    } cases[] = {{LawCurve::Form::Linear, [] { LawCurve k; k.a = 1e-16, k.b = 6e-16; return k; }(), false},
                 {LawCurve::Form::Saturating, saturating(0.5e-16, 3e-16, 0.08), false},
                 {LawCurve::Form::Linear, [] { LawCurve k; k.a = 2e-10, k.b = 1e-9; return k; }(), true}};
    for (const auto& c : cases) {
        std::vector<CalibrationTest> tests = makeTests(c.areaLaw);
        // Several noise draws: each constant lands within 3 SE every time, and
        // within 1 SE in about two thirds of the draws (at least one here).
        int withinOne = 0, draws = 0;
        for (unsigned seed : {11u, 12u, 13u, 14u}) {
            setMeasured(tests, c.truth, 0.03, seed);
            const CalibrationFit fit = fitWearCurve(c.form, tests);
            const std::vector<double> truth = c.form == LawCurve::Form::Linear
                                                  ? std::vector<double>{c.truth.a, c.truth.b}
                                                  : std::vector<double>{c.truth.a, c.truth.c, c.truth.s};
            for (size_t j = 0; j < truth.size(); ++j) {
                const double error = std::abs(fit.values[j] - truth[j]);
                EXPECT_LT(error, 3 * fit.standardErrors[j]) << getName(c.form) << " " << fit.names[j] << " seed " << seed;
                withinOne += error < fit.standardErrors[j];
                ++draws;
            }
        }
        EXPECT_GE(withinOne, draws / 3) << getName(c.form);
    }
}

TEST(WearCalibration, TooFewTestsAreRefused) {
    std::vector<CalibrationTest> tests = makeTests(false);
    tests.resize(2);
    EXPECT_THROW(fitWearCurve(LawCurve::Form::Saturating, tests), std::invalid_argument);
}

// Issue 36.18: tests that cannot separate the constants (one path run three
// times: one cross-shear for a line in CS) are refused, naming them, where
// the fit used to return NaN standard errors.
TEST(WearCalibration, TestsThatCannotSeparateTheConstantsAreRefused) {
    std::vector<CalibrationTest> tests = makeTests(false);
    tests = {tests[1], tests[1], tests[1]};
    LawCurve truth;
    truth.a = 1.0e-16, truth.b = 6.0e-16;
    setMeasured(tests, truth, 0.01, 3);
    try {
        fitWearCurve(LawCurve::Form::Linear, tests);
        FAIL() << "an unidentifiable fit was returned";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("cannot separate at_zero and slope"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace kneewear
