#include "mesh/implant_geometry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "mesh/layer_thickness.h"
#include "mesh/mesh_writer.h"

namespace kneewear {

TEST(ImplantGeometry, NamedParametersShowInTheMeshes) {
    const CruciateRetainingImplantSpec spec;
    const ImplantMeshes m = makeCruciateRetainingImplant(spec);
    EXPECT_GE(m.insertSurface.getNumElements(), 10000);  // issue 4: >= 10k articular triangles
    // Femoral lowest line: a circle of the sagittal radius about the flexion axis.
    for (int e = 0; e < m.femoral.getNumElements(); ++e) {
        const SimTK::Vec3& c = m.femoral.centroids[e];
        EXPECT_LE(std::hypot(c[0], c[2]), spec.femoralSagittalRadius + 1e-9);
        EXPECT_GT(SimTK::dot(SimTK::Vec3(m.femoral.normals[e]), SimTK::Vec3(c[0], 0, c[2])), 0);  // outward
    }
    // Thickness under the dwell points equals dwellThickness (the backing is z = 0).
    const std::vector<double> h = calcThicknessToBacking(m.insertSurface, m.insertBacking);
    double hMin = 1;
    for (double v : h) hMin = std::min(hMin, v);
    EXPECT_NEAR(hMin, spec.dwellThickness, 2e-5);
    for (const SimTK::UnitVec3& n : m.insertSurface.normals) EXPECT_GT(n[2], 0.8);
}

TEST(ImplantGeometry, CommittedMeshesMatchTheGenerator) {
    // meshes/default/ was written by `kneewear mesh implant`; it must be what
    // the generator makes now (binary STL: float32).
    const ImplantMeshes m = makeCruciateRetainingImplant({});
    for (const ImplantFile& f : getImplantFiles(m)) {
        const SurfaceMesh read = loadSurfaceMesh(std::string(KNEEWEAR_SOURCE_DIR "/meshes/default/") + f.name, {});
        ASSERT_EQ(read.getNumElements(), f.mesh.getNumElements()) << f.name;
        for (int e = 0; e < read.getNumElements(); e += 97)
            EXPECT_NEAR((read.centroids[e] - f.mesh.centroids[e]).norm(), 0, 1e-7) << f.name;
    }
}

}  // namespace kneewear

namespace kneewear {

TEST(ImplantGeometry, EveryVariantBuildsWithItsNamedFeature) {
    for (const std::string& name : getImplantVariantNames()) {
        const ImplantMeshes m = makeCruciateRetainingImplant(makeImplantVariant(name));
        const int n = m.insertSurface.getNumElements();
        if (name == "coarse") EXPECT_TRUE(n > 2500 && n < 3500) << n;
        else if (name == "fine") EXPECT_TRUE(n > 55000 && n < 65000) << n;
        else EXPECT_EQ(n, 13200) << name;
        for (const SimTK::UnitVec3& normal : m.femoral.normals) EXPECT_LT(normal[2], 0.5) << name;  // faces the insert
        // A height field facing up, every element above the backing.
        for (const SimTK::UnitVec3& normal : m.insertSurface.normals) EXPECT_GT(normal[2], 0.5) << name;
        EXPECT_NO_THROW(calcThicknessToBacking(m.insertSurface, m.insertBacking)) << name;
    }
    EXPECT_THROW(makeImplantVariant("banana"), std::invalid_argument);
}

TEST(ImplantGeometry, TheJCurveIsTangentContinuousWithItsThreeRadii) {
    // Arc centres: O1 = 0, O2 = (R1 - R2) d(20 deg), O3 = O2 + (R2 - R3) d(60 deg),
    // d(phi) = (-sin phi, 0, -cos phi). The condyles' lowest lines (the
    // profile centre, y = yc) lie on them; no step where the radii change.
    const CruciateRetainingImplantSpec s = makeImplantVariant("j-curve");
    const ImplantMeshes m = makeCruciateRetainingImplant(s);
    const auto d = [](double phi) { return SimTK::Vec3(-std::sin(phi), 0, -std::cos(phi)); };
    const double deg = SimTK::Pi / 180;
    const SimTK::Vec3 O2 = (0.038 - 0.030) * d(20 * deg), O3 = O2 + (0.030 - 0.020) * d(60 * deg);
    int checked = 0;
    for (int v = 0; v < static_cast<int>(m.femoral.vertices.size()); ++v) {
        const SimTK::Vec3& p = m.femoral.vertices[v];
        if (std::abs(std::abs(p[1]) - s.condyleSpacing / 2) > 1e-9) continue;  // the lowest line only
        // On the arc whose angular range holds its angle about that arc's centre.
        const SimTK::Vec3 p0(p[0], 0, p[2]);
        const auto onArc = [&](const SimTK::Vec3& O, double R, double from, double to) {
            const double phi = std::atan2(-(p0 - O)[0], -(p0 - O)[2]);
            return phi >= from - 1e-9 && phi <= to + 1e-9 && std::abs((p0 - O).norm() - R) < 1e-9;
        };
        EXPECT_TRUE(onArc(SimTK::Vec3(0), 0.038, -SimTK::Pi, 20 * deg) || onArc(O2, 0.030, 20 * deg, 60 * deg) ||
                    onArc(O3, 0.020, 60 * deg, SimTK::Pi))
            << p;
        ++checked;
    }
    EXPECT_GT(checked, 300);
}

TEST(ImplantGeometry, AsymmetricCondylesBothTouchTheirDishes) {
    // The +y condyle (34 mm) sits 4 mm higher than the -y one (38 mm): its
    // dish's lowest point is 4 mm higher too, so both rest at zero flexion.
    const CruciateRetainingImplantSpec s = makeImplantVariant("asymmetric");
    const ImplantMeshes m = makeCruciateRetainingImplant(s);
    double lowMinus = 1, lowPlus = 1, femurMinus = 0, femurPlus = 0;
    for (const SimTK::Vec3& p : m.insertSurface.vertices)
        if (std::abs(p[1]) > 0.005) (p[1] < 0 ? lowMinus : lowPlus) = std::min(p[1] < 0 ? lowMinus : lowPlus, p[2]);
    for (const SimTK::Vec3& p : m.femoral.vertices)
        (p[1] < 0 ? femurMinus : femurPlus) = std::min(p[1] < 0 ? femurMinus : femurPlus, p[2]);
    EXPECT_NEAR(lowMinus, s.dwellThickness, 1e-6);
    EXPECT_NEAR(lowPlus - lowMinus, 0.004, 1e-6);
    EXPECT_NEAR(femurPlus - femurMinus, 0.004, 1e-6);
}

TEST(ImplantGeometry, FlatOnFlatEminenceLeavesItsPlayOnEachSide) {
    // Each flank sits where the inner fillet's tangent has the flank's slope,
    // moved the play towards the centre: at zero ML every femoral point is
    // above the insert, and moving the femur 0.1 mm more than the play
    // towards a side puts its fillet into that flank.
    const CruciateRetainingImplantSpec s = makeImplantVariant("flat-on-flat");
    const ImplantMeshes m = makeCruciateRetainingImplant(s);
    const double H = s.calcFlexionAxisHeight();
    // Insert height at y on the central row (x = 0), from its vertices.
    std::vector<std::pair<double, double>> row;
    for (const SimTK::Vec3& p : m.insertSurface.vertices)
        if (std::abs(p[0]) < 1e-9) row.emplace_back(p[1], p[2]);
    std::sort(row.begin(), row.end());
    const auto heightAt = [&](double y) {
        const auto hi = std::lower_bound(row.begin(), row.end(), std::make_pair(y, -1.0));
        const auto lo = hi - 1;
        return lo->second + (hi->second - lo->second) * (y - lo->first) / (hi->first - lo->first);
    };
    const auto minClearance = [&](double shiftY) {
        double clearance = 1;
        for (const SimTK::Vec3& p : m.femoral.vertices)
            if (std::abs(p[0]) < 1e-3 && std::abs(p[1] + shiftY) < s.insertWidth / 2)
                clearance = std::min(clearance, H + p[2] - heightAt(p[1] + shiftY));
        return clearance;
    };
    EXPECT_GE(minClearance(0), -1e-6);
    for (const double side : {-1.0, 1.0}) EXPECT_LT(minClearance(side * (s.eminencePlay + 1e-4)), -2e-5) << side;
}

}  // namespace kneewear
