#include "calibration/wear_calibration.h"

#include <Eigen/Dense>
#include <cstdio>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "damage/damage_analysis.h"
#include "damage/wear_law.h"
#include "driver/rig.h"

namespace kneewear {

CalibrationTest calcCalibrationTest(Rig& rig, int frames, CrossShearConvention convention, bool areaLaw,
                                    double cycles, double measuredVolume) {
    const CycleLoading loading =
        calcCycleLoading(rig.getContact(), rig.simulateCycle(rig.findStaticPose(), frames), rig.getCycleDuration());
    CalibrationTest t;
    t.cycles = cycles;
    t.measuredVolume = measuredVolume;
    t.area = rig.getContact().getLayerSurface().areas;
    for (const CrossShear& cs : calcCrossShears(loading, convention)) t.crossShear.push_back(cs.ratio);
    t.integral = areaLaw ? loading.slidingDistance : loading.archardIntegral;
    t.slidingDistance = loading.slidingDistance;
    return t;
}

double calcPredictedVolume(const CalibrationTest& t, const LawCurve& curve) {
    double v = 0;
    for (size_t e = 0; e < t.area.size(); ++e) v += t.area[e] * curve.calcValue(t.crossShear[e]) * t.integral[e];
    return t.cycles * v;
}

namespace {

// The curve of constants theta (SI) of `form`.
// The tests fix the constants only if the Jacobian of the predicted
// volumes has full column rank: its columns scaled to unit length, the
// smallest singular value against the largest. A rank-deficient fit (tests
// of one cross-shear for a curve in CS, identical tests) names the
// constants that move together along the null direction.
void checkIdentifiable(const Eigen::MatrixXd& J, const std::vector<std::string>& names) {
    Eigen::VectorXd norms = J.colwise().norm();
    std::string flat;
    for (int j = 0; j < J.cols(); ++j)
        if (!(norms[j] > 0)) flat += (flat.empty() ? "" : ", ") + names[j];
    if (!flat.empty())
        throw std::invalid_argument("the tests' volumes do not depend on " + flat + ", so the tests cannot fix it");
    const Eigen::MatrixXd scaled = J * norms.cwiseInverse().asDiagonal();
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(scaled, Eigen::ComputeFullV);
    const Eigen::VectorXd sigma = svd.singularValues();
    const double ratio = sigma[sigma.size() - 1] / sigma[0];
    if (ratio > 1e-8) return;
    const Eigen::VectorXd null = svd.matrixV().col(J.cols() - 1);
    std::string together;
    for (int j = 0; j < J.cols(); ++j)
        if (std::abs(null[j]) > 0.1) together += (together.empty() ? "" : " and ") + names[j];
    char condition[32];
    std::snprintf(condition, sizeof condition, "%.3g", ratio);
    throw std::invalid_argument("the tests cannot separate " + together +
                                " (their volumes change alike along them: singular-value ratio " + condition +
                                "); the fit is unidentifiable");
}

LawCurve makeCurve(LawCurve::Form form, const Eigen::VectorXd& theta, const std::vector<double>& nodes) {
    LawCurve c;
    c.form = form;
    switch (form) {
    case LawCurve::Form::Linear: c.a = theta[0], c.b = theta[1]; break;
    case LawCurve::Form::Power: c.a = theta[0], c.b = theta[1]; break;
    case LawCurve::Form::Saturating: c.a = theta[0], c.c = theta[1], c.s = theta[2]; break;
    case LawCurve::Form::Table:
        c.x = nodes;
        c.y.assign(theta.data(), theta.data() + theta.size());
        break;
    }
    return c;
}

}  // namespace

CalibrationFit fitWearCurve(LawCurve::Form form, const std::vector<CalibrationTest>& tests,
                            const std::vector<double>& nodes) {
    // Constants in units of a mean factor kbar (sum V / sum N A I), so the
    // solver sees numbers of order one.
    double measured = 0, exposure = 0;
    for (const CalibrationTest& t : tests) {
        measured += t.measuredVolume;
        for (size_t e = 0; e < t.area.size(); ++e) exposure += t.cycles * t.area[e] * t.integral[e];
    }
    if (!(exposure > 0)) throw std::invalid_argument("fitWearCurve(): the tests slide no distance under load");
    const double kbar = measured / exposure;
    std::vector<std::string> names;
    Eigen::VectorXd scale, x;  // theta = scale .* x
    switch (form) {
    case LawCurve::Form::Linear:
        names = {"at_zero", "slope"}, scale = Eigen::Vector2d(kbar, kbar), x = Eigen::Vector2d(1, 0);
        break;
    case LawCurve::Form::Power:
        names = {"coefficient", "exponent"}, scale = Eigen::Vector2d(kbar, 1), x = Eigen::Vector2d(1, 0.5);
        break;
    case LawCurve::Form::Saturating:
        names = {"at_zero", "saturated", "cross_shear_scale"};
        scale = Eigen::Vector3d(kbar, kbar, 1), x = Eigen::Vector3d(0.5, 1.5, 0.1);
        break;
    case LawCurve::Form::Table:
        if (nodes.size() < 2) throw std::invalid_argument("fitWearCurve(table): give >= 2 cross-shear nodes");
        for (double n : nodes) names.push_back("at cross_shear " + std::to_string(n));
        scale = Eigen::VectorXd::Constant(nodes.size(), kbar), x = Eigen::VectorXd::Ones(nodes.size());
        break;
    }
    const int m = static_cast<int>(tests.size()), p = static_cast<int>(x.size());
    if (m < p)
        throw std::invalid_argument("fitWearCurve(): " + std::to_string(m) + " tests cannot fix " + std::to_string(p) +
                                    " constants; give at least as many tests of different cross-shear");
    Eigen::VectorXd vMeasured(m);
    for (int t = 0; t < m; ++t) vMeasured[t] = tests[t].measuredVolume / (kbar * exposure);
    auto residual = [&](const Eigen::VectorXd& xi) {
        const LawCurve c = makeCurve(form, scale.cwiseProduct(xi), nodes);
        Eigen::VectorXd r(m);
        for (int t = 0; t < m; ++t) r[t] = calcPredictedVolume(tests[t], c) / (kbar * exposure) - vMeasured[t];
        return r;
    };
    auto jacobian = [&](const Eigen::VectorXd& xi) {
        Eigen::MatrixXd J(m, p);
        for (int j = 0; j < p; ++j) {
            const double h = 1e-6 * std::max(1.0, std::abs(xi[j]));
            Eigen::VectorXd up = xi, down = xi;
            up[j] += h, down[j] -= h;
            J.col(j) = (residual(up) - residual(down)) / (2 * h);
        }
        return J;
    };
    // Levenberg-Marquardt: (J^T J + lambda diag(J^T J)) dx = -J^T r.
    double lambda = 1e-3;
    Eigen::VectorXd r = residual(x);
    CalibrationFit fit;
    for (fit.iterations = 1; fit.iterations <= 200; ++fit.iterations) {
        const Eigen::MatrixXd J = jacobian(x), A = J.transpose() * J;
        const Eigen::VectorXd g = J.transpose() * r;
        Eigen::MatrixXd damped = A;
        damped.diagonal() += lambda * A.diagonal().cwiseMax(1e-12);
        const Eigen::VectorXd dx = damped.ldlt().solve(-g);
        Eigen::VectorXd trial = x + dx;
        bool valid = true;
        try {
            makeCurve(form, scale.cwiseProduct(trial), nodes).validate("fit", 0, 0.5);
        } catch (const std::invalid_argument&) {
            valid = false;  // a step into curves that are not rates
        }
        const Eigen::VectorXd rt = valid ? residual(trial) : r;
        if (valid && rt.squaredNorm() <= r.squaredNorm()) {
            const bool converged = dx.norm() <= 1e-12 * (1 + x.norm()) || r.squaredNorm() - rt.squaredNorm() <= 1e-24;
            x = trial, r = rt, lambda = std::max(lambda / 10, 1e-12);
            if (converged) break;
        } else {
            lambda *= 10;
            if (lambda > 1e12) break;  // no descent left: at the minimum to round-off
        }
    }
    if (fit.iterations > 200) throw std::runtime_error("fitWearCurve(): no convergence in 200 iterations");
    const Eigen::VectorXd theta = scale.cwiseProduct(x);
    fit.curve = makeCurve(form, theta, nodes);
    fit.names = names;
    fit.values.assign(theta.data(), theta.data() + p);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    fit.residualStandardDeviation = m > p ? std::sqrt(r.squaredNorm() / (m - p)) * kbar * exposure : nan;
    const Eigen::MatrixXd J = jacobian(x);
    checkIdentifiable(J, names);
    const Eigen::MatrixXd covariance = (J.transpose() * J).inverse();  // in x, per unit s^2
    for (int j = 0; j < p; ++j)
        fit.standardErrors.push_back(m > p ? std::sqrt(covariance(j, j)) * scale[j] *
                                                 fit.residualStandardDeviation / (kbar * exposure)
                                           : nan);
    for (const CalibrationTest& t : tests) fit.predictedVolume.push_back(calcPredictedVolume(t, fit.curve));
    for (int j = 0; j < p; ++j)
        if (m > p && !std::isfinite(fit.standardErrors[j]))
            throw std::invalid_argument("fitWearCurve(): the standard error of " + names[j] +
                                        " is not finite: the tests cannot fix it");
    return fit;
}

}  // namespace kneewear
