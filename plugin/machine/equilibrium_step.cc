#include "machine/equilibrium_step.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kneewear {

void calcScaledSystem(const Eigen::MatrixXd& K, const std::vector<double>& r, const std::vector<double>& scale,
                      const Eigen::VectorXd& stepScale, Eigen::MatrixXd& A, Eigen::VectorXd& rhs) {
    const int n = static_cast<int>(r.size());
    A.resize(n, n);
    rhs.resize(n);
    for (int a = 0; a < n; ++a) {
        rhs[a] = r[a] / scale[a];
        for (int b = 0; b < n; ++b) A(a, b) = K(a, b) * stepScale[b] / scale[a];
    }
}

std::vector<bool> addDamping(Eigen::MatrixXd& A, double mu, double floorFraction) {
    const double floor = floorFraction * A.diagonal().cwiseAbs().maxCoeff();
    std::vector<bool> neutral(A.rows());
    for (int a = 0; a < A.rows(); ++a) {
        neutral[a] = std::abs(A(a, a)) < floor;
        A(a, a) += mu * std::max(std::abs(A(a, a)), floor);
    }
    return neutral;
}

Eigen::VectorXd solveLeastNorm(const Eigen::MatrixXd& A, const Eigen::VectorXd& rhs, const Eigen::VectorXd& stepScale,
                               double threshold) {
    Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> solver(A.rows(), A.cols());
    solver.setThreshold(threshold);
    solver.compute(A);
    return stepScale.cwiseProduct(solver.solve(rhs));
}

double calcStepLimit(const Eigen::VectorXd& dx, const std::vector<double>& cap) {
    double limit = 1;
    for (size_t a = 0; a < cap.size(); ++a) limit = std::min(limit, cap[a] / std::max(std::abs(dx[a]), 1e-300));
    return limit;
}

double calcMerit(const std::vector<double>& r, const std::vector<double>& scale) {
    double sum = 0;
    for (size_t i = 0; i < r.size(); ++i) sum += (r[i] / scale[i]) * (r[i] / scale[i]);
    return sum;
}

bool isHeldAtBound(const std::vector<double>& q, const std::vector<double>& r, const std::vector<double>& lo,
                   const std::vector<double>& hi, const std::vector<double>& scale, double convergedMerit,
                   double stalledMerit) {
    if (calcMerit(r, scale) < stalledMerit) return false;
    for (size_t a = 0; a < q.size(); ++a)
        if ((q[a] >= hi[a] ? r[a] > 0 : q[a] <= lo[a] && r[a] < 0) &&
            (r[a] / scale[a]) * (r[a] / scale[a]) > convergedMerit)
            return true;
    return false;
}

}  // namespace kneewear

namespace kneewear {

double predictFramePosition(const std::vector<double>& recent, double tangent, double lastTangent) {
    if (recent.size() < 3) return tangent;
    const auto q = [&](int j) { return recent[j - 1]; };  // q(j) = q_{i-j}
    // The extrapolation of degree d to frame i - back from the d + 1 frames before it.
    const auto extrapolate = [&](int d, int back) {
        const double q1 = q(back + 1), q2 = d > 0 ? q(back + 2) : 0, q3 = d > 1 ? q(back + 3) : 0;
        return d == 0 ? q1 : d == 1 ? 2 * q1 - q2 : 3 * q1 - 3 * q2 + q3;
    };
    int degree = 1;
    double best = std::numeric_limits<double>::infinity();
    for (int d = 0; d <= std::min(2, static_cast<int>(recent.size()) - 2); ++d) {
        const double error = std::abs(q(1) - extrapolate(d, 1));
        if (error < best) {
            best = error;
            degree = d;
        }
    }
    return std::abs(q(1) - lastTangent) < best ? tangent : extrapolate(degree, 0);
}

}  // namespace kneewear
