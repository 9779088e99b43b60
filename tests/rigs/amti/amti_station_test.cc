// AMTI station acceptance (issue 4) on a coarse version of the default
// implant (same geometry, fewer triangles) and the default waveforms.
#include "amti/amti_station.h"
#include "amti/amti_study.h"

#include <gtest/gtest.h>

#include <cmath>

#include "damage/damage_analysis.h"
#include "driver/damage_driver.h"
#include "io/waveforms.h"
#include "mesh/implant_geometry.h"
#include "mesh/layer_thickness.h"
#include "machine/stiffness_check.h"
#include "units/units.h"

namespace kneewear {
namespace {

// The default implant, or a coarser one (fewer triangles, same geometry),
// driven by `waveforms` (a file in rigs/amti).
AmtiStationSpec makeCoarseSpec(int insertCellsMl = 50, const std::string& waveforms = "default_waveforms.csv") {
    CruciateRetainingImplantSpec implant;
    implant.insertCellsMl = insertCellsMl;
    implant.insertCellsAp = insertCellsMl * 2 / 3;
    const ImplantMeshes m = makeCruciateRetainingImplant(implant);
    AmtiStationSpec spec;
    spec.femoralInF = m.femoral;
    spec.insertInI = m.insertSurface;
    spec.thickness = calcThicknessToBacking(m.insertSurface, m.insertBacking);
    spec.X_GF0 = SimTK::Transform(SimTK::Vec3(0, 0, implant.calcFlexionAxisHeight()));
    spec.regions = ContactRegions::splitByPlane(m.insertSurface, SimTK::Vec3(0), SimTK::UnitVec3(0, 1, 0), "medial",
                                                "lateral");
    const Waveforms w(readWaveformTable(KNEEWEAR_SOURCE_DIR "/rigs/amti/" + waveforms), {"time_s", 1.0},
                      getAmtiInputs());
    spec.flexion = w.get("flexion");
    spec.setDisplacementControl(w.get("ap"), w.get("ie"), w.get("axial"));
    return spec;
}

DriverSettings makeSettings(EvolutionRule::Method method, double cycles = 1e6) {
    DriverSettings s;
    s.laws.wearFactor = wearFactorSiFromMm3PerNm(2.59e-7);
    s.evolution.method = method;
    s.evolution.interval = 2.5e5;
    s.evolution.threshold = 0.01;
    s.totalCycles = cycles;
    s.framesPerCycle = 16;
    s.detectionThreshold = 1e-5;
    return s;
}

// The contact's vertical force at frame s carries the applied axial load to 1 %.
void expectContactCarriesTheAxialLoad(const AmtiStation& station, const SimTK::State& s) {
    const double load = station.calcAppliedLoad(s, AmtiAxis::Si);
    EXPECT_NEAR(-station.getContact().getContactReport(s).total.forceOnLayerInG[2] / load, 1, 0.01)
        << "t = " << s.getTime();
}

}  // namespace

// The solver's exact stiffness (contact part analytic, kinematics and springs
// by differences without ray casts) against central differences of the
// residuals, at frames through the cycle, unworn and worn (a quarter of each
// element's deflection at the static pose, committed as wear).
TEST(AmtiStation, StiffnessOnTheUnknownAxesMatchesCentralDifferences) {
    AmtiStation station(makeCoarseSpec(100));  // the default mesh: ~60 elements in contact
    testing::expectStiffnessMatchesDifferencesThroughTheCycle(station, [&](const SimTK::State& s) {
        return station.calcAppliedLoad(s, AmtiAxis::Si);
    });
}

TEST(AmtiStation, QuasiStaticContactCarriesTheAxialLoadAtEveryFrame) {
    AmtiStation station(makeCoarseSpec());
    const std::vector<SimTK::State> frames = station.simulateCycle(station.findStaticPose(), 25);
    const AmtiStationSpec& spec = station.getSpec();
    for (const SimTK::State& s : frames) {
        expectContactCarriesTheAxialLoad(station, s);
        const ContactReport& r = station.getContact().getContactReport(s);
        // The measurement joint reports the prescribed axes, up to the small
        // free varus-valgus tilt that enters the relative rotation.
        const KneeKinematics k = station.calcKinematics(s);
        EXPECT_NEAR(k.flexion, spec.flexion.calcValue(s.getTime()), 5e-3);
        EXPECT_NEAR(k.internalExternal, spec.axes[int(AmtiAxis::Ie)].waveform->calcValue(s.getTime()), 5e-3);
        EXPECT_LT(std::abs(k.varusValgus), 0.05);
        EXPECT_GT(r.regions[0].numInContact, 0);  // both condyles carry load
        EXPECT_GT(r.regions[1].numInContact, 0);
    }
}

// In-vivo-like kinematics (IE -8..+10 deg, AP +2..-8 mm) at 12 frames a
// cycle: each frame starts far from its equilibrium (the femur rocked onto
// one condyle, residuals of 5-10 force scales), where the Newton step can
// raise the energy V. Such a step is damped towards its residual before any
// evaluation (each of its halvings would fail); every frame in equilibrium.
// The cycle's contact evaluations a frame (the perf label's bound: twice
// this build's; 67 without that rule).
namespace {

double simulateFarApartCycle(bool check) {
    AmtiStation station(makeCoarseSpec(50, "invivo_like_waveforms.csv"));
    const SimTK::State start = station.findStaticPose();
    const long before = station.getContact().getNumEvaluations();
    const int n = 12;
    const std::vector<SimTK::State> frames = station.simulateCycle(start, n);
    for (const SimTK::State& s : frames)
        if (check) expectContactCarriesTheAxialLoad(station, s);
    return double(station.getContact().getNumEvaluations() - before) / n;
}

}  // namespace

TEST(AmtiStation, FramesFarApartConvergeWithoutUphillTrials) { simulateFarApartCycle(true); }

TEST(AmtiBudget, FramesFarApart) {
    constexpr double kPerFrame = 24.6;  // this build's evaluations a frame
    EXPECT_LT(simulateFarApartCycle(false), 2 * kPerFrame);
}

TEST(AmtiStation, DynamicCycleMeanContactForceEqualsTheMeanLoad) {
    // Forward dynamics (carriage masses, dampers on the free axes): the
    // contact's vertical force averaged over the cycle equals the applied one.
    AmtiStationSpec spec = makeCoarseSpec();
    spec.dynamic = true;
    spec.integratorAccuracy = 1e-4;
    spec.axes[int(AmtiAxis::Ml)].damping = 2000;
    spec.axes[int(AmtiAxis::Si)].damping = 2000;
    spec.axes[int(AmtiAxis::Vv)].damping = 50;
    AmtiStation station(spec);
    const std::vector<SimTK::State> frames = station.simulateCycle(station.findStaticPose(), 20);
    double contact = 0, load = 0;
    for (const SimTK::State& s : frames) {
        contact += -station.getContact().getContactReport(s).total.forceOnLayerInG[2];
        load += station.calcAppliedLoad(s, AmtiAxis::Si);
    }
    EXPECT_NEAR(contact / load, 1, 0.01);
}

TEST(AmtiStation, WearVolumeEqualsAnIndependentArchardSum) {
    // k N sum_frames sum_elements |F_e| |v_e| dt, from the per-element outputs.
    AmtiStation station(makeCoarseSpec());
    const DriverSettings settings = makeSettings(EvolutionRule::Method::None);
    double archard = 0;
    const DriverResult result = DamageDriver(station, settings).run(false, [&](const StepRecord&, const SimulationView& v) {
        const double dt = station.getCycleDuration() / v.reports.size();
        for (const ContactReport& r : v.reports)
            for (const ElementContact& c : r.proximity)
                archard += c.forceOnLayerInG.norm() * c.slipVelocityInB.norm() * dt;
    });
    const double expected = settings.laws.wearFactor * settings.totalCycles * archard;
    EXPECT_GT(expected, 1e-9);  // mm^3 of wear, not nothing
    EXPECT_NEAR(result.steps.back().measures.back().wearVolume / expected, 1, 1e-9);
}

TEST(AmtiStation, EvolutionWearFactorCreepAndMaterialTrends) {
    // On the default mesh: on the coarse one only ~20 elements carry the
    // 167.6 N swing load, and the worn static pose is then too kinked to solve.
    auto run = [](const DriverSettings& s, FoundationMaterial material = FoundationMaterial::nonlinearUhmwpe()) {
        AmtiStationSpec spec = makeCoarseSpec(CruciateRetainingImplantSpec{}.insertCellsMl);
        spec.material = material;
        AmtiStation station(spec);
        return DamageDriver(station, s).run().steps.back().measures.back();
    };
    const DamageMeasures none = run(makeSettings(EvolutionRule::Method::None));
    const DamageMeasures fixed = run(makeSettings(EvolutionRule::Method::Fixed));
    const DamageMeasures variable = run(makeSettings(EvolutionRule::Method::Variable));
    // Wear volume barely depends on the evolution method (motion-controlled, flat insert).
    EXPECT_NEAR(fixed.wearVolume / none.wearVolume, 1, 0.02);
    EXPECT_NEAR(variable.wearVolume / none.wearVolume, 1, 0.02);
    // Without evolution depth is over- and area under-predicted.
    EXPECT_LT(fixed.damageDepth, none.damageDepth);
    EXPECT_LT(variable.damageDepth, none.damageDepth);
    EXPECT_GT(fixed.damageArea, none.damageArea);
    EXPECT_GT(variable.damageArea, none.damageArea);
    // Halving k halves the wear volume, but changes damage depth and area
    // far less (docs/method.md 7): here by less than half as much as the volume.
    DriverSettings half = makeSettings(EvolutionRule::Method::Fixed);
    half.laws.wearFactor /= 2;
    const DamageMeasures halved = run(half);
    EXPECT_NEAR(halved.wearVolume / fixed.wearVolume, 0.5, 0.01);
    EXPECT_GT(halved.damageDepth / fixed.damageDepth, 0.75);
    EXPECT_GT(halved.damageArea / fixed.damageArea, 0.75);
    // Without creep the damage depth drops.
    DriverSettings noCreep = makeSettings(EvolutionRule::Method::Fixed);
    noCreep.laws.creepEnabled = false;
    EXPECT_LT(run(noCreep).damageDepth, 0.8 * fixed.damageDepth);
    // The linear material runs too (and is stiffer: smaller contact, deeper wear).
    const DamageMeasures linear = run(makeSettings(EvolutionRule::Method::Fixed), FoundationMaterial::linearUhmwpe());
    EXPECT_GT(linear.wearVolume, 0);
    EXPECT_NEAR(linear.wearVolume / fixed.wearVolume, 1, 0.1);
}

TEST(AmtiStation, SurfacesThatDoNotTouchAreAClearError) {
    AmtiStationSpec spec = makeCoarseSpec();
    spec.X_GF0 = SimTK::Transform(SimTK::Vec3(0, 0, 0.045 + 0.01));  // 10 mm gap
    AmtiStation station(spec);
    try {
        station.findStaticPose();
        FAIL();
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("femoral_pose"), std::string::npos) << e.what();
    }
}

}  // namespace kneewear
