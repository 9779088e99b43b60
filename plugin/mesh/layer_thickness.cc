#include "mesh/layer_thickness.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>

#include "common/input_error.h"
#include "mesh/triangle_bvh.h"

namespace kneewear {

namespace {
constexpr double kMaxThicknessOverHeight = 1.25;
}  // namespace
namespace {

void checkThickness(double h, const std::string& where) {
    if (!(h > 0) || !std::isfinite(h)) {
        std::ostringstream v;
        v << "layer thickness " << h << " m is not a positive finite length";
        throw InputError(where, v.str(), "Give a thickness > 0, e.g. 0.006 m for a 6 mm insert");
    }
}

}  // namespace

std::vector<double> makeUniformThickness(const SurfaceMesh& layer, double thickness) {
    checkThickness(thickness, layer.source);
    return std::vector<double>(layer.getNumElements(), thickness);
}

bool isClosedSurface(const SurfaceMesh& mesh) {
    std::map<std::pair<int, int>, int> uses;
    for (const auto& t : mesh.triangles)
        for (int k = 0; k < 3; ++k) ++uses[std::minmax(t[k], t[(k + 1) % 3])];
    return !uses.empty() && std::all_of(uses.begin(), uses.end(), [](const auto& u) { return u.second == 2; });
}

std::vector<double> calcThicknessToBacking(const SurfaceMesh& layer, const SurfaceMesh& backing,
                                           const BackingThicknessOptions& options,
                                           std::vector<std::string>* warnings) {
    if (options.fallbackThickness) checkThickness(*options.fallbackThickness, layer.source);
    const RayFacing facing = isClosedSurface(backing) ? RayFacing::Along : RayFacing::Any;
    const TriangleBvh bvh(backing);
    std::vector<double> h(layer.getNumElements());
    std::vector<int> missed;
    int numFallback = 0;
    int hint = -1;
    for (int e = 0; e < layer.getNumElements(); ++e) {
        RayHit hit;
        // tMin > 0 so the ray does not stop on the layer itself when the two
        // surfaces share a rim.
        if (bvh.findFirstHit(layer.centroids[e], -SimTK::Vec3(layer.normals[e]), 1e-12,
                             options.maxDistance, facing, hint, &hit)) {
            h[e] = hit.t;
            hint = hit.triangle;
        } else if (options.fallbackThickness) {
            h[e] = *options.fallbackThickness;
            ++numFallback;
        } else {
            missed.push_back(e);
        }
    }
    if (!missed.empty()) {
        // Rays that find the backing going outward instead: the layer is
        // wound inside out (its normals point into the insert), not misplaced.
        int outward = 0;
        for (int e : missed) {
            RayHit hit;
            outward += bvh.findFirstHit(layer.centroids[e], SimTK::Vec3(layer.normals[e]), 1e-12, options.maxDistance,
                                        RayFacing::Any, hint, &hit);
        }
        if (2 * outward > static_cast<int>(missed.size())) {
            std::ostringstream msg;
            msg << "normals point away from the femur: " << outward << " of the " << missed.size()
                << " elements whose inward rays miss the backing " << backing.source
                << " find it along their normals instead, so the articular surface is wound inside out";
            throw InputError(layer.source, msg.str(),
                             "Re-export the articular surface with its normals pointing out of the insert "
                             "(towards the femoral component), or reverse its triangles' winding");
        }
        std::ostringstream msg;
        msg << missed.size() << " of " << layer.getNumElements()
            << " elements' inward rays miss the backing surface " << backing.source
            << " within " << options.maxDistance * 1e3 << " mm; first misses (element: centroid mm):";
        for (size_t i = 0; i < std::min<size_t>(missed.size(), 5); ++i)
            msg << ' ' << missed[i] << ": (" << layer.centroids[missed[i]] * 1e3 << ')';
        throw InputError(layer.source, msg.str(),
                         "Check that the backing surface lies under the whole layer and that the "
                         "layer's normals point away from it (flip them otherwise), or set an "
                         "explicit fallback thickness (implant.fallback_thickness_mm)");
    }
    auto warn = [&](int count, const std::string& what) {
        if (count == 0 || !warnings) return;
        std::ostringstream msg;
        msg << layer.source << ": " << count << " of " << layer.getNumElements() << " elements " << what;
        warnings->push_back(msg.str());
    };
    std::ostringstream fallback;
    if (options.fallbackThickness) fallback << *options.fallbackThickness * 1e3;
    warn(numFallback, "missed the backing " + backing.source + " and took the fallback thickness " + fallback.str() +
                          " mm");
    int numRaised = 0;
    for (double& he : h)
        if (he < options.minThickness) he = options.minThickness, ++numRaised;
    std::ostringstream floor;
    floor << options.minThickness * 1e3;
    warn(numRaised, "were thinner than the minimum thickness " + floor.str() + " mm and were raised to it");
    int numLowered = 0;
    for (double& he : h)
        if (he > options.maxThickness) he = options.maxThickness, ++numLowered;
    std::ostringstream ceiling;
    ceiling << options.maxThickness * 1e3;
    warn(numLowered, "were thicker than the maximum thickness " + ceiling.str() + " mm and were lowered to it");
    std::vector<double> sorted = h;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    const double median = sorted[sorted.size() / 2];
    const auto numThin = std::count_if(h.begin(), h.end(), [&](double he) { return he < 0.1 * median; });
    std::ostringstream thin;
    thin << std::setprecision(3) << "are under a tenth of the median thickness " << median * 1e3
         << " mm (implausibly thin: check the backing surface)";
    if (numThin > 0.01 * h.size()) warn(static_cast<int>(numThin), thin.str());
    // A ray along a tilted normal (an eminence's flank) runs further than the
    // insert is tall, by 1/cos(tilt); past 1.25 times its height (a 37 deg
    // flank reaching the deepest point) the thickness is implausible.
    double top = -SimTK::Infinity, bottom = SimTK::Infinity;
    for (const SurfaceMesh* m : {&layer, &backing})
        for (const SimTK::Vec3& v : m->vertices) top = std::max(top, v[2]), bottom = std::min(bottom, v[2]);
    const double tallest = kMaxThicknessOverHeight * (top - bottom);
    const auto numTaller = std::count_if(h.begin(), h.end(), [&](double he) { return he > tallest; });
    std::ostringstream taller;
    taller << std::setprecision(3) << "are thicker (up to " << *std::max_element(h.begin(), h.end()) * 1e3
           << " mm) than 1.25 times the insert's height along z (" << (top - bottom) * 1e3
           << " mm): their rays run along tilted normals; set implant.max_thickness_mm, or check the insert frame";
    warn(static_cast<int>(numTaller), taller.str());
    return h;
}

}  // namespace kneewear
