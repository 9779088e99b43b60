// One element's response (contact/element_response.h) against its equations,
// without a Simbody system: E2's offsets, the confined modulus, damping,
// regularised friction, the tangent stiffness and the slip frame.
#include "contact/element_response.h"

#include <gtest/gtest.h>

#include <cmath>

namespace kneewear {
namespace {

constexpr double kArea = 1e-6, kThickness = 6e-3;  // m^2, m

// An element 0.1 mm into a flat rigid surface, both normals along z.
ElementContact makeElement(double deflection) {
    ElementContact c;
    c.deflection = deflection;
    c.layerNormalInG = SimTK::Vec3(0, 0, 1);
    c.rigidNormalInG = SimTK::Vec3(0, 0, -1);
    return c;
}

TEST(ElementResponse, LinearPressureIsTheConfinedModulusTimesTheOffsetStrain) {
    const FoundationMaterial mat = FoundationMaterial::linearUhmwpe();
    const double K = calcConfinedModulus(mat.youngsModulus, mat.poissonsRatio);
    for (const double delta : {0.0, 2e-5}) {
        ElementContact c = makeElement(1e-4);
        calcElementResponse({mat}, kArea, kThickness, delta, SimTK::Vec3(0), SimTK::Rotation(), c);
        EXPECT_NEAR(c.pressure, K * (1e-4 - delta) / (kThickness - delta), 1e-9 * c.pressure);  // E2
        EXPECT_NEAR(c.forceOnLayerInG[2], -c.pressure * kArea, 1e-12);
        EXPECT_NEAR(c.normalStiffness, K / (kThickness - delta) * kArea, 1e-9 * c.normalStiffness);
        EXPECT_NEAR(c.strainEnergy, 0.5 * c.pressure * (1e-4 - delta) * kArea, 1e-9 * c.strainEnergy);
    }
    ElementContact worn = makeElement(1e-4);  // worn past the interpenetration: no load
    calcElementResponse({mat}, kArea, kThickness, 1e-4, SimTK::Vec3(0), SimTK::Rotation(), worn);
    EXPECT_EQ(worn.pressure, 0.0);
    EXPECT_EQ(worn.normalStiffness, 0.0);
}

TEST(ElementResponse, TheNormalStiffnessIsTheForcesRateWithDeflection) {
    const FoundationMaterial mat = FoundationMaterial::nonlinearUhmwpe();
    const double d = 3e-4, step = 1e-9;
    const auto force = [&](double deflection) {
        ElementContact c = makeElement(deflection);
        calcElementResponse({mat}, kArea, kThickness, 5e-5, SimTK::Vec3(0), SimTK::Rotation(), c);
        return -c.forceOnLayerInG[2];
    };
    ElementContact c = makeElement(d);
    calcElementResponse({mat}, kArea, kThickness, 5e-5, SimTK::Vec3(0), SimTK::Rotation(), c);
    EXPECT_NEAR(c.normalStiffness, (force(d + step) - force(d - step)) / (2 * step), 1e-6 * c.normalStiffness);
}

TEST(ElementResponse, DampingScalesPressureAndStiffnessByTheApproachRate) {
    const FoundationMaterial mat = FoundationMaterial::linearUhmwpe();
    ElementContact still = makeElement(1e-4), closing = makeElement(1e-4);
    calcElementResponse({mat, 0.5}, kArea, kThickness, 0, SimTK::Vec3(0), SimTK::Rotation(), still);
    // v_rel . n = -0.2 m/s: the surfaces approach, p x (1 + 0.5 * 0.2).
    calcElementResponse({mat, 0.5}, kArea, kThickness, 0, SimTK::Vec3(0, 0, -0.2), SimTK::Rotation(), closing);
    EXPECT_NEAR(closing.pressure, 1.1 * still.pressure, 1e-12 * still.pressure);
    EXPECT_NEAR(closing.normalStiffness, 1.1 * still.normalStiffness, 1e-12 * still.normalStiffness);
}

TEST(ElementResponse, FrictionIsRegularisedCoulombAlongTheSlipInTheRigidSurface) {
    const FoundationMaterial mat = FoundationMaterial::linearUhmwpe();
    ElementContact c = makeElement(1e-4);
    // Sliding along x at 2 mm/s with an approach component along the rigid
    // normal, which is not slip; the slip reported in B, turned 90 deg about z.
    const SimTK::Rotation R_BG(SimTK::Pi / 2, SimTK::ZAxis);
    calcElementResponse({mat, 0, 0.1, 1e-3}, kArea, kThickness, 0, SimTK::Vec3(2e-3, 0, -1e-3), R_BG, c);
    EXPECT_NEAR(c.forceOnLayerInG[0], 0.1 * c.pressure * kArea * std::tanh(2.0), 1e-12);
    EXPECT_NEAR(c.forceOnLayerInG[1], 0, 1e-15);
    EXPECT_NEAR((c.slipVelocityInB - R_BG * SimTK::Vec3(2e-3, 0, 0)).norm(), 0, 1e-18);
}

}  // namespace
}  // namespace kneewear
