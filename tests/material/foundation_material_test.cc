#include "material/foundation_material.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace kneewear {

TEST(FoundationMaterial, ConfinedModulusE1) {
    // E1: K = (1 - nu) E / ((1 + nu)(1 - 2 nu)); E = 463 MPa, nu = 0.46:
    // 0.54 * 463 / (1.46 * 0.08) = 2140.6 MPa.
    EXPECT_NEAR(calcConfinedModulus(463e6, 0.46), 0.54 * 463e6 / (1.46 * 0.08), 1e-3);
    EXPECT_NEAR(calcConfinedModulus(463e6, 0.46) / 1e6, 2140.58, 0.01);
    EXPECT_DOUBLE_EQ(calcConfinedModulus(1e6, 0.0), 1e6);  // no lateral confinement
    const FoundationMaterial m = FoundationMaterial::linearUhmwpe();
    EXPECT_DOUBLE_EQ(calcPressureFromLayerStrain(m, 0.01), 0.01 * calcConfinedModulus(463e6, 0.46));
}

TEST(FoundationMaterial, DamageOffsetE2) {
    // E2: p = K (d - delta) / (h - delta), zero where d <= delta.
    const double d = 3e-4, delta = 1e-4, h = 6e-3;
    EXPECT_DOUBLE_EQ(calcLayerStrain(d, 0, h), d / h);
    EXPECT_DOUBLE_EQ(calcLayerStrain(d, delta, h), (d - delta) / (h - delta));
    EXPECT_EQ(calcLayerStrain(delta, delta, h), 0);
    EXPECT_EQ(calcLayerStrain(0.5 * delta, delta, h), 0);
}

TEST(FoundationMaterial, NonlinearRoundTripsAndMatchesE3) {
    const FoundationMaterial m = FoundationMaterial::nonlinearUhmwpe();
    const double c = calcConfinementFactor(m.poissonsRatio);
    for (double s : {1e-8, 1e-5, 1e-3, 0.01, 0.05, 0.2, 0.6}) {
        const double p = calcPressureFromLayerStrain(m, s);
        // Round trip: the layer strain of that pressure is s again.
        EXPECT_NEAR(c * calcUniaxialStrain(m, p), s, 1e-13 * s) << s;
        // eps(p) = 0.5 eps0 (p/p0 + (p/p0)^3) by definition.
        const double x = p / 15.9e6;
        EXPECT_NEAR(calcUniaxialStrain(m, p), 0.5 * 0.0257 * (x + x * x * x), 1e-15);
        // E3 is the derivative dp/deps: compare with a central difference.
        const double dp = 1e-4 * p;
        const double slope = 2 * dp / (calcUniaxialStrain(m, p + dp) - calcUniaxialStrain(m, p - dp));
        EXPECT_NEAR(calcTangentModulus(m, p) / slope, 1, 1e-6) << s;
    }
    EXPECT_EQ(calcPressureFromLayerStrain(m, 0), 0);
    EXPECT_EQ(calcPressureFromLayerStrain(m, -0.1), 0);
}

TEST(FoundationMaterial, NonlinearTendsToLinearForSmallStrain) {
    // For p << p0, eps ~ 0.5 eps0 p / p0, i.e. the linear law with E = 2 p0 / eps0.
    const FoundationMaterial nl = FoundationMaterial::nonlinearUhmwpe();
    FoundationMaterial lin = FoundationMaterial::linearUhmwpe();
    lin.youngsModulus = 2 * nl.referencePressure / nl.referenceStrain;
    for (double s : {1e-3, 1e-4, 1e-5}) {
        const double ratio = calcPressureFromLayerStrain(nl, s) / calcPressureFromLayerStrain(lin, s);
        // Relative deviation is (p/p0)^2 to leading order.
        const double x = calcPressureFromLayerStrain(lin, s) / nl.referencePressure;
        EXPECT_NEAR(ratio, 1, 1.5 * x * x) << s;
        EXPECT_LT(ratio, 1);  // the cubic term only softens: p_nonlinear < p_linear
    }
    EXPECT_NEAR(calcTangentModulus(nl, 0), lin.youngsModulus, 1e-6);
}

namespace {
// Whole exponents take the multiplication path, fractional ones std::pow.
FoundationMaterial makeNonlinear(double exponent) {
    FoundationMaterial m = FoundationMaterial::nonlinearUhmwpe();
    m.exponent = exponent;
    return m;
}
}  // namespace

TEST(FoundationMaterial, PressureInvertsTheStrainLawForWholeAndFractionalExponents) {
    for (double n : {1.5, 2.0, 2.5, 3.0, 4.0, 8.0, 9.0}) {
        const FoundationMaterial m = makeNonlinear(n);
        const double c = calcConfinementFactor(m.poissonsRatio);
        for (double s : {1e-6, 1e-3, 0.02, 0.1, 0.5}) {
            const double p = calcPressureFromLayerStrain(m, s);
            EXPECT_NEAR(c * calcUniaxialStrain(m, p) / s, 1, 1e-13) << "n = " << n << ", s = " << s;
            // eps(p) against the law written out with std::pow.
            const double x = p / m.referencePressure;
            EXPECT_NEAR(calcUniaxialStrain(m, p) / (0.5 * m.referenceStrain * (x + std::pow(x, n))), 1, 1e-14);
            EXPECT_NEAR(calcTangentModulus(m, p) * 0.5 * (m.referenceStrain / m.referencePressure) *
                            (1 + n * std::pow(x, n - 1)),
                        1, 1e-14);
        }
    }
}

TEST(FoundationMaterial, StrainEnergyAtPressureIsAtItsStrain) {
    for (const FoundationMaterial& m : {FoundationMaterial::linearUhmwpe(), makeNonlinear(3), makeNonlinear(2.5)})
        for (double s : {1e-4, 0.03, 0.2}) {
            const double p = calcPressureFromLayerStrain(m, s);
            EXPECT_NEAR(calcStrainEnergyDensityAtPressure(m, p) / calcStrainEnergyDensity(m, s), 1, 1e-14);
        }
    // Linear: K s^2 / 2 with K = E / c.
    const FoundationMaterial lin = FoundationMaterial::linearUhmwpe();
    const double K = calcConfinedModulus(lin.youngsModulus, lin.poissonsRatio);
    EXPECT_NEAR(calcStrainEnergyDensityAtPressure(lin, K * 0.05) / (0.5 * K * 0.05 * 0.05), 1, 1e-14);
    EXPECT_EQ(calcStrainEnergyDensityAtPressure(lin, 0), 0);
}

TEST(FoundationMaterial, StrainEnergyIsIntegralOfPressure) {
    for (const FoundationMaterial& m :
         {FoundationMaterial::linearUhmwpe(), FoundationMaterial::nonlinearUhmwpe(), makeNonlinear(2.5)}) {
        const double s = 0.04;
        // Simpson's rule on p(s) over [0, s].
        const int n = 2000;
        double sum = 0;
        for (int i = 0; i <= n; ++i) {
            const double w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
            sum += w * calcPressureFromLayerStrain(m, s * i / n);
        }
        EXPECT_NEAR(calcStrainEnergyDensity(m, s) / (sum * s / (3 * n)), 1, 1e-9);
    }
}

TEST(FoundationMaterial, ValidateNamesFieldAndRange) {
    FoundationMaterial m = FoundationMaterial::linearUhmwpe();
    m.poissonsRatio = 0.5;
    try {
        m.validate();
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("poissonsRatio = 0.5"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("[0, 0.5)"), std::string::npos) << e.what();
    }
    m = FoundationMaterial::nonlinearUhmwpe();
    m.exponent = 1;
    EXPECT_THROW(m.validate(), std::invalid_argument);
    EXPECT_NO_THROW(FoundationMaterial::nonlinearUhmwpe().validate());
}

}  // namespace kneewear
