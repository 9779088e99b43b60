// Pressure laws of the elastic-foundation layer (docs/method.md section 2).
//
// A bed of independent springs: element strain s = (d - delta) / (h - delta),
// where d is the undeformed interpenetration (m) along the element's original
// normal, h the undeformed layer thickness (m) and delta the accumulated
// damage depth (m) (E2). The confined layer relates s to pressure p through
// the uniaxial law eps(p):
//
//     s = c * eps(p),      c = (1 + nu)(1 - 2 nu) / (1 - nu)
//
//   linear      eps(p) = p / E                          =>  p = K s,  K = E / c   (E1)
//   nonlinear   eps(p) = 0.5 eps0 (p/p0 + (p/p0)^n)     (integral of E3's 1/E(p))
//
// Symbols and units
//   E     Young's modulus (Pa)            nu   Poisson's ratio (-)
//   K     confined (oedometric) modulus (Pa)
//   eps0  reference strain (-)            p0   reference pressure (Pa)
//   n     hardening exponent (-), n > 1
//
// Reference values (UHMWPE): linear E = 463 MPa; nonlinear eps0 = 0.0257,
// p0 = 15.9 MPa, n = 3; nu = 0.46 for both. For small strain the nonlinear
// law tends to the linear one with E = 2 p0 / eps0 (1237 MPa).
//
// Pitfall: s >= 1 means the rigid surface has gone through the whole layer;
// the laws still return a number, but the contact model flags such elements.
#pragma once

namespace kneewear {

/// Young's moduli (Pa) UHMWPE inserts plausibly have: conventional and
/// highly cross-linked grades measure about 0.5 to 1.5 GPa in compression
/// (the method's linear law: 463 MPa; its nonlinear law's small-strain
/// modulus: 1237 MPa); 300 to 3000 MPa brackets them with margin. A modulus
/// outside (an OpenSim JAM model's 46.3 MPa, a tenth) is questioned, not refused.
constexpr double kMinUhmwpeModulus = 300e6, kMaxUhmwpeModulus = 3000e6;
inline bool isPlausibleUhmwpeModulus(double youngsModulus) {
    return youngsModulus >= kMinUhmwpeModulus && youngsModulus <= kMaxUhmwpeModulus;
}

/// Material of the elastic-foundation layer. All moduli and pressures in Pa.
struct FoundationMaterial {
    enum class Law { Linear, Nonlinear };
    Law law = Law::Linear;
    double youngsModulus = 463e6;      ///< E (Pa), linear law
    double poissonsRatio = 0.46;       ///< nu (-), both laws; in [0, 0.5)
    double referenceStrain = 0.0257;   ///< eps0 (-), nonlinear law
    double referencePressure = 15.9e6; ///< p0 (Pa), nonlinear law
    double exponent = 3.0;             ///< n (-), nonlinear law, > 1

    /// Linear UHMWPE of docs/method.md: E = 463 MPa, nu = 0.46.
    static FoundationMaterial linearUhmwpe();
    /// Nonlinear UHMWPE of docs/method.md E3: eps0 = 0.0257, p0 = 15.9 MPa, n = 3, nu = 0.46.
    static FoundationMaterial nonlinearUhmwpe();

    /// Throws std::invalid_argument naming the field, its value and the legal range.
    void validate() const;
};

/// c = (1 + nu)(1 - 2 nu) / (1 - nu): layer strain per uniaxial strain.
double calcConfinementFactor(double poissonsRatio);

/// K = (1 - nu) E / ((1 + nu)(1 - 2 nu)) (Pa) (E1).
double calcConfinedModulus(double youngsModulus, double poissonsRatio);

/// s = (d - delta) / (h - delta), or 0 where d <= delta (E2). Lengths in m;
/// requires h > delta.
double calcLayerStrain(double deflection, double damageDepth, double thickness);

/// Uniaxial strain eps(p) of the material at pressure p (Pa).
double calcUniaxialStrain(const FoundationMaterial& material, double pressure);

/// Tangent modulus dp/deps (Pa) at pressure p (Pa); E3 for the nonlinear law.
double calcTangentModulus(const FoundationMaterial& material, double pressure);

/// Pressure p (Pa) at layer strain s: solves c eps(p) = s. Linear: p = K s.
/// Nonlinear: Newton on the monotone, convex residual from an upper bound,
/// so it converges from above in a few steps. Returns 0 for s <= 0.
double calcPressureFromLayerStrain(const FoundationMaterial& material, double layerStrain);


/// Strain energy per unit undeformed volume of the confined layer (J/m^3) at
/// layer strain s: integral of p ds from 0 to s. Linear: K s^2 / 2.
/// Nonlinear: c (eps0 p0 / 2) (X^2/2 + n X^(n+1)/(n+1)), X = p(s)/p0.
double calcStrainEnergyDensity(const FoundationMaterial& material, double layerStrain);

/// The same density (J/m^3) at the strain where the pressure is p (Pa), for
/// callers that have solved for p already. Linear: c p^2 / (2 E).
double calcStrainEnergyDensityAtPressure(const FoundationMaterial& material, double pressure);

}  // namespace kneewear
