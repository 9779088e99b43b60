#include "mesh/flexion_axis.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "common/input_error.h"

namespace kneewear {
namespace {

// Only the condyles' sagittal profile: |n_y| < 0.1 keeps triangles within
// about 6 deg of it, where a 22 mm frontal radius moves the surface 0.1 mm.
constexpr double kMaxNormalY = 0.1;

CondyleCircleFit fitSagittalCircle(const std::vector<SimTK::Vec3>& points) {
    // Algebraic start, x^2 + z^2 + D x + E z + F = 0 by linear least squares
    // (normal equations about the points' mean, so they stay well
    // conditioned), then Gauss-Newton on the geometric residuals d_i - r.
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
    CondyleCircleFit fit;
    fit.centre = SimTK::Vec3(mean[0] + u[0], mean[1], mean[2] + u[1]);
    fit.radius = u[2];
    double sum = 0;
    for (const SimTK::Vec3& p : points) {
        const double d = std::hypot(p[0] - fit.centre[0], p[2] - fit.centre[2]) - fit.radius;
        sum += d * d;
    }
    fit.rmsResidual = std::sqrt(sum / points.size());
    fit.numPoints = static_cast<int>(points.size());
    return fit;
}

}  // namespace

FlexionAxisFit fitFlexionAxis(const SurfaceMesh& femoral, double minFlexion, double maxFlexion) {
    std::vector<SimTK::Vec3> points;
    for (int e = 0; e < femoral.getNumElements(); ++e) {
        const SimTK::UnitVec3& n = femoral.normals[e];
        const double angle = std::atan2(-n[0], -n[2]);
        if (std::abs(n[1]) < kMaxNormalY && angle >= minFlexion && angle <= maxFlexion) points.push_back(femoral.centroids[e]);
    }
    std::sort(points.begin(), points.end(), [](const SimTK::Vec3& a, const SimTK::Vec3& b) { return a[1] < b[1]; });
    size_t split = 0;
    double widestGap = 0;
    for (size_t i = 1; i < points.size(); ++i)
        if (points[i][1] - points[i - 1][1] > widestGap) widestGap = points[i][1] - points[i - 1][1], split = i;
    std::ostringstream range;
    range << "flexion " << minFlexion * 180 / SimTK::Pi << " to " << maxFlexion * 180 / SimTK::Pi << " deg";
    if (split < 12 || points.size() - split < 12)
        throw InputError(femoral.source,
                         "fitting the flexion axis: " + std::to_string(points.size()) +
                             " triangles face the posterior condyles over " + range.str() + ", split " +
                             std::to_string(split) + " / " + std::to_string(points.size() - split) +
                             " between the condyles (at least 12 each needed)",
                         "Check the femoral placement (C: x anterior, z superior) and the flexion range, or give "
                         "implant.flexion_axis explicitly");
    FlexionAxisFit fit;
    fit.condyles[0] = fitSagittalCircle({points.begin(), points.begin() + split});
    fit.condyles[1] = fitSagittalCircle({points.begin() + split, points.end()});
    const SimTK::Vec3 d = fit.condyles[1].centre - fit.condyles[0].centre;
    fit.axis = {(fit.condyles[0].centre + fit.condyles[1].centre) / 2, SimTK::UnitVec3(d)};
    const double n0 = fit.condyles[0].numPoints, n1 = fit.condyles[1].numPoints;
    fit.rmsResidual = std::sqrt((n0 * SimTK::square(fit.condyles[0].rmsResidual) +
                                 n1 * SimTK::square(fit.condyles[1].rmsResidual)) / (n0 + n1));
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
