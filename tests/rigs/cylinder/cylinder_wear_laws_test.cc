// Wear laws on the cylinder-on-plate rig (damage/wear_law.h against
// docs/method.md section 6's geometry). The area law V = C A S: every element in
// contact wears C S per cycle, whatever its pressure, so the volume is
// C N S times the contact area 2 a w of A4, and doubling the load grows it
// only as the contact widens; Archard's volume doubles (A1). A k(CS) law
// with constant k reproduces the constant-k run bit for bit.
#include <gtest/gtest.h>

#include <cmath>

#include "cylinder/cylinder_validation.h"

namespace kneewear {
namespace {

LawCurve constantCurve(double value) {
    LawCurve c;
    c.a = value;  // linear a + 0 CS
    return c;
}

DriverResult runOneSimulation(const CylinderOnPlateSpec& spec, const DamageLaws& laws, double cycles) {
    CylinderOnPlateRig rig(spec);
    DriverSettings settings;
    settings.laws = laws;
    settings.laws.creepEnabled = false;
    settings.evolution.method = EvolutionRule::Method::None;
    settings.totalCycles = cycles;
    settings.framesPerCycle = 4;
    settings.detectionThreshold = 0;
    return DamageDriver(rig, settings).run();
}

DamageLaws areaLaw(double C) {
    DamageLaws laws;
    laws.wearLaw = std::make_shared<CrossShearAreaWear>(constantCurve(C), CrossShearConvention::WorkWeightedTensor);
    return laws;
}

TEST(CylinderWearLaws, AreaLawWearsEachElementInContactCTimesTheDistanceSlid) {
    const CylinderOnPlateSpec spec;
    const double C = 2e-10, N = 1e6, S = spec.calcSlidingDistancePerCycle();
    const DriverResult result = runOneSimulation(spec, areaLaw(C), N);
    const CylinderWearSolution initial =
        calcCylinderWearClosedForm(makeCylinderWearInputs(spec, 0), 0);  // a of A4 at N = 0
    const double cell = spec.plateLength / spec.plateCells;
    CylinderOnPlateRig rig(spec);
    const SurfaceMesh& plate = rig.getContact().getLayerSurface();
    double wornArea = 0;
    int inside = 0;
    for (int e = 0; e < plate.getNumElements(); ++e) {
        const double x = std::abs(plate.centroids[e][0]), wear = result.finalState.wearDepth[e];
        if (wear > 0) wornArea += plate.areas[e];
        if (x < initial.halfWidth - cell) {
            // The slip is omega r at the hit point, which sits within the
            // indentation (micrometres) of the radius R_c: 1e-4 of S bounds it.
            EXPECT_NEAR(wear, C * N * S, 1e-4 * C * N * S) << "element " << e << " at x = " << x;
            ++inside;
        } else if (x > initial.halfWidth + cell) {
            EXPECT_EQ(wear, 0.0) << "element " << e << " at x = " << x;
        }
    }
    EXPECT_GT(inside, 10);
    // Volume: C N S per unit worn area; the worn area is A3's 2 a w to a cell each side.
    const DamageMeasures& total = result.steps.back().measures.back();
    EXPECT_NEAR(total.wearVolume, C * N * S * wornArea, 1e-4 * total.wearVolume);
    EXPECT_NEAR(wornArea, 2 * initial.halfWidth * spec.plateWidth, 2 * cell * spec.plateWidth);
}

TEST(CylinderWearLaws, AreaLawIgnoresPressureWhereArchardDoesNot) {
    CylinderOnPlateSpec light, heavy;
    heavy.load = 2 * light.load;
    DamageLaws archard;
    archard.wearFactor = getCylinderValidationWearFactor();
    auto volume = [](const CylinderOnPlateSpec& spec, const DamageLaws& laws) {
        return runOneSimulation(spec, laws, 1e6).steps.back().measures.back().wearVolume;
    };
    // A1: V = k N S F_n, to the discretization (one cell at each contact edge).
    EXPECT_NEAR(volume(heavy, archard) / volume(light, archard), 2.0, 1e-3);
    // The area law grows with the contact width only: a(2F) / a(F) of A4-A6.
    const double aLight = calcCylinderWearClosedForm(makeCylinderWearInputs(light, 0), 0).halfWidth;
    const double aHeavy = calcCylinderWearClosedForm(makeCylinderWearInputs(heavy, 0), 0).halfWidth;
    const double cellFraction = light.plateLength / light.plateCells / aLight;
    EXPECT_NEAR(volume(heavy, areaLaw(1e-10)) / volume(light, areaLaw(1e-10)), aHeavy / aLight, 2 * cellFraction);
    EXPECT_LT(aHeavy / aLight, 1.3);  // ~2^(1/3): far from Archard's 2
}

TEST(CylinderWearLaws, ConstantCrossShearFactorIsTheConstantArchardRunBitForBit) {
    const CylinderOnPlateSpec spec;
    DamageLaws constant, crossShear;
    constant.wearFactor = getCylinderValidationWearFactor();
    crossShear.wearLaw = std::make_shared<CrossShearArchardWear>(
        constantCurve(constant.wearFactor), std::nullopt, CrossShearConvention::WorkWeightedTensor);
    CylinderOnPlateRig a(spec), b(spec);
    DriverSettings settings;
    settings.laws.creepEnabled = false;
    settings.totalCycles = 2e6;
    settings.framesPerCycle = 4;
    settings.evolution = {EvolutionRule::Method::Variable, 0, 0.01};
    settings.laws.wearFactor = constant.wearFactor;
    const DriverResult ra = DamageDriver(a, settings).run();
    settings.laws = crossShear;
    settings.laws.creepEnabled = false;
    const DriverResult rb = DamageDriver(b, settings).run();
    ASSERT_EQ(ra.steps.size(), rb.steps.size());
    EXPECT_GT(ra.steps.size(), 1u);
    EXPECT_EQ(ra.finalState.wearDepth, rb.finalState.wearDepth);
}

}  // namespace
}  // namespace kneewear
