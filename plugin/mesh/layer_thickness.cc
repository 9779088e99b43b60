#include "mesh/layer_thickness.h"

#include <cmath>
#include <sstream>

#include "common/input_error.h"
#include "mesh/triangle_bvh.h"

namespace kneewear {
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

std::vector<double> calcThicknessToBacking(const SurfaceMesh& layer, const SurfaceMesh& backing,
                                           const BackingThicknessOptions& options) {
    if (options.fallbackThickness) checkThickness(*options.fallbackThickness, layer.source);
    const TriangleBvh bvh(backing);
    std::vector<double> h(layer.getNumElements());
    std::vector<int> missed;
    int hint = -1;
    for (int e = 0; e < layer.getNumElements(); ++e) {
        RayHit hit;
        // tMin > 0 so the ray does not stop on the layer itself when the two
        // surfaces share a rim.
        if (bvh.findFirstHit(layer.centroids[e], -SimTK::Vec3(layer.normals[e]), 1e-12,
                             options.maxDistance, RayFacing::Any, hint, &hit)) {
            h[e] = hit.t;
            hint = hit.triangle;
        } else if (options.fallbackThickness) {
            h[e] = *options.fallbackThickness;
        } else {
            missed.push_back(e);
        }
    }
    if (!missed.empty()) {
        std::ostringstream msg;
        msg << missed.size() << " of " << layer.getNumElements()
            << " elements' inward rays miss the backing surface " << backing.source
            << " within " << options.maxDistance * 1e3 << " mm; first misses (element: centroid mm):";
        for (size_t i = 0; i < std::min<size_t>(missed.size(), 5); ++i)
            msg << ' ' << missed[i] << ": (" << layer.centroids[missed[i]] * 1e3 << ')';
        throw InputError(layer.source, msg.str(),
                         "Check that the backing surface lies under the whole layer and that the "
                         "layer's normals point away from it (flip them otherwise), or set an "
                         "explicit fallback thickness");
    }
    return h;
}

}  // namespace kneewear
