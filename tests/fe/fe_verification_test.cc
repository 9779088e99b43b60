// The FE layer's side of kneewear verify fe (fe_verification.h), on two
// spheres pressing a flat layer split into two regions:
//  - the load-matched layer carries the load asked for, the regions' forces
//    and areas sum to the total's, each map's nodal pressures times nodal
//    areas give the forces, and the symmetric pair loads its regions alike
//    with the centres of pressure under the spheres;
//  - the largest stresses lie inside the layer, von Mises' at least sqrt(3)
//    times the largest shear;
//  - a rigid surface out of reach is refused, naming the gap, and so is a
//    contact that outgrows its candidates.
#include "fe/fe_verification.h"

#include <gtest/gtest.h>

#include <cmath>

#include "fe_test_meshes.h"

namespace kneewear {
namespace {

const double kH = 4e-3, kR = 0.01, kW = 0.04;

struct Fixture {
    SurfaceMesh top = transformSurfaceMesh(testing::makeFlatSurface(kW, kW, 32, 32), SimTK::Transform(SimTK::Vec3(-kW / 2, -kW / 2, 0)));
    ContactRegions regions = ContactRegions::splitByPlane(top, SimTK::Vec3(0), SimTK::UnitVec3(0, 1, 0), "medial", "lateral");
    std::vector<double> depths = std::vector<double>(top.vertices.size(), kH);
};

// Two spheres 20 mm apart along y, their lowest points `gap` above the surface.
SurfaceMesh makeSpheres(double gap) {
    SurfaceMesh one = makeIcosphereMesh(kR, 5);
    std::vector<SimTK::Vec3> v;
    std::vector<std::array<int, 3>> t;
    for (const double y : {-0.01, 0.01}) {
        const int base = static_cast<int>(v.size());
        for (const SimTK::Vec3& p : one.vertices) v.push_back(p + SimTK::Vec3(0, y, kR + gap));
        for (const auto& tri : one.triangles) t.push_back({tri[0] + base, tri[1] + base, tri[2] + base});
    }
    return buildSurfaceMesh(v, t, "two spheres");
}

TEST(FeVerification, TheLoadMatchedLayerCarriesTheLoadAndItsMapsSumToIt) {
    const Fixture f;
    FeVerificationOptions options;
    options.layers = 3;
    const double load = 200;
    const FeLayerVerification v = verifyFeLayer(f.top, f.regions, f.depths, makeSpheres(-5e-6), load, options);
    const RegionLoad& total = v.loadMatched.loads[2];
    EXPECT_NEAR(total.force, load, 1e-9 * load);
    EXPECT_NEAR(v.loadMatched.loads[0].force + v.loadMatched.loads[1].force, total.force, 1e-9 * load);
    EXPECT_NEAR(v.loadMatched.loads[0].contactArea + v.loadMatched.loads[1].contactArea, total.contactArea, 1e-15);
    EXPECT_NEAR(v.loadMatched.loads[0].force, v.loadMatched.loads[1].force, 0.01 * load);
    EXPECT_NEAR(total.meanPressure, total.force / total.contactArea, 1e-9 * total.meanPressure);
    EXPECT_GT(v.samePose.loads[2].force, 0);
    EXPECT_GT(v.approach, 0);
    for (int k : {0, 1}) {
        EXPECT_NEAR(v.loadMatched.loads[k].centreOfPressure[0], 0, 1e-4);
        EXPECT_NEAR(v.loadMatched.loads[k].centreOfPressure[1], k == 0 ? -0.01 : 0.01, 1e-4);
    }
    // The element map (means of nodal pressures) integrates to the load: exact
    // on a flat layer, where each node's area is a third of its triangles'.
    double force = 0;
    for (int e = 0; e < f.top.getNumElements(); ++e) force += v.loadMatched.elementPressure[e] * f.top.areas[e];
    EXPECT_NEAR(force, load, 1e-9 * load);
    for (const SubsurfaceStress& s : v.subsurface) {
        EXPECT_GT(s.vonMises, 0);
        EXPECT_GT(s.vonMisesDepth, 0);
        EXPECT_LT(s.vonMisesDepth, kH);
        EXPECT_GE(s.vonMises, std::sqrt(3.0) * s.maxShear * (1 - 1e-12));  // sqrt(3) tau <= sigma_vm <= 2 tau at any point
    }
    EXPECT_EQ(v.wedgeVonMises.size(), v.mesh.wedges.size());
}

TEST(FeVerification, ARigidSurfaceOutOfReachIsRefusedWithItsGap) {
    const Fixture f;
    FeVerificationOptions options;
    options.layers = 1;
    try {
        verifyFeLayer(f.top, f.regions, f.depths, makeSpheres(2e-3), 100, options);
        FAIL() << "no contact was accepted";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("the closest is 2.0"), std::string::npos) << e.what();
    }
    options.candidateMargin = 1e-6;  // candidates only where the spheres already touch
    try {
        verifyFeLayer(f.top, f.regions, f.depths, makeSpheres(-5e-6), 200, options);
        FAIL() << "a contact beyond its candidates was accepted";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("outgrew the candidate margin"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace kneewear
