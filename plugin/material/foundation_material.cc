#include "material/foundation_material.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace kneewear {
namespace {

void require(bool ok, const char* field, double value, const char* range) {
    if (ok) return;
    std::ostringstream msg;
    msg << "FoundationMaterial::validate(): " << field << " = " << value << " is outside "
        << range;
    throw std::invalid_argument(msg.str());
}

// x^n, by multiplication where n is a whole number up to 8 (the reference
// n = 3): several times cheaper than std::pow, which dominated the
// per-element cost, and within an ulp or two of it.
double raise(double x, double n) {
    if (n >= 0 && n <= 8 && n == std::floor(n)) {
        double y = 1;
        for (int i = 0; i < static_cast<int>(n); ++i) y *= x;
        return y;
    }
    return std::pow(x, n);
}

}  // namespace

FoundationMaterial FoundationMaterial::linearUhmwpe() { return FoundationMaterial{}; }

FoundationMaterial FoundationMaterial::nonlinearUhmwpe() {
    FoundationMaterial m;
    m.law = Law::Nonlinear;
    return m;
}

void FoundationMaterial::validate() const {
    require(poissonsRatio >= 0 && poissonsRatio < 0.5, "poissonsRatio", poissonsRatio, "[0, 0.5)");
    if (law == Law::Linear) {
        require(youngsModulus > 0 && std::isfinite(youngsModulus), "youngsModulus (Pa)",
                youngsModulus, "(0, inf)");
    } else {
        require(referenceStrain > 0 && std::isfinite(referenceStrain), "referenceStrain",
                referenceStrain, "(0, inf)");
        require(referencePressure > 0 && std::isfinite(referencePressure),
                "referencePressure (Pa)", referencePressure, "(0, inf)");
        require(exponent > 1 && std::isfinite(exponent), "exponent", exponent, "(1, inf)");
    }
}

double calcConfinementFactor(double nu) { return (1 + nu) * (1 - 2 * nu) / (1 - nu); }

double calcConfinedModulus(double E, double nu) { return E / calcConfinementFactor(nu); }

double calcLayerStrain(double d, double delta, double h) {
    if (d <= delta) return 0;
    return (d - delta) / (h - delta);
}

double calcUniaxialStrain(const FoundationMaterial& m, double p) {
    if (m.law == FoundationMaterial::Law::Linear) return p / m.youngsModulus;
    const double x = p / m.referencePressure;
    return 0.5 * m.referenceStrain * (x + raise(x, m.exponent));
}

double calcTangentModulus(const FoundationMaterial& m, double p) {
    if (m.law == FoundationMaterial::Law::Linear) return m.youngsModulus;
    const double x = p / m.referencePressure;
    return 1.0 / (0.5 * (m.referenceStrain / m.referencePressure) *
                  (1 + m.exponent * raise(x, m.exponent - 1)));
}

double calcPressureFromLayerStrain(const FoundationMaterial& m, double s) {
    if (s <= 0) return 0;
    const double c = calcConfinementFactor(m.poissonsRatio);
    if (m.law == FoundationMaterial::Law::Linear) return m.youngsModulus * s / c;
    // Solve f(x) = x + x^n - b = 0, x = p / p0, b = 2 s / (c eps0). f is
    // increasing and convex for x > 0, and both b and b^(1/n) bound the root
    // from above, so Newton from their minimum decreases monotonically.
    const double n = m.exponent;
    const double b = 2 * s / (c * m.referenceStrain);
    double x = std::min(b, std::pow(b, 1 / n));
    for (int it = 0; it < 60; ++it) {
        const double xn1 = raise(x, n - 1);
        const double step = (x + x * xn1 - b) / (1 + n * xn1);
        x -= step;
        if (std::abs(step) <= 1e-15 * x) break;
    }
    return m.referencePressure * x;
}


double calcStrainEnergyDensity(const FoundationMaterial& m, double s) {
    return calcStrainEnergyDensityAtPressure(m, calcPressureFromLayerStrain(m, s));
}

double calcStrainEnergyDensityAtPressure(const FoundationMaterial& m, double p) {
    if (p <= 0) return 0;
    const double c = calcConfinementFactor(m.poissonsRatio);
    if (m.law == FoundationMaterial::Law::Linear) return 0.5 * c * p * p / m.youngsModulus;
    const double X = p / m.referencePressure;
    const double n = m.exponent;
    return c * 0.5 * m.referenceStrain * m.referencePressure * (0.5 * X * X + n * raise(X, n + 1) / (n + 1));
}

}  // namespace kneewear
