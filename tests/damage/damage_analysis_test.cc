#include "damage/damage_analysis.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/test_helpers.h"
#include "cylinder/cylinder_on_plate.h"
#include "mesh/mesh_generators.h"

namespace kneewear {

using testing::makeCycleLoading;

TEST(DamageAnalysis, CandidateFollowsE4AndE5) {
    const std::vector<double> h = {0.006, 0.008};
    DamageLaws laws;
    laws.wearFactor = 2.59e-16;  // m^3/(N m)
    const CycleLoading loading = makeCycleLoading({1e5, 2e5}, {4e6, 0});
    const DamageState start(2);
    const DamageState s = calcDamageCandidate(start, loading, 1e6, laws, h);
    EXPECT_EQ(s.cycles, 1e6);
    EXPECT_DOUBLE_EQ(s.wearDepth[0], 2.59e-16 * 1e6 * 1e5);  // N k W
    EXPECT_DOUBLE_EQ(s.wearDepth[1], 2.59e-16 * 1e6 * 2e5);
    EXPECT_DOUBLE_EQ(s.pressureCycleSum[0], 4e6 * 1e6);
    EXPECT_DOUBLE_EQ(s.creepDepth[0], calcCreepStrain(laws.creep, 1e6, 4e6) * 0.006);
    EXPECT_EQ(s.creepDepth[1], 0);  // never loaded
    EXPECT_EQ(start.cycles, 0);     // the current state is untouched
    laws.creepEnabled = false;
    EXPECT_EQ(calcDamageCandidate(start, loading, 1e6, laws, h).creepDepth[0], 0);
}

TEST(DamageAnalysis, IncrementsCompose) {
    // Wear is incremental: two half steps equal one whole step (same rate).
    const std::vector<double> h = {0.006};
    DamageLaws laws;
    laws.wearFactor = 1e-16;
    const CycleLoading loading = makeCycleLoading({3e5}, {5e6});
    const DamageState whole = calcDamageCandidate(DamageState(1), loading, 2e6, laws, h);
    const DamageState half = calcDamageCandidate(DamageState(1), loading, 1e6, laws, h);
    const DamageState twice = calcDamageCandidate(half, loading, 1e6, laws, h);
    EXPECT_NEAR(twice.wearDepth[0], whole.wearDepth[0], 1e-20);
    EXPECT_NEAR(twice.creepDepth[0], whole.creepDepth[0], 1e-18);  // creep is a total, not a sum
}

TEST(DamageAnalysis, CreepRecoversWhenMeanPressureFalls) {
    // After 1e5 cycles at 6 MPa, 1e5 cycles at 1 MPa lower pbar to 3.5 MPa:
    // the creep total falls (recovery) although time grew.
    const std::vector<double> h = {0.006};
    DamageLaws laws;
    const DamageState loaded = calcDamageCandidate(DamageState(1), makeCycleLoading({0}, {6e6}), 1e5, laws, h);
    const DamageState relaxed = calcDamageCandidate(loaded, makeCycleLoading({0}, {1e6}), 1e5, laws, h);
    EXPECT_LT(relaxed.creepDepth[0], loaded.creepDepth[0]);
    EXPECT_DOUBLE_EQ(relaxed.creepDepth[0], calcCreepStrain(laws.creep, 2e5, 3.5e6) * 0.006);
}

TEST(DamageAnalysis, MeasuresPerRegion) {
    const SurfaceMesh layer = makeRectangleMesh(0.02, 0.01, 2, 1);  // 4 triangles of 50 mm^2
    const ContactRegions regions =
        ContactRegions::splitByPlane(layer, SimTK::Vec3(0), SimTK::UnitVec3(1, 0, 0), "medial", "lateral");
    DamageState s(4);
    s.wearDepth = {1e-5, 2e-5, 0, 4e-5};
    s.creepDepth = {1e-5, 0, 5e-6, 0};
    const std::vector<DamageMeasures> m = calcDamageMeasures(s, layer, regions, 1.5e-5);
    ASSERT_EQ(m.size(), 3u);
    const double A = 5e-5;
    double wearTotal = 0;
    for (int e = 0; e < 4; ++e) wearTotal += s.wearDepth[e] * A;
    EXPECT_DOUBLE_EQ(m[2].wearVolume, wearTotal);
    EXPECT_DOUBLE_EQ(m[0].wearVolume + m[1].wearVolume, m[2].wearVolume);
    EXPECT_DOUBLE_EQ(m[2].damageVolume, wearTotal + 1.5e-5 * A);
    EXPECT_EQ(m[2].wearDepth, 4e-5);
    EXPECT_DOUBLE_EQ(m[2].wearArea, 2 * A);    // elements 1 and 3 exceed 15 um
    EXPECT_DOUBLE_EQ(m[2].damageArea, 3 * A);  // element 0 too (20 um damage)
}

TEST(DamageAnalysis, CylinderArchardSumIsLoadTimesSlidingDistance) {
    // Inverse analysis on the cylinder rig: sum_e A_e W_e = F S per cycle,
    // because every frame carries F and every contact point slides at omega R.
    CylinderOnPlateRig rig;
    const auto frames = rig.simulateCycle(rig.findStaticPose(), 4);
    const CycleLoading loading = calcCycleLoading(rig.getContact(), frames, rig.getCycleDuration());
    const SurfaceMesh& plate = rig.getContact().getLayerSurface();
    double sum = 0, meanForce = 0;
    for (int e = 0; e < plate.getNumElements(); ++e) {
        sum += plate.areas[e] * loading.archardIntegral[e];
        meanForce += plate.areas[e] * loading.meanPressure[e];
    }
    const CylinderOnPlateSpec& spec = rig.getSpec();
    EXPECT_NEAR(sum / (spec.load * spec.calcSlidingDistancePerCycle()), 1, 2e-6);
    EXPECT_NEAR(meanForce / spec.load, 1, 1e-9);
}

}  // namespace kneewear
