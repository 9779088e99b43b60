// ISO 14243-1 force-controlled station (issue 5) on the default implant and
// its default load-control waveforms (rigs/iso14243/default.toml).
#include "iso14243/iso14243_station.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "amti/amti_study.h"
#include "driver/damage_driver.h"
#include "iso14243/iso14243_study.h"
#include "machine/stiffness_check.h"
#include "units/units.h"

namespace kneewear {
namespace {

Iso14243StationSpec makeDefaultSpec() {
    return makeIso14243StationSpec(readStudy(KNEEWEAR_SOURCE_DIR "/rigs/iso14243/default.toml"));
}

double getOutput(const std::vector<FrameOutput>& outputs, const std::string& name) {
    for (const FrameOutput& o : outputs)
        if (o.name == name) return o.value;
    ADD_FAILURE() << "no output " << name;
    return 0;
}

struct Excursions {
    double ap = 0, ie = 0;  // max - min over the cycle: mm, deg
};

Excursions calcExcursions(Iso14243Station& station, int frames) {
    double apMin = 1e9, apMax = -1e9, ieMin = 1e9, ieMax = -1e9;
    for (const SimTK::State& s : station.simulateCycle(station.findStaticPose(), frames)) {
        const std::vector<FrameOutput> o = station.calcFrameOutputs(s);
        apMin = std::min(apMin, getOutput(o, "ap_axis_mm"));
        apMax = std::max(apMax, getOutput(o, "ap_axis_mm"));
        ieMin = std::min(ieMin, getOutput(o, "ie_axis_deg"));
        ieMax = std::max(ieMax, getOutput(o, "ie_axis_deg"));
    }
    return {apMax - apMin, ieMax - ieMin};
}

DriverSettings makeOneSimulation(int frames) {
    DriverSettings s;
    s.laws.wearFactor = wearFactorSiFromMm3PerNm(2.59e-7);
    s.evolution.method = EvolutionRule::Method::None;
    s.totalCycles = 1e6;
    s.framesPerCycle = frames;
    return s;
}

}  // namespace

// The solver's exact stiffness (contact part analytic, kinematics and springs
// by differences without ray casts) against central differences of the
// residuals, at frames through the cycle, unworn and worn (a quarter of each
// element's deflection at the static pose, committed as wear).
TEST(Iso14243Station, StiffnessOnTheUnknownAxesMatchesCentralDifferences) {
    Iso14243Station station(makeDefaultSpec());
    testing::expectStiffnessMatchesDifferencesThroughTheCycle(station, [&](const SimTK::State& s) {
        return station.getSpec().axialForce.calcValue(s.getTime());
    });
}

TEST(Iso14243Station, EveryFrameBalancesTheAppliedLoadsWithContactAndSprings) {
    Iso14243Station station(makeDefaultSpec());
    for (const SimTK::State& s : station.simulateCycle(station.findStaticPose(), 25)) {
        const double t = s.getTime();
        const ContactReport& r = station.getContact().getContactReport(s);
        // Axial: the contact carries the applied force (1 %; the insert's
        // z axis tilts by the small free varus-valgus angle).
        EXPECT_NEAR(-r.total.forceOnLayerInG[2] / station.getSpec().axialForce.calcValue(t), 1, 0.01) << "t = " << t;
        // AP: applied force + restraint + contact's AP force on the tibia = 0.
        const std::vector<FrameOutput> o = station.calcFrameOutputs(s);
        const double apBalance = getOutput(o, "ap_force_N") + getOutput(o, "ap_restraint_N") + r.total.forceOnLayerInG[0];
        EXPECT_NEAR(apBalance, 0, 1e-3 * station.getSpec().axialForce.calcValue(t)) << "t = " << t;
        // Every unknown axis in equilibrium, each in its own unit: forces
        // (ap, ml, si) to 0.1 % of the axial load in N, moments (ie, vv) to
        // 0.1 % of that load times 1 cm in N m.
        const std::vector<double> residuals = station.calcResiduals(s);
        const double scale = 1e-3 * station.getSpec().axialForce.calcValue(t);
        for (int k : {0, 1, 2}) EXPECT_LT(std::abs(residuals[k]), scale) << "force axis " << k << ", t = " << t;
        for (int k : {3, 4}) EXPECT_LT(std::abs(residuals[k]), scale * 0.01) << "moment axis " << k << ", t = " << t;
    }
}

TEST(Iso14243Station, StifferRestraintsReduceApAndIeExcursions) {
    Iso14243StationSpec soft = makeDefaultSpec();
    Iso14243StationSpec stiff = soft;
    stiff.restraints = getIso14243Restraints(2002);  // 30 N/mm, 0.6 N m/deg, no free zone
    Iso14243Station softStation(soft), stiffStation(stiff);
    const Excursions a = calcExcursions(softStation, 25), b = calcExcursions(stiffStation, 25);
    EXPECT_GT(a.ap, 1.0);  // mm: the tibia does move under the AP force
    EXPECT_GT(a.ie, 2.0);  // deg
    EXPECT_LT(b.ap, 0.8 * a.ap);
    EXPECT_LT(b.ie, 0.8 * a.ie);
}

TEST(Iso14243Station, AmtiReplayingItsKinematicsPredictsTheSameWear) {
    // Force control produces AP and IE; the AMTI station replays them (with
    // the same flexion and axial force) in displacement control. Same poses
    // at the same frames, so the same pressures; the sliding speeds differ by
    // the spline's derivative against the frames' central difference.
    const int n = 50;
    Iso14243Station iso(makeDefaultSpec());
    std::vector<double> t, ap, ie;
    const DriverResult isoResult = DamageDriver(iso, makeOneSimulation(n)).run(false, [&](const StepRecord&, const SimulationView& v) {
        for (const SimTK::State& s : v.frames) {
            const std::vector<FrameOutput> o = iso.calcFrameOutputs(s);
            t.push_back(s.getTime());
            // The outputs are anatomical (internal rotation positive); the
            // AMTI spec takes the machine's +z rotation.
            ap.push_back(getOutput(o, "ap_axis_mm") * 1e-3);
            ie.push_back(iso.getSpec().getAnatomicalSign() * getOutput(o, "ie_axis_deg") * SimTK::Pi / 180);
        }
    });
    AmtiStationSpec spec = makeAmtiStationSpec(readStudy(KNEEWEAR_SOURCE_DIR "/rigs/amti/default.toml"));
    spec.flexion = iso.getSpec().flexion;
    spec.setDisplacementControl(PeriodicSpline(t, ap, 1.0), PeriodicSpline(t, ie, 1.0), iso.getSpec().axialForce);
    spec.axialForceMedialOffset = iso.getSpec().axialForceMedialOffset;  // the same load line
    AmtiStation amti(spec);
    const DriverResult amtiResult = DamageDriver(amti, makeOneSimulation(n)).run();
    const double isoVolume = isoResult.steps.back().measures.back().wearVolume;
    const double amtiVolume = amtiResult.steps.back().measures.back().wearVolume;
    EXPECT_GT(isoVolume, 1e-9);  // over 1 mm^3
    EXPECT_NEAR(amtiVolume / isoVolume, 1, 0.01) << "iso " << isoVolume * 1e9 << " mm^3, amti " << amtiVolume * 1e9;
}

}  // namespace kneewear
