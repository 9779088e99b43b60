#include "machine/pseudo_transient.h"

#include <algorithm>
#include <cmath>

namespace kneewear {

std::optional<Eigen::VectorXd> calcPseudoTransientStep(const Eigen::MatrixXd& A, const Eigen::VectorXd& r,
                                                       double damping) {
    const double unit = A.diagonal().cwiseAbs().maxCoeff();
    if (!(unit > 0)) return std::nullopt;
    const double softest =
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(0.5 * (A + A.transpose()), Eigen::EigenvaluesOnly)
            .eigenvalues()[0];
    const double mu = std::max(damping * unit, -2 * softest);
    Eigen::VectorXd dx = (A + mu * Eigen::MatrixXd::Identity(A.rows(), A.cols())).colPivHouseholderQr().solve(r);
    if (!dx.allFinite()) return std::nullopt;
    return dx;
}

double calcNextPseudoTransientDamping(double damping, double meritBefore, double meritAfter) {
    return std::clamp(damping * std::sqrt(meritAfter / meritBefore), 1e-8, 1e2);
}

}  // namespace kneewear
