#include "mesh/flexion_axis.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "common/input_error.h"

namespace kneewear {
namespace {

// Only the condyles' sagittal profile: |n_y| < 0.1 keeps triangles within
// about 6 deg of it, where a 22 mm frontal radius moves the surface 0.1 mm.
constexpr double kMaxNormalY = 0.1;

// Least-squares circle of `points` in the sagittal (x, z) plane: centre
// (x, z) and radius, from the algebraic fit refined by Gauss-Newton on the
// geometric residuals d_i - r.
SimTK::Vec3 fitCircleXz(const std::vector<SimTK::Vec3>& points) {
    // Normal equations about the points' mean, so they stay well conditioned.
    SimTK::Vec3 mean(0);
    for (const SimTK::Vec3& p : points) mean += p / static_cast<double>(points.size());
    SimTK::Mat33 AtA(0);
    SimTK::Vec3 Atb(0);
    for (const SimTK::Vec3& p : points) {
        const double x = p[0] - mean[0], z = p[2] - mean[2];
        const SimTK::Vec3 row(x, z, 1);
        AtA += row * ~row;
        Atb += row * -(x * x + z * z);
    }
    const SimTK::Vec3 c = AtA.invert() * Atb;
    SimTK::Vec3 u(-c[0] / 2, -c[1] / 2, std::sqrt(std::max(0.0, c[0] * c[0] / 4 + c[1] * c[1] / 4 - c[2])));
    for (int iteration = 0; iteration < 20; ++iteration) {
        SimTK::Mat33 JtJ(0);
        SimTK::Vec3 Jtr(0);
        for (const SimTK::Vec3& p : points) {
            const double dx = p[0] - mean[0] - u[0], dz = p[2] - mean[2] - u[1], d = std::hypot(dx, dz);
            const SimTK::Vec3 J(-dx / d, -dz / d, -1);
            JtJ += J * ~J;
            Jtr += J * (d - u[2]);
        }
        const SimTK::Vec3 step = -(JtJ.invert() * Jtr);
        u += step;
        if (step.norm() < 1e-12) break;
    }
    return {mean[0] + u[0], mean[2] + u[1], u[2]};
}

double calcResidual(const SimTK::Vec3& circle, const SimTK::Vec3& p) {
    return std::hypot(p[0] - circle[0], p[2] - circle[1]) - circle[2];
}

double calcMedian(std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
}

// The circle of one condyle's points that rejects outliers: least trimmed
// squares over the best kTrimmed of them (concentration steps), then every
// point within max(3 sigma, kMinBand) of it, refitted.
constexpr double kTrimmed = 0.75, kMinBand = 2e-5;

CondyleCircleFit fitSagittalCircle(const std::vector<SimTK::Vec3>& points) {
    const size_t keep = std::max<size_t>(3, static_cast<size_t>(kTrimmed * points.size()));
    std::vector<size_t> order(points.size());
    std::vector<double> residual(points.size());
    SimTK::Vec3 circle = fitCircleXz(points);
    std::vector<SimTK::Vec3> subset;
    for (int step = 0; step < 50; ++step) {
        for (size_t i = 0; i < points.size(); ++i) residual[i] = std::abs(calcResidual(circle, points[i])), order[i] = i;
        std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return residual[a] < residual[b]; });
        std::vector<SimTK::Vec3> next;
        for (size_t k = 0; k < keep; ++k) next.push_back(points[order[k]]);
        const SimTK::Vec3 refit = fitCircleXz(next);
        const bool stable = (refit - circle).norm() < 1e-12;
        circle = refit;
        subset = std::move(next);
        if (stable) break;
    }
    std::vector<double> subsetResiduals;
    for (const SimTK::Vec3& p : subset) subsetResiduals.push_back(std::abs(calcResidual(circle, p)));
    const double band = std::max(3 * 1.4826 * calcMedian(subsetResiduals), kMinBand);
    std::vector<SimTK::Vec3> kept;
    for (const SimTK::Vec3& p : points)
        if (std::abs(calcResidual(circle, p)) <= band) kept.push_back(p);
    circle = fitCircleXz(kept);
    CondyleCircleFit fit;
    double meanY = 0, sum = 0;
    for (const SimTK::Vec3& p : kept) meanY += p[1] / static_cast<double>(kept.size());
    fit.centre = SimTK::Vec3(circle[0], meanY, circle[1]);
    fit.radius = circle[2];
    for (const SimTK::Vec3& p : kept) sum += SimTK::square(calcResidual(circle, p));
    fit.rmsResidual = std::sqrt(sum / kept.size());
    fit.numPoints = static_cast<int>(kept.size());
    fit.numRejected = static_cast<int>(points.size() - kept.size());
    return fit;
}

// Two clusters in y (2-means from the extremes): each condyle's faces, the
// -y one first; faces between them join the nearer.
std::array<std::vector<SimTK::Vec3>, 2> separateCondyles(const std::vector<SimTK::Vec3>& points) {
    double lo = points.front()[1], hi = points.front()[1];
    for (const SimTK::Vec3& p : points) lo = std::min(lo, p[1]), hi = std::max(hi, p[1]);
    std::array<double, 2> centre = {lo, hi};
    std::array<std::vector<SimTK::Vec3>, 2> condyles;
    for (int iteration = 0; iteration < 100; ++iteration) {
        std::array<std::vector<SimTK::Vec3>, 2> next;
        for (const SimTK::Vec3& p : points)
            next[std::abs(p[1] - centre[1]) < std::abs(p[1] - centre[0])].push_back(p);
        std::array<double, 2> moved = centre;
        for (int k = 0; k < 2; ++k)
            if (!next[k].empty()) {
                moved[k] = 0;
                for (const SimTK::Vec3& p : next[k]) moved[k] += p[1] / static_cast<double>(next[k].size());
            }
        condyles = std::move(next);
        if (moved == centre) break;
        centre = moved;
    }
    return condyles;
}

std::string formatMm(double metres) {
    std::ostringstream s;
    s << std::setprecision(3) << metres * 1e3;
    return s.str();
}

std::string formatDeg(double radians) {
    std::ostringstream s;
    s << std::setprecision(3) << radians * 180 / SimTK::Pi;
    return s.str();
}

std::vector<std::string> findFitWarnings(const FlexionAxisFit& fit, const std::string& mesh, const std::string& range) {
    std::vector<std::string> warnings;
    const char* names[2] = {"-y", "+y"};
    for (int k = 0; k < 2; ++k) {
        const CondyleCircleFit& c = fit.condyles[k];
        const int total = c.numPoints + c.numRejected;
        const std::string which = mesh + ": flexion axis fit: the " + names[k] + " condyle's sagittal profile over " + range;
        if (c.rmsResidual > kMaxCondyleResidual)
            warnings.push_back(which + " is not one circle: its " + std::to_string(c.numPoints) + " faces sit " +
                               formatMm(c.rmsResidual) + " mm RMS off the " + formatMm(c.radius) +
                               " mm circle (more than " + formatMm(kMaxCondyleResidual) +
                               "); narrow min_flexion_deg / max_flexion_deg to one arc, or give the axis");
        if (c.numRejected > kMaxRejectedFraction * total)
            warnings.push_back(which + " is contaminated or not one circle: " + std::to_string(c.numRejected) + " of " +
                               std::to_string(total) + " faces were rejected as off the " + formatMm(c.radius) +
                               " mm circle (notch, groove or box faces, or a second arc); check the fitted axis");
    }
    if (fit.tilt > kMaxAxisTilt)
        warnings.push_back(mesh + ": flexion axis fit over " + range + ": the axis tilts " + formatDeg(fit.tilt) +
                           " deg from the component's y (" + formatDeg(fit.frontalTilt) + " deg frontal, " +
                           formatDeg(fit.transverseTilt) +
                           " deg transverse): check the femoral frame, or give the axis if the design means it");
    return warnings;
}

}  // namespace

FlexionAxisFit fitFlexionAxis(const SurfaceMesh& femoral, double minFlexion, double maxFlexion) {
    std::vector<SimTK::Vec3> points;
    for (int e = 0; e < femoral.getNumElements(); ++e) {
        const SimTK::UnitVec3& n = femoral.normals[e];
        const double angle = std::atan2(-n[0], -n[2]);
        if (std::abs(n[1]) < kMaxNormalY && angle >= minFlexion && angle <= maxFlexion) points.push_back(femoral.centroids[e]);
    }
    std::ostringstream range;
    range << "flexion " << minFlexion * 180 / SimTK::Pi << " to " << maxFlexion * 180 / SimTK::Pi << " deg";
    const std::array<std::vector<SimTK::Vec3>, 2> condyles =
        points.empty() ? std::array<std::vector<SimTK::Vec3>, 2>{} : separateCondyles(points);
    if (condyles[0].size() < 12 || condyles[1].size() < 12)
        throw InputError(femoral.source,
                         "fitting the flexion axis: " + std::to_string(points.size()) +
                             " triangles face the posterior condyles over " + range.str() + ", split " +
                             std::to_string(condyles[0].size()) + " / " + std::to_string(condyles[1].size()) +
                             " between the condyles (at least 12 each needed)",
                         "Check the femoral placement (C: x anterior, z superior) and the flexion range, or give "
                         "implant.flexion_axis explicitly");
    FlexionAxisFit fit;
    fit.condyles[0] = fitSagittalCircle(condyles[0]);
    fit.condyles[1] = fitSagittalCircle(condyles[1]);
    const SimTK::Vec3 d = fit.condyles[1].centre - fit.condyles[0].centre;
    fit.axis = {(fit.condyles[0].centre + fit.condyles[1].centre) / 2, SimTK::UnitVec3(d)};
    const SimTK::UnitVec3& u = fit.axis.direction;
    fit.tilt = std::acos(std::min(1.0, std::abs(u[1])));
    fit.frontalTilt = std::atan2(u[2], u[1]);
    fit.transverseTilt = std::atan2(-u[0], u[1]);
    const double n0 = fit.condyles[0].numPoints, n1 = fit.condyles[1].numPoints;
    fit.rmsResidual = std::sqrt((n0 * SimTK::square(fit.condyles[0].rmsResidual) +
                                 n1 * SimTK::square(fit.condyles[1].rmsResidual)) / (n0 + n1));
    fit.warnings = findFitWarnings(fit, femoral.source, range.str());
    return fit;
}

SimTK::Transform calcX_CF(const FlexionAxis& axis) {
    SimTK::Vec3 y = axis.direction;
    if (y[1] < 0) y = -y;
    if (std::abs(y[0]) > std::sqrt(0.5)) {
        std::ostringstream v;
        v << "calcX_CF: flexion axis direction " << axis.direction << " is within 45 deg of the component's x "
          << "(anterior); expected an axis near y (medial-lateral)";
        throw std::invalid_argument(v.str());
    }
    const SimTK::UnitVec3 yF(y);
    const SimTK::UnitVec3 xF(SimTK::Vec3(1, 0, 0) - yF[0] * SimTK::Vec3(yF));
    const SimTK::Rotation R_CF(SimTK::Mat33(xF[0], yF[0], SimTK::cross(xF, yF)[0],  //
                                            xF[1], yF[1], SimTK::cross(xF, yF)[1],  //
                                            xF[2], yF[2], SimTK::cross(xF, yF)[2]),
                               true);
    return SimTK::Transform(R_CF, axis.point);
}

}  // namespace kneewear
