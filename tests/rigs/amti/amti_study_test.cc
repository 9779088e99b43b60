// The AMTI [station]: each tibial axis's control, mass, damping and spring,
// and the axial force line's medial offset; the ISO station's default
// offset. Issue 12: "[station] on the AMTI rig is 'no station parameters yet'".
#include "amti/amti_study.h"

#include <gtest/gtest.h>

#include "common/test_helpers.h"
#include "driver/damage_driver.h"
#include "iso14243/iso14243_study.h"
#include "registry.h"

namespace kneewear {
namespace {

using testing::expectInputError;

const std::string kSource = KNEEWEAR_SOURCE_DIR;

Study makeDefaultStudy(const nlohmann::json& station) {
    Study s = readStudy(kSource + "/rigs/amti/default.toml");
    s.station = station;
    return s;
}

// Centre of pressure's y in the insert frame (m): sum y_i F_z,i / sum F_z,i.
double calcCentreOfPressureY(double medialOffset) {
    AmtiStationSpec spec = makeAmtiStationSpec(makeDefaultStudy({{"axial_force_medial_offset_mm", medialOffset * 1e3}}));
    EXPECT_NEAR(spec.axialForceMedialOffset, medialOffset, 1e-15);
    AmtiStation station(std::move(spec));
    const SimTK::State s = station.findStaticPose();
    const ElasticFoundationContact& contact = station.getContact();
    const SimTK::Transform X_GI = contact.getLayerBody().getBodyTransform(s);
    double moment = 0, force = 0;
    for (const ElementContact& c : contact.getContactReport(s).proximity) {
        const SimTK::Vec3 p_I = ~X_GI * c.contactPointInG, f_I = ~X_GI.R() * -c.forceOnLayerInG;
        moment += p_I[1] * f_I[2];
        force += f_I[2];
    }
    return moment / force;
}

TEST(AmtiStudy, TheAxialForceLineOffsetMovesTheCentreOfPressureMedially) {
    // VV is free: the contact's moment about it balances the offset load's,
    // so the centre of pressure moves by the offset towards medial (-y on a
    // left knee), to the small moment of the contact's ML forces.
    const double shift = calcCentreOfPressureY(0.005) - calcCentreOfPressureY(0);
    EXPECT_NEAR(shift, -0.005, 3e-4);
}

TEST(AmtiStudy, StationSettingsAreReadInTheMachinesUnits) {
    const AmtiStationSpec spec = makeAmtiStationSpec(makeDefaultStudy(
        {{"ml", {{"mass_kg", 3.5}, {"stiffness_N_per_mm", 2.0}, {"free_zone_mm", 1.5}, {"damping_N_s_per_m", 40}}},
         {"vv", {{"stiffness_N_m_per_deg", 0.5}}},
         {"insert_mass_kg", 0.8}}));
    const AmtiAxisSpec& ml = spec.axes[static_cast<int>(AmtiAxis::Ml)];
    EXPECT_EQ(ml.control, AxisControl::Free);
    EXPECT_EQ(ml.mass, 3.5);
    EXPECT_NEAR(ml.spring.stiffness, 2000, 1e-12);  // N/m
    EXPECT_NEAR(ml.spring.freeZone, 0.0015, 1e-15);
    EXPECT_EQ(ml.damping, 40);
    EXPECT_NEAR(spec.axes[static_cast<int>(AmtiAxis::Vv)].spring.stiffness, 0.5 * 180 / SimTK::Pi, 1e-12);  // N m/rad
    EXPECT_EQ(spec.insertMass, 0.8);
    // Displacement control by default: ap and ie follow the waveforms, si is loaded.
    EXPECT_EQ(spec.axes[static_cast<int>(AmtiAxis::Ap)].control, AxisControl::Motion);
    EXPECT_EQ(spec.axes[static_cast<int>(AmtiAxis::Si)].control, AxisControl::Load);
}

TEST(AmtiStudy, AnAxisUnderAnotherControlReadsItsOwnWaveform) {
    // AP in force control reads ap_force, not the study's ap column...
    expectInputError([] { makeAmtiStationSpec(makeDefaultStudy({{"ap", {{"control", "load"}}}})); },
                     {"unknown field 'waveforms.columns.ap'", "It reads: time, flexion, ap_force, axial, ie"});
    // ...and the default file has no ap_force_N column.
    Study study = makeDefaultStudy({{"ap", {{"control", "load"}}}});
    study.columns.erase("ap");
    expectInputError([&] { makeAmtiStationSpec(study); }, {"default_waveforms.csv", "has no column 'ap_force_N'"});
    expectInputError([] { makeAmtiStationSpec(makeDefaultStudy({{"ap", {{"spring", 1}}}})); },
                     {"default.toml", "station.ap.spring"});
    expectInputError(
        [] {
            makeAmtiStationSpec(
                makeDefaultStudy({{"si", {{"control", "free"}}}, {"axial_force_medial_offset_mm", 3.0}}));
        },
        {"station.axial_force_medial_offset_mm", "si.control = \"load\""});
}

// The signs are anatomical: one waveform file on a left and on a right knee
// of a mirror-symmetric implant gives mirrored motion, so the medial condyle
// wears alike on both (to the triangulation, which is not mirror-symmetric).
TEST(AmtiStudy, ALeftAndARightKneeWearAlikeCondyleByCondyle) {
    auto wear = [](const std::string& side) {
        Study s = makeDefaultStudy(nullptr);
        s.side = side;
        AmtiStation station(makeAmtiStationSpec(s));
        DriverSettings settings;
        settings.laws.wearFactor = s.laws.wearFactor;
        settings.evolution.method = EvolutionRule::Method::None;
        settings.totalCycles = 1e6;
        settings.framesPerCycle = 50;
        const std::vector<DamageMeasures> m = DamageDriver(station, settings).run().steps.back().measures;
        const std::vector<std::string>& names = station.getContact().getParameters().regions.names;
        const bool medialFirst = names[0] == "medial";
        return std::pair<double, double>{m[medialFirst ? 0 : 1].wearVolume, m[medialFirst ? 1 : 0].wearVolume};
    };
    const auto [leftMedial, leftLateral] = wear("left");
    const auto [rightMedial, rightLateral] = wear("right");
    // Measured: 5e-5 apart; the condyles themselves differ by 1.6 %, so a
    // lost sign (the right knee's medial wearing as the left's lateral) fails.
    EXPECT_NEAR(rightMedial / leftMedial, 1, 1e-3);
    EXPECT_NEAR(rightLateral / leftLateral, 1, 1e-3);
    EXPECT_GT(std::abs(leftMedial / leftLateral - 1), 0.01);
}

// Issue 16: the constant-k law through the law interface (k(CS) = k) is
// today's AMTI run bit for bit, over variable steps that feed its own wear
// back into the contact.
TEST(AmtiStudy, AConstantCrossShearFactorIsTheConstantFactorRunBitForBit) {
    auto run = [](const DamageLaws& laws) {
        Study s = makeDefaultStudy(nullptr);
        AmtiStation station(makeAmtiStationSpec(s));
        DriverSettings settings;
        settings.laws = laws;
        settings.evolution = {EvolutionRule::Method::Variable, 0, 0.05};
        settings.totalCycles = 2e6;
        settings.framesPerCycle = 25;
        return DamageDriver(station, settings).run();
    };
    DamageLaws constant;
    constant.wearFactor = wearFactorSiFromMm3PerNm(2.59e-7);
    LawCurve k;
    k.a = constant.wearFactor;
    DamageLaws crossShear = constant;
    crossShear.wearLaw = std::make_shared<CrossShearArchardWear>(k, std::nullopt, CrossShearConvention::DistanceSplit);
    const DriverResult a = run(constant), b = run(crossShear);
    ASSERT_EQ(a.steps.size(), b.steps.size());
    EXPECT_GE(a.steps.size(), 2u);
    EXPECT_EQ(a.finalState.wearDepth, b.finalState.wearDepth);
    EXPECT_EQ(a.finalState.creepDepth, b.finalState.creepDepth);
}

// Issue 16: with a wear factor rising with cross-shear, the IE rotation is
// what makes the AMTI insert wear faster than its sliding alone would: as the
// IE amplitude goes to zero each condyle's work-weighted cross-shear falls,
// and so does the wear of a k(CS) law, both monotonically, and faster than a
// constant k's (the sagittal motion alone still slides).
TEST(AmtiStudy, LessInternalExternalRotationMeansLessCrossShearAndLessCrossShearWear) {
    const double k0 = wearFactorSiFromMm3PerNm(2.59e-7), k1 = 10 * k0;  // k = k0 + k1 CS
    LawCurve rising;
    rising.a = k0, rising.b = k1;
    DamageLaws crossShearLaw;
    crossShearLaw.wearLaw =
        std::make_shared<CrossShearArchardWear>(rising, std::nullopt, CrossShearConvention::WorkWeightedTensor);
    struct Outcome {
        std::vector<double> crossShear;  // per condyle, work-weighted mean
        double constantWear = 0, crossShearWear = 0;
    };
    auto run = [&](double amplitude) {
        Study s = makeDefaultStudy(nullptr);
        s.columns.at("ie").scale = amplitude;
        AmtiStation station(makeAmtiStationSpec(s));
        DriverSettings settings;
        settings.laws.wearFactor = k0;
        settings.laws.creepEnabled = false;
        settings.evolution.method = EvolutionRule::Method::None;
        settings.totalCycles = 1e6;
        settings.framesPerCycle = 50;
        Outcome out;
        const ContactRegions& regions = station.getContact().getParameters().regions;
        const int n = station.getContact().getNumElements();
        auto onStep = [&](const StepRecord&, const SimulationView& view) {
            const std::vector<CrossShear> cs = calcCrossShears(view.loading, CrossShearConvention::WorkWeightedTensor);
            std::vector<double> work(regions.names.size(), 0.0), weighted(regions.names.size(), 0.0);
            for (int e = 0; e < n; ++e) {
                work[regions.labels[e]] += view.loading.archardIntegral[e];
                weighted[regions.labels[e]] += view.loading.archardIntegral[e] * cs[e].ratio;
            }
            for (size_t r = 0; r < work.size(); ++r) out.crossShear.push_back(weighted[r] / work[r]);
            const std::vector<double> h(n, 6e-3);
            for (const auto& [laws, wear] : {std::pair{&settings.laws, &out.constantWear},
                                            std::pair{&crossShearLaw, &out.crossShearWear}}) {
                const DamageState d = calcDamageCandidate(DamageState(n), view.loading, 1e6, *laws, h);
                for (int e = 0; e < n; ++e) *wear += d.wearDepth[e] * station.getContact().getLayerSurface().areas[e];
            }
        };
        DamageDriver(station, settings).run(false, onStep);
        return out;
    };
    std::vector<Outcome> outcomes;
    for (double amplitude : {1.0, 0.5, 0.25, 0.0}) outcomes.push_back(run(amplitude));
    for (size_t i = 1; i < outcomes.size(); ++i) {
        const Outcome &wider = outcomes[i - 1], &narrower = outcomes[i];
        for (size_t r = 0; r < narrower.crossShear.size(); ++r)
            EXPECT_LT(narrower.crossShear[r], wider.crossShear[r]) << "condyle " << r << ", step " << i;
        EXPECT_LT(narrower.crossShearWear, wider.crossShearWear) << "step " << i;
        // The k(CS) law's share above k0 falls too: its wear falls faster than sliding's.
        EXPECT_LT(narrower.crossShearWear / narrower.constantWear, wider.crossShearWear / wider.constantWear);
    }
    // Measured: CS 0.0016 / 0.0048 (condyles) at the default IE, 4e-6 without
    // IE; the k(CS) law's surcharge over k0 falls from 3.2 % to 0.
    EXPECT_GT(outcomes.front().crossShearWear / outcomes.front().constantWear, 1.01);
    EXPECT_LT(outcomes.back().crossShearWear / outcomes.back().constantWear, 1.001);
}

// The right knee on the ISO station stopped in simulation 6 (3.7 kc): the
// worn static pose stalled Newton at a kink (residual si = -4.0 N of 168 N),
// until the static pose relaxed to rest first (QuasiStaticEquilibrium::relax).
TEST(Iso14243Study, ARightKneeWornStaticPoseIsFound) {
    Study s = readStudy(kSource + "/rigs/iso14243/default.toml");
    s.side = "right";
    s.totalCycles = 2e4;
    std::unique_ptr<Rig> rig = makeRig(s);
    DriverSettings settings;
    settings.laws = s.laws;
    settings.evolution = s.evolution;
    settings.totalCycles = s.totalCycles;
    settings.framesPerCycle = s.framesPerCycle;
    const DriverResult result = DamageDriver(*rig, settings).run();
    EXPECT_GT(result.steps.size(), 6u);
    EXPECT_NEAR(result.steps.back().startCycles + result.steps.back().cycles, 2e4, 1e-6);
}

TEST(Iso14243Study, TheAxialForceLineSitsSevenPercentOfTheWidthMedially) {
    Study s = readStudy(kSource + "/rigs/iso14243/default.toml");
    const Iso14243StationSpec byDefault = makeIso14243StationSpec(s);
    EXPECT_NEAR(byDefault.axialForceMedialOffset, 0.07 * byDefault.calcInsertWidth(), 1e-15);
    EXPECT_NEAR(byDefault.calcInsertWidth(), 0.080, 1e-6);  // the generated insert's ML extent
    s.station = {{"axial_force_medial_offset_mm", 2.0}};
    EXPECT_NEAR(makeIso14243StationSpec(s).axialForceMedialOffset, 0.002, 1e-15);
    s.station = {{"axial_force_medial_offset_mm", 2.0}, {"axial_force_medial_offset_percent_of_width", 5}};
    expectInputError([&] { makeIso14243StationSpec(s); }, {"both given"});
}

}  // namespace
}  // namespace kneewear
