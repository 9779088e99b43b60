// The pin-on-plate rig (rigs/pin_on_plate) against closed forms: a flat pin
// under constant load carries a uniform pressure F / A; an A x B rectangle at
// constant speed has cross-shear min(A, B) / (A + B) and slides 2 (A + B) per
// cycle, a linear stroke 0, a circle 1/2; Archard volume is k F S N.
#include "pin_on_plate/pin_on_plate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "common/test_helpers.h"
#include "driver/damage_driver.h"
#include "indenter/sphere_indenter.h"
#include "material/foundation_material.h"
#include "registry.h"

namespace kneewear {
namespace {

using testing::expectInputError;

struct PinRun {
    CycleSlidingSummary sliding;
    double wearVolume = 0;
    double minPressure = 0, maxPressure = 0;
};

PinRun runPin(const PinOnPlateSpec& spec, int frames, double cycles = 1e5) {
    PinOnPlateRig rig(spec);
    DriverSettings settings;
    settings.laws.wearFactor = wearFactorSiFromMm3PerNm(2.59e-7);
    settings.laws.creepEnabled = false;
    settings.evolution.method = EvolutionRule::Method::None;
    settings.totalCycles = cycles;
    settings.framesPerCycle = frames;
    PinRun run;
    run.minPressure = SimTK::Infinity;
    auto onStep = [&](const StepRecord&, const SimulationView& view) {
        run.sliding = calcCycleSlidingSummaries(view.loading, rig.getContact().getParameters().regions,
                                                calcCrossShears(view.loading, CrossShearConvention::WorkWeightedTensor))
                          .back();
        for (const ContactReport& r : view.reports)
            for (const ElementContact& c : r.proximity)
                run.minPressure = std::min(run.minPressure, c.pressure),
                run.maxPressure = std::max(run.maxPressure, c.pressure);
    };
    run.wearVolume = DamageDriver(rig, settings).run(false, onStep).steps.back().measures.back().wearVolume;
    return run;
}

PinOnPlateSpec rectangle(double A, double B) {
    PinOnPlateSpec spec;
    spec.path.shape = PlatePath::Shape::Rectangle;
    spec.path.a = A, spec.path.b = B;
    spec.pinCells = 12;
    return spec;
}

TEST(PinOnPlate, ARectanglesCrossShearIsItsShortSideOverBothSides) {
    // 1 mm of path per frame, so each side gets its share of the frames.
    for (const auto& [A, B] : {std::pair{25e-3, 10e-3}, {10e-3, 10e-3}, {10e-3, 30e-3}, {20e-3, 2e-3}}) {
        const PinOnPlateSpec spec = rectangle(A, B);
        const PinRun run = runPin(spec, static_cast<int>(std::lround(2 * (A + B) / 1e-3)));
        EXPECT_NEAR(run.sliding.crossShear, std::min(A, B) / (A + B), 1e-9) << A << " x " << B;
        EXPECT_NEAR(run.sliding.slidingDistance, 2 * (A + B), 1e-9 * (A + B)) << A << " x " << B;
    }
}

TEST(PinOnPlate, AFlatPinCarriesTheLoadAsAUniformPressureAndWearsKFSN) {
    PinOnPlateSpec spec = rectangle(25e-3, 10e-3);
    spec.load = 120;
    const double N = 2e5;
    const PinRun run = runPin(spec, 70, N);
    PinOnPlateRig rig(spec);
    double area = 0;
    for (double a : rig.getContact().getLayerSurface().areas) area += a;
    EXPECT_NEAR(run.minPressure, spec.load / area, 1e-9 * spec.load / area);
    EXPECT_NEAR(run.maxPressure, spec.load / area, 1e-9 * spec.load / area);
    const double k = wearFactorSiFromMm3PerNm(2.59e-7), S = spec.path.calcSlidingDistancePerCycle();
    EXPECT_NEAR(run.wearVolume, k * spec.load * S * N, 1e-9 * run.wearVolume);  // Archard: V = k F S N
}

TEST(PinOnPlate, LinearStrokeHasNoCrossShearACircleOneHalfAndPinRotationAddsIt) {
    PinOnPlateSpec linear;
    linear.path.shape = PlatePath::Shape::Linear;
    linear.path.a = 20e-3;
    linear.pinCells = 12;
    EXPECT_NEAR(runPin(linear, 40).sliding.crossShear, 0, 1e-12);
    EXPECT_NEAR(runPin(linear, 40).sliding.slidingDistance, 40e-3, 1e-12);

    PinOnPlateSpec circle = linear;
    circle.path.shape = PlatePath::Shape::Circle;
    EXPECT_NEAR(runPin(circle, 64).sliding.crossShear, 0.5, 1e-9);

    // Turning the pin while the plate reciprocates slides its rim across the stroke.
    PinOnPlateSpec turning = linear;
    turning.pinRotationAmplitude = 20 * SimTK::Pi / 180;
    EXPECT_GT(runPin(turning, 40).sliding.crossShear, 0.01);
}

// A spherical end on the flat plate is the sphere-on-layer case turned over:
// peak pressure K delta / h at the indentation delta whose closed-form force
// (calcSphereOnLayerForce) is the load, to the cap's discretization.
TEST(PinOnPlate, ASphericalEndCarriesTheLoadAsTheSphereOnLayerClosedForm) {
    PinOnPlateSpec spec = rectangle(25e-3, 10e-3);
    spec.pinEndRadius = 20e-3, spec.pinCells = 60, spec.load = 40;
    const PinRun run = runPin(spec, 70, 1e3);
    const double K = calcConfinedModulus(spec.material.youngsModulus, spec.material.poissonsRatio);
    double lo = 0, hi = 1e-3;  // bisect the closed form for delta
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        (calcSphereOnLayerForce(K, spec.pinLength, spec.pinEndRadius, mid) < spec.load ? lo : hi) = mid;
    }
    EXPECT_NEAR(run.maxPressure, K * lo / spec.pinLength, 0.03 * K * lo / spec.pinLength);
    EXPECT_NEAR(run.sliding.crossShear, 10.0 / 35.0, 2e-3);  // still the path's, to the cap's pressure field
}

// A path from a file: a 20 mm circle given as 48 rows is the circle (CS 1/2,
// sliding pi D); rows of a linear stroke with a rotation column turn the pin.
TEST(PinOnPlate, APathTableIsSplinedThroughItsRows) {
    std::ostringstream circle, stroke;
    circle << "time_s,x_mm,y_mm\n";
    stroke << "time_s,x_mm,y_mm,rotation_deg\n";
    for (int i = 0; i < 48; ++i) {
        const double t = 2.0 * i / 48, th = 2 * SimTK::Pi * i / 48;
        circle << t << ',' << 10 * std::cos(th) << ',' << 10 * std::sin(th) << '\n';
        stroke << t << ',' << 10 * std::cos(th) << ",0," << 15 * std::sin(th) << '\n';
    }
    const std::string source = KNEEWEAR_SOURCE_DIR;
    auto specOf = [&](const std::string& name, const std::string& rows) {
        const std::string file = testing::writeTestFile(name, rows);
        return makePinOnPlateSpec(readStudy(source + "/rigs/pin_on_plate/default.toml",
                                            {"station.path={shape=\"table\", file=\"" + file + "\", cycle_s=2.0}"}));
    };
    PinOnPlateSpec fromCircle = specOf("circle.csv", circle.str());
    fromCircle.pinCells = 8;
    const PinRun run = runPin(fromCircle, 96);
    EXPECT_NEAR(run.sliding.crossShear, 0.5, 1e-3);
    EXPECT_NEAR(fromCircle.path.calcSlidingDistancePerCycle(), SimTK::Pi * 20e-3, 1e-4 * SimTK::Pi * 20e-3);
    EXPECT_NEAR(run.sliding.slidingDistance, SimTK::Pi * 20e-3, 1e-3 * SimTK::Pi * 20e-3);

    PinOnPlateSpec turning = specOf("stroke.csv", stroke.str());
    turning.pinCells = 8;
    ASSERT_TRUE(turning.path.rotation);
    EXPECT_GT(runPin(turning, 96).sliding.crossShear, 0.01);
    expectInputError([&] { specOf("no_y.csv", "time_s,x_mm\n0,1\n0.5,2\n1,3\n"); }, {"no_y.csv", "has no column 'y_mm'"});
    expectInputError([&] { specOf("short.csv", "time_s,x_mm,y_mm\n0,1,0\n1,2,0\n"); }, {"short.csv", ">= 3 rows"});
}

TEST(PinOnPlate, TheStudyNamesItsFieldsInTheirUnits) {
    const std::string source = KNEEWEAR_SOURCE_DIR;
    const Study study = readStudy(source + "/rigs/pin_on_plate/default.toml");
    const PinOnPlateSpec spec = makePinOnPlateSpec(study);
    EXPECT_NEAR(spec.pinDiameter, 9e-3, 1e-15);
    EXPECT_NEAR(spec.path.speed, 0.035, 1e-15);
    EXPECT_NEAR(spec.path.calcCycleDuration(), 2.0, 1e-12);  // 70 mm at 35 mm/s
    EXPECT_EQ(makeRig(study)->getName(), "pin-on-plate");
    expectInputError([&] { makeRig(readStudy(source + "/rigs/pin_on_plate/default.toml", {"station.path.shape=\"square\""})); },
                     {"station.path.shape", "\"rectangle\""});
    Study noSpeed = study;
    noSpeed.station["path"].erase("speed_mm_per_s");
    expectInputError([&] { makePinOnPlateSpec(noSpeed); },
                     {"station.path.speed_mm_per_s", "required by path 'rectangle'"});
    Study noShape = study;
    noShape.station["path"].erase("shape");
    expectInputError([&] { makePinOnPlateSpec(noShape); }, {"station.path.shape", "required", "\"ellipse\""});
    Study noFile = study;
    noFile.station["path"] = {{"shape", "table"}, {"cycle_s", 1.0}, {"file", ""}};
    expectInputError([&] { makePinOnPlateSpec(noFile); }, {"station.path.file", "empty", "by path 'table'"});
    expectInputError(
        [&] { makeRig(readStudy(source + "/rigs/pin_on_plate/default.toml", {"station.path.stroke_mm=20.0"})); },
        {"unknown field 'station.path.stroke_mm'"});
    expectInputError([&] { makeRig(readStudy(source + "/rigs/pin_on_plate/default.toml", {"implant.side=\"right\""})); },
                     {"implant", "pin-on-plate"});
}

}  // namespace
}  // namespace kneewear
