#include "measure/scan_registration.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "common/message_text.h"
#include "measure/point_index.h"

namespace kneewear {
namespace {

double calcMedian(std::vector<double> v) {
    if (v.empty()) return 0;
    const size_t mid = v.size() / 2;
    std::nth_element(v.begin(), v.begin() + mid, v.end());
    return v[mid];
}

// The reference as the registration queries it.
struct Reference {
    const SurfaceMesh& mesh;
    PointIndex centroids;
    double maxInPlane;  // m: a point farther from its nearest centroid across the surface is over no element
};

// Each point's nearest element and residual r at the alignment X.
struct Residuals {
    std::vector<int> element;     // -1: over no element, or another surface
    std::vector<double> r;        // m
    std::vector<SimTK::Vec3> x;   // the aligned points (m)
};

Residuals calcResiduals(const Reference& ref, const SimTK::Transform& X, const std::vector<SimTK::Vec3>& points,
                        const RegistrationOptions& options) {
    Residuals out;
    out.element.resize(points.size(), -1);
    out.r.resize(points.size(), 0);
    out.x.resize(points.size());
    for (size_t i = 0; i < points.size(); ++i) {
        const SimTK::Vec3 x = out.x[i] = X * points[i];
        const auto [e, distanceSquared] = ref.centroids.findNearest(x);
        const double r = ~ref.mesh.normals[e] * (x - ref.mesh.centroids[e]);
        if (std::abs(r) > options.maxNormalDistance || distanceSquared - r * r > ref.maxInPlane * ref.maxInPlane) continue;
        out.element[i] = e;
        out.r[i] = r;
    }
    return out;
}

// Per element, 1 in a scar (an element under a deep point) or its margin.
std::vector<char> findScarZone(const Reference& ref, const Residuals& res, double threshold, double growRadius) {
    std::vector<char> deep(ref.mesh.getNumElements(), 0), zone(ref.mesh.getNumElements(), 0);
    for (size_t i = 0; i < res.r.size(); ++i)
        if (res.element[i] >= 0 && res.r[i] < threshold) deep[res.element[i]] = 1;
    for (int e = 0; e < ref.mesh.getNumElements(); ++e)
        if (deep[e])
            for (int near : ref.centroids.findWithin(ref.mesh.centroids[e], growRadius)) zone[near] = 1;
    return zone;
}

// One ICP iteration's outcome.
struct Step {
    SimTK::Transform dX;   // applied after the current alignment
    double rms = 0, conditionNumber = 0;
    int used = 0, deep = 0, otherSurface = 0;
};

Step solveStep(const Reference& ref, const Residuals& res, const RegistrationOptions& options) {
    Step step;
    std::vector<double> valid;
    for (size_t i = 0; i < res.r.size(); ++i)
        if (res.element[i] >= 0) valid.push_back(res.r[i]);
        else ++step.otherSurface;
    const double median = calcMedian(valid);
    std::vector<double> spread;
    for (double r : valid) spread.push_back(std::abs(r - median));
    const double robustSd = 1.4826 * calcMedian(spread);
    const double threshold = median - std::max(options.depthThreshold, 3 * robustSd);
    const std::vector<char> zone = findScarZone(ref, res, threshold, options.growRadius);
    // Clipped symmetrically about the median, so the scatter does not bias
    // the fit (a trim of a fixed fraction takes more of the skewed deep side).
    const double clip = std::max(options.clipSds * robustSd, 1e-7);
    std::vector<size_t> used;
    for (size_t i = 0; i < res.r.size(); ++i) {
        const int e = res.element[i];
        if (e < 0) continue;
        if (zone[e]) ++step.deep;
        else if ((options.unwornMask.empty() || options.unwornMask[e]) && std::abs(res.r[i] - median) <= clip)
            used.push_back(i);
    }
    step.used = static_cast<int>(used.size());
    if (used.size() < 100) return step;
    SimTK::Vec3 o(0);
    for (size_t i : used) o += res.x[i] / static_cast<double>(used.size());
    double radiusSquared = 0;
    for (size_t i : used) radiusSquared += (res.x[i] - o).normSqr() / used.size();
    const double L = std::sqrt(radiusSquared);
    Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> b = Eigen::Matrix<double, 6, 1>::Zero();
    for (size_t i : used) {
        const SimTK::Vec3& n = ref.mesh.normals[res.element[i]];
        const SimTK::Vec3 m = SimTK::cross(res.x[i] - o, n) / L;  // rotation scaled to metres
        Eigen::Matrix<double, 6, 1> J;
        J << m[0], m[1], m[2], n[0], n[1], n[2];
        A += J * J.transpose();
        b -= J * res.r[i];
        step.rms += res.r[i] * res.r[i] / used.size();
    }
    step.rms = std::sqrt(step.rms);
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eig(A);
    step.conditionNumber = eig.eigenvalues()(5) / std::max(eig.eigenvalues()(0), 1e-300);
    // A whisper of damping: directions the surface does not fix (a plate's
    // slide) stay where they are instead of taking the solver's noise.
    const Eigen::Matrix<double, 6, 1> xi =
        (A + 1e-12 * A.trace() * Eigen::Matrix<double, 6, 6>::Identity()).ldlt().solve(b);
    const SimTK::Vec3 w(xi(0) / L, xi(1) / L, xi(2) / L), t(xi(3), xi(4), xi(5));
    const SimTK::Rotation R = w.norm() > 0 ? SimTK::Rotation(w.norm(), SimTK::UnitVec3(w)) : SimTK::Rotation();
    step.dX = SimTK::Transform(R, o + t - R * o);
    return step;
}

// ICP from X0 for at most `iterations`; the result's stats are the last step's.
ScanRegistration iterate(const Reference& ref, const std::vector<SimTK::Vec3>& points, SimTK::Transform X,
                         int iterations, const RegistrationOptions& options) {
    ScanRegistration out;
    out.numPoints = static_cast<int>(points.size());
    Step step;
    for (out.iterations = 0; out.iterations < iterations;) {
        step = solveStep(ref, calcResiduals(ref, X, points, options), options);
        ++out.iterations;
        if (step.used < 100) break;
        X = step.dX * X;
        const double moved = (step.dX.p()).norm() + step.dX.R().convertRotationToAngleAxis()[0] * 0.02;
        if (moved < 1e-10) break;
    }
    out.X_RS = X;
    out.rmsUnworn = step.rms;
    out.conditionNumber = step.conditionNumber;
    out.numUsed = step.used;
    out.numDeep = step.deep;
    out.numOtherSurface = step.otherSurface;
    return out;
}

// Principal axes (columns, by decreasing variance, right-handed) and centroid.
std::pair<SimTK::Mat33, SimTK::Vec3> calcPrincipalAxes(const std::vector<SimTK::Vec3>& p,
                                                        const std::vector<double>& weight) {
    SimTK::Vec3 c(0);
    double total = 0;
    for (size_t i = 0; i < p.size(); ++i) c += weight[i] * p[i], total += weight[i];
    c /= total;
    Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
    for (size_t i = 0; i < p.size(); ++i) {
        const Eigen::Vector3d d(p[i][0] - c[0], p[i][1] - c[1], p[i][2] - c[2]);
        C += weight[i] * d * d.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(C);
    SimTK::Mat33 axes;
    for (int k = 0; k < 3; ++k)
        for (int r = 0; r < 3; ++r) axes(r, k) = eig.eigenvectors()(r, 2 - k);
    if (SimTK::det(axes) < 0) axes.col(2) *= -1;
    return {axes, c};
}

// Coarse alignments to start from: the scan as given, its centroid on the
// reference's, and its principal axes on the reference's (four ways round).
std::vector<std::pair<std::string, SimTK::Transform>> makeStarts(const SurfaceMesh& reference,
                                                                 const std::vector<SimTK::Vec3>& points) {
    const auto [axesR, cR] = calcPrincipalAxes(reference.centroids, reference.areas);
    const auto [axesS, cS] = calcPrincipalAxes(points, std::vector<double>(points.size(), 1.0));
    std::vector<std::pair<std::string, SimTK::Transform>> starts = {
        {"as given", SimTK::Transform()}, {"centroids matched", SimTK::Transform(cR - cS)}};
    const double signs[4][3] = {{1, 1, 1}, {-1, -1, 1}, {-1, 1, -1}, {1, -1, -1}};
    for (const auto& s : signs) {
        const SimTK::Mat33 flip(s[0], 0, 0, 0, s[1], 0, 0, 0, s[2]);
        const SimTK::Rotation R(axesR * flip * ~axesS, true);
        std::ostringstream name;
        name << "principal axes (" << s[0] << ", " << s[1] << ", " << s[2] << ")";
        starts.push_back({name.str(), SimTK::Transform(R, cR - R * cS)});
    }
    return starts;
}

}  // namespace

ScanRegistration registerScan(const SurfaceMesh& reference, const std::vector<SimTK::Vec3>& scanInS,
                              const RegistrationOptions& options) {
    std::vector<SimTK::Vec3> points;
    const size_t stride = std::max<size_t>(1, (scanInS.size() + options.maxPoints - 1) / options.maxPoints);
    for (size_t i = 0; i < scanInS.size(); i += stride) points.push_back(scanInS[i]);
    std::vector<double> areas = reference.areas;
    const double typicalArea = calcMedian(areas);
    const Reference ref{reference, PointIndex(reference.centroids), 2 * std::sqrt(2 * typicalArea)};
    // Each start a few iterations in. The earliest whose RMS is within 25 % of
    // the least goes on: a symmetric insert fits as well turned half round,
    // and the scan as given is then the likelier.
    std::vector<ScanRegistration> trials;
    double least = SimTK::Infinity;
    for (const auto& [name, X0] : makeStarts(reference, points)) {
        trials.push_back(iterate(ref, points, X0, 8, options));
        trials.back().start = name;
        if (trials.back().numUsed >= 100) least = std::min(least, trials.back().rmsUnworn);
    }
    if (!std::isfinite(least))
        throw std::invalid_argument("registerScan: under 100 scan points lie over the reference surface from any "
                                    "start (as given, centroids matched, principal axes): is it a scan of this insert, "
                                    "in the reference's unit?");
    const auto fits = [&](const ScanRegistration& t) { return t.numUsed >= 100 && t.rmsUnworn <= 1.25 * least; };
    const ScanRegistration& best = *std::find_if(trials.begin(), trials.end(), fits);
    ScanRegistration out = iterate(ref, points, best.X_RS, options.maxIterations, options);
    out.start = best.start;
    out.iterations += best.iterations;
    for (const ScanRegistration& t : trials)
        if (fits(t) && (t.X_RS.p() - best.X_RS.p()).norm() + 0.05 * t.X_RS.R().convertRotationToAngleAxis()[0] > 1e-3 &&
            (~t.X_RS * best.X_RS).R().convertRotationToAngleAxis()[0] > 0.1) {
            out.warnings.push_back("the scan fits nearly as well from another start (" + t.start + ", " +
                                   formatForMessage(t.rmsUnworn * 1e3) + " mm RMS after 8 iterations, turned " +
                                   formatForMessage((~t.X_RS * best.X_RS).R().convertRotationToAngleAxis()[0] * 180 /
                                                    SimTK::Pi) +
                                   " deg from the one taken, " + best.start +
                                   "): a symmetric insert; check the damage map's orientation");
            break;
        }
    if (out.rmsUnworn > 2e-5)
        out.warnings.push_back("the scan departs from the reference by " + formatForMessage(out.rmsUnworn * 1e3) +
                               " mm RMS on the unworn regions (expected under 0.02 mm): another design, a deformed "
                               "insert, or a poor scan");
    if (out.conditionNumber > 1e6)
        out.warnings.push_back("the unworn regions barely fix the alignment (condition number " +
                               formatForMessage(out.conditionNumber) +
                               "): the scan may slide along the surface; give a larger unworn region");
    if (out.numUsed < 0.2 * out.numPoints)
        out.warnings.push_back("only " + std::to_string(out.numUsed) + " of " + std::to_string(out.numPoints) +
                               " scan points aligned it (the rest: scars, their margin, other surfaces)");
    return out;
}

}  // namespace kneewear
