#include "mesh/placement.h"

#include <stdexcept>

namespace kneewear {

SimTK::Vec3 MeshPlacement::calcPointInC(const SimTK::Vec3& p_M) const {
    return X_CM * (p_M * getMetresPer(unit));
}

SimTK::Rotation calcRotationFromAxisNames(const std::array<std::string, 3>& axes) {
    SimTK::Mat33 rows(0);  // row i: C's axis i in M
    for (int i = 0; i < 3; ++i) {
        const std::string& a = axes[i];
        const bool negative = !a.empty() && a[0] == '-';
        const std::string letter = negative || (!a.empty() && a[0] == '+') ? a.substr(1) : a;
        if (letter != "x" && letter != "y" && letter != "z")
            throw std::invalid_argument("calcRotationFromAxisNames: axis '" + a +
                                        "'; expected one of x, y, z, -x, -y, -z");
        rows(i, letter[0] - 'x') = negative ? -1 : 1;
    }
    if (std::abs(SimTK::det(rows) - 1) > 1e-12)
        throw std::invalid_argument("calcRotationFromAxisNames: [" + axes[0] + ", " + axes[1] + ", " + axes[2] +
                                    "] is not a right-handed frame of three different axes (the third must be "
                                    "the first crossed with the second)");
    return SimTK::Rotation(rows, true);
}

SurfaceMesh loadPlacedSurfaceMesh(const std::string& path, const MeshPlacement& placement, MeshBuildLog* log) {
    SurfaceMesh mesh = loadSurfaceMesh(path, {placement.unit, {}}, log);
    // The identity keeps the file's numbers bit for bit.
    const bool identity = placement.X_CM.p() == SimTK::Vec3(0) && placement.X_CM.R() == SimTK::Rotation();
    return identity ? mesh : transformSurfaceMesh(mesh, placement.X_CM);
}

}  // namespace kneewear
