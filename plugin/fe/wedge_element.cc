#include "fe/wedge_element.h"

#include <cmath>
#include <stdexcept>
#include <vector>

namespace kneewear {
namespace {

// A point of the reference wedge: (xi, eta) in the triangle, zeta in [-1, 1]
// (+1 the top), with its weight (the reference volume is 1).
struct GaussPoint {
    double xi, eta, zeta, weight;
};

const std::array<GaussPoint, 6>& getGaussPoints() {
    static const double z = 1 / std::sqrt(3.0);
    static const std::array<GaussPoint, 6> points = {{{1.0 / 6, 1.0 / 6, z, 1.0 / 6},
                                                      {2.0 / 3, 1.0 / 6, z, 1.0 / 6},
                                                      {1.0 / 6, 2.0 / 3, z, 1.0 / 6},
                                                      {1.0 / 6, 1.0 / 6, -z, 1.0 / 6},
                                                      {2.0 / 3, 1.0 / 6, -z, 1.0 / 6},
                                                      {1.0 / 6, 2.0 / 3, -z, 1.0 / 6}}};
    return points;
}

// The stiffness's integration points: the 6-point rule, or the two on the
// centroid line (CalculiX's C3D6).
const std::vector<GaussPoint>& getStiffnessPoints(WedgeIntegration integration) {
    static const double z = 1 / std::sqrt(3.0);
    static const std::vector<GaussPoint> sixPoints(getGaussPoints().begin(), getGaussPoints().end());
    static const std::vector<GaussPoint> centroidLine = {{1.0 / 3, 1.0 / 3, z, 0.5}, {1.0 / 3, 1.0 / 3, -z, 0.5}};
    return integration == WedgeIntegration::CentroidLine ? centroidLine : sixPoints;
}

// The shape functions' gradients in x (3 x 6, m^-1) and |det J| at a point.
struct Gradients {
    Eigen::Matrix<double, 3, 6> dN;
    double detJ;
};

Gradients calcGradients(const WedgeNodes& x, double xi, double eta, double zeta) {
    const double L[3] = {1 - xi - eta, xi, eta};
    const double dL[3][2] = {{-1, -1}, {1, 0}, {0, 1}};
    Eigen::Matrix<double, 3, 6> dRef;  // d/dxi, d/deta, d/dzeta of N_a
    for (int a = 0; a < 3; ++a)
        for (int side = 0; side < 2; ++side) {  // side 0: top (1 + zeta) / 2; side 1: bottom
            const double f = side == 0 ? (1 + zeta) / 2 : (1 - zeta) / 2, df = side == 0 ? 0.5 : -0.5;
            const int n = a + 3 * side;
            dRef(0, n) = dL[a][0] * f;
            dRef(1, n) = dL[a][1] * f;
            dRef(2, n) = L[a] * df;
        }
    Eigen::Matrix3d J = Eigen::Matrix3d::Zero();  // J(i, r) = dx_i / dxi_r
    for (int n = 0; n < 6; ++n)
        for (int i = 0; i < 3; ++i) J.row(i) += x[n][i] * dRef.col(n).transpose();
    const double det = J.determinant();
    if (!(std::abs(det) > 0)) throw std::invalid_argument("calcWedgeStiffness: a degenerate wedge (det J = 0)");
    return {J.transpose().inverse() * dRef, std::abs(det)};
}

using StrainMatrix = Eigen::Matrix<double, 6, 18>;

// B at a point, with its volumetric part replaced by that of the element's
// mean gradients `mean` when given (B-bar).
StrainMatrix calcStrainMatrix(const Eigen::Matrix<double, 3, 6>& dN, const Eigen::Matrix<double, 3, 6>* mean) {
    StrainMatrix B = StrainMatrix::Zero();
    for (int a = 0; a < 6; ++a) {
        const double bx = dN(0, a), by = dN(1, a), bz = dN(2, a);
        B(0, 3 * a) = bx;
        B(1, 3 * a + 1) = by;
        B(2, 3 * a + 2) = bz;
        B(3, 3 * a + 1) = bz, B(3, 3 * a + 2) = by;
        B(4, 3 * a) = bz, B(4, 3 * a + 2) = bx;
        B(5, 3 * a) = by, B(5, 3 * a + 1) = bx;
        if (!mean) continue;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) B(i, 3 * a + j) += ((*mean)(j, a) - dN(j, a)) / 3;
    }
    return B;
}

// The element mean of the gradients (B-bar's volumetric part), and the volume.
std::pair<Eigen::Matrix<double, 3, 6>, double> calcMeanGradients(const WedgeNodes& x) {
    Eigen::Matrix<double, 3, 6> sum = Eigen::Matrix<double, 3, 6>::Zero();
    double volume = 0;
    for (const GaussPoint& g : getGaussPoints()) {
        const Gradients G = calcGradients(x, g.xi, g.eta, g.zeta);
        sum += G.dN * (G.detJ * g.weight);
        volume += G.detJ * g.weight;
    }
    return {sum / volume, volume};
}

}  // namespace

Eigen::Matrix<double, 6, 6> calcIsotropicElasticity(double E, double nu) {
    if (!(E > 0) || !(nu >= 0 && nu < 0.5))
        throw std::invalid_argument("calcIsotropicElasticity: E = " + std::to_string(E) + " Pa, nu = " + std::to_string(nu) +
                                    "; expected E > 0 and 0 <= nu < 0.5");
    const double lambda = E * nu / ((1 + nu) * (1 - 2 * nu)), mu = E / (2 * (1 + nu));
    Eigen::Matrix<double, 6, 6> D = Eigen::Matrix<double, 6, 6>::Zero();
    D.topLeftCorner<3, 3>().setConstant(lambda);
    for (int i = 0; i < 3; ++i) D(i, i) += 2 * mu, D(i + 3, i + 3) = mu;
    return D;
}

WedgeStiffness calcWedgeStiffness(const WedgeNodes& x, const Eigen::Matrix<double, 6, 6>& D, WedgeIntegration integration) {
    const auto [mean, volume] = calcMeanGradients(x);
    (void)volume;
    const Eigen::Matrix<double, 3, 6>* bar = integration == WedgeIntegration::MeanDilatation ? &mean : nullptr;
    WedgeStiffness K = WedgeStiffness::Zero();
    for (const GaussPoint& g : getStiffnessPoints(integration)) {
        const Gradients G = calcGradients(x, g.xi, g.eta, g.zeta);
        const StrainMatrix B = calcStrainMatrix(G.dN, bar);
        K += B.transpose() * D * B * (G.detJ * g.weight);
    }
    return K;
}

Voigt calcWedgeStress(const WedgeNodes& x, const Eigen::Matrix<double, 6, 6>& D, WedgeIntegration integration,
                      const WedgeDisplacements& u) {
    const auto [mean, volume] = calcMeanGradients(x);
    (void)volume;
    const Gradients G = calcGradients(x, 1.0 / 3, 1.0 / 3, 0);
    return D * calcStrainMatrix(G.dN, integration == WedgeIntegration::MeanDilatation ? &mean : nullptr) * u;
}

double calcWedgeVolume(const WedgeNodes& x) { return calcMeanGradients(x).second; }

}  // namespace kneewear
