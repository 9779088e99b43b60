#include "driver/damage_driver.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "common/test_helpers.h"
#include "driver/checkpoint.h"
#include "cylinder/cylinder_on_plate.h"
#include "units/units.h"

namespace kneewear {
namespace {

const std::string kTmp = KNEEWEAR_TEST_TMP;

DriverSettings makeSettings(const std::string& checkpoint) {
    DriverSettings s;
    s.laws.wearFactor = wearFactorSiFromMm3PerNm(1e-7);
    s.laws.creepEnabled = false;
    s.evolution.method = EvolutionRule::Method::Fixed;
    s.evolution.interval = 5e5;
    s.totalCycles = 2.2e6;
    s.framesPerCycle = 2;
    s.probeCycles = {1e6, 2.2e6};
    s.checkpointPath = checkpoint;
    s.fingerprint = "cylinder fixed 0.5 Mc to 2.2 Mc";
    return s;
}

struct Interrupted {};

CheckpointShape makeShape(const Rig& rig, double total) {
    return {rig.getContact().getLayerSurface().getNumElements(),
            static_cast<int>(rig.getContact().getParameters().regions.names.size()) + 1, total};
}

// A checkpoint's text without the fields that differ between two processes
// of one run (its wall time, and so its checksum).
std::string readCheckpointWithoutWallTime(const std::string& path) {
    nlohmann::json j = nlohmann::json::parse(std::ifstream(path));
    j.erase("wall_seconds");
    j.erase("checksum");
    return j.dump();
}

double getMaxDamageOverThickness(const Rig& rig, const DamageState& state) {
    const std::vector<double>& h = rig.getContact().getParameters().thickness;
    double worst = 0;
    for (int e = 0; e < state.getNumElements(); ++e) worst = std::max(worst, state.getDamageDepth(e) / h[e]);
    return worst;
}

// The cylinder rig, failing in its forward analysis from call `failAt` on.
class FailingRig : public CylinderOnPlateRig {
public:
    explicit FailingRig(int failAt) : m_failAt(failAt) {}
    std::vector<SimTK::State> simulateCycle(const SimTK::State& start, int n) override {
        if (++m_calls >= m_failAt) throw std::runtime_error("no equilibrium at t = 0.3 s");
        return CylinderOnPlateRig::simulateCycle(start, n);
    }

private:
    int m_failAt, m_calls = 0;
};

}  // namespace

TEST(DamageDriver, AFailedSimulationIsNamedAndTheLastCheckpointKept) {
    const std::string path = kTmp + "/failing.checkpoint.json";
    std::remove(path.c_str());
    FailingRig rig(3);
    try {
        DamageDriver(rig, makeSettings(path)).run();
        FAIL() << "expected SimulationError";
    } catch (const SimulationError& e) {
        const std::string what = e.what();
        EXPECT_EQ(e.getSimulation(), 3);
        for (const char* part : {"simulation 3", "from 1.000000 Mc", "no equilibrium at t = 0.3 s", "after simulation 2",
                                 "failing.checkpoint.json", "--resume"})
            EXPECT_NE(what.find(part), std::string::npos) << "missing '" << part << "' in: " << what;
    }
    CylinderOnPlateRig fresh;
    EXPECT_EQ(readCheckpoint(path, makeShape(fresh, 2.2e6)).steps.size(), 2u);
}

TEST(DamageDriver, AFailedRunKeepsWhatItCommitted) {
    FailingRig rig(3);
    DamageDriver driver(rig, makeSettings(""));
    std::vector<int> started;
    EXPECT_THROW(driver.run(false, {}, [&](int simulation, double) { started.push_back(simulation); }),
                 SimulationError);
    EXPECT_EQ(started, (std::vector<int>{1, 2, 3}));
    ASSERT_EQ(driver.getResult().steps.size(), 2u);  // what an output writer needs after the failure
    EXPECT_EQ(driver.getResult().finalState.cycles, 1e6);
    EXPECT_EQ(driver.getResult().finalState.wearDepth, rig.updDamageField().getWearDepths());
}

// Issue 36.12: whatever fails after the forward analysis (here the
// wear-through root of a creep law far outside UHMWPE's range) is a failed
// simulation, as a failed forward analysis is: the run stops, keeps what it
// committed, and its outputs can be written.
TEST(DamageDriver, AFailureInTheDamageStepIsAFailedSimulation) {
    CylinderOnPlateRig rig;
    DriverSettings settings = makeSettings("");
    settings.laws.creepEnabled = true;
    settings.laws.creep.c1 = 1e-6;  // 1 per MPa: 300 times the Lee-Pienkowski fit
    DamageDriver driver(rig, settings);
    try {
        driver.run();
        FAIL() << "the run completed";
    } catch (const SimulationError& e) {
        EXPECT_EQ(e.getSimulation(), 1);
        EXPECT_NE(std::string(e.what()).find("simulation 1 (from 0.000000 Mc) failed: wear-through cycle count"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_TRUE(driver.getResult().steps.empty());
}

TEST(DamageDriver, ALayerPressedThroughStopsWithTheElements) {
    // Fault injection: the second simulation's frames lower the cylinder by
    // the plate thickness h, so the central elements' deflection exceeds h.
    class SinkingRig : public CylinderOnPlateRig {
    public:
        std::vector<SimTK::State> simulateCycle(const SimTK::State& start, int n) override {
            std::vector<SimTK::State> frames = CylinderOnPlateRig::simulateCycle(start, n);
            if (++m_calls == 2) {
                frames[1].updQ()[0] -= getSpec().plateThickness;  // q[0]: the carriage height
                getContact().getForceSubsystem().getSystem().realize(frames[1], SimTK::Stage::Velocity);
            }
            return frames;
        }

    private:
        int m_calls = 0;
    } rig;
    try {
        DamageDriver(rig, makeSettings("")).run();
        FAIL() << "expected SimulationError";
    } catch (const SimulationError& e) {
        const std::string what = e.what();
        EXPECT_EQ(e.getSimulation(), 2);
        for (const char* part : {"pressed through the layer at t = 0.5 s", "element ", "thickness 10 mm",
                                 "worn or crushed through"})
            EXPECT_NE(what.find(part), std::string::npos) << "missing '" << part << "' in: " << what;
    }
}

TEST(DamageDriver, StepsFollowTheRuleAndLandOnTheTotal) {
    CylinderOnPlateRig rig;
    const DriverResult r = DamageDriver(rig, makeSettings("")).run();
    ASSERT_EQ(r.steps.size(), 5u);  // 4 x 0.5 Mc + 0.2 Mc
    double sum = 0;
    for (const StepRecord& s : r.steps) sum += s.cycles;
    EXPECT_EQ(sum, 2.2e6);
    EXPECT_EQ(r.finalState.cycles, 2.2e6);
    EXPECT_NEAR(r.steps.back().cycles, 2e5, 1e-6);
    ASSERT_EQ(r.probes.size(), 2u);
    EXPECT_EQ(r.probes[1].measures.back().wearVolume, r.steps.back().measures.back().wearVolume);
    // Wear volume after N cycles is k N S F (A1) whatever the evolution.
    const CylinderOnPlateSpec& spec = rig.getSpec();
    EXPECT_NEAR(r.probes[0].measures.back().wearVolume /
                    (wearFactorSiFromMm3PerNm(1e-7) * 1e6 * spec.calcSlidingDistancePerCycle() * spec.load),
                1, 1e-6);
}

TEST(DamageDriver, ResumeIsBitIdenticalToAnUninterruptedRun) {
    const std::string uninterruptedPath = kTmp + "/uninterrupted.checkpoint.json";
    const std::string interruptedPath = kTmp + "/interrupted.checkpoint.json";
    std::remove(interruptedPath.c_str());
    CylinderOnPlateRig rigA;
    const DriverResult whole = DamageDriver(rigA, makeSettings(uninterruptedPath)).run();

    {  // Stop after the second simulation, as a crash would.
        CylinderOnPlateRig rig;
        int steps = 0;
        EXPECT_THROW(DamageDriver(rig, makeSettings(interruptedPath)).run(false, [&](const StepRecord&, const SimulationView&) {
            if (++steps == 2) throw Interrupted{};
        }),
                     Interrupted);
    }
    CylinderOnPlateRig rigB;  // a fresh process would build a fresh rig
    const DriverResult resumed = DamageDriver(rigB, makeSettings(interruptedPath)).run(true);
    ASSERT_EQ(resumed.steps.size(), whole.steps.size());
    EXPECT_EQ(resumed.finalState.wearDepth, whole.finalState.wearDepth);
    EXPECT_EQ(resumed.finalState.cycles, whole.finalState.cycles);
    for (size_t i = 0; i < whole.steps.size(); ++i) {
        EXPECT_EQ(resumed.steps[i].cycles, whole.steps[i].cycles);
        EXPECT_EQ(resumed.steps[i].measures.back().wearDepth, whole.steps[i].measures.back().wearDepth);
    }
    ASSERT_EQ(resumed.probes.size(), whole.probes.size());
    EXPECT_EQ(resumed.probes[0].measures.back().wearArea, whole.probes[0].measures.back().wearArea);
    // The two checkpoints are the same but for the wall time, which adds
    // the earlier process's to the resumed one's.
    EXPECT_EQ(readCheckpointWithoutWallTime(uninterruptedPath), readCheckpointWithoutWallTime(interruptedPath));
    CylinderOnPlateRig rigC;
    const double interruptedWall = readCheckpoint(interruptedPath, makeShape(rigC, 2.2e6)).wallSeconds;
    EXPECT_GT(interruptedWall, resumed.earlierWallSeconds);
    EXPECT_GT(resumed.earlierWallSeconds, 0);
}

// Issue 11: damage deeper than the layer is not a result. Without evolution
// and creep the depth grows linearly, delta(N) = N delta(1 Mc) / 1 Mc, so
// the plate (h = 10 mm) wears through at N* = h 1 Mc / delta(1 Mc).
TEST(DamageDriver, WearingThroughStopsAtTheFirstCycleItHappens) {
    DriverSettings s = makeSettings("");
    s.evolution.method = EvolutionRule::Method::None;
    s.probeCycles.clear();
    s.totalCycles = 1e6;
    CylinderOnPlateRig probe;
    const DriverResult oneMc = DamageDriver(probe, s).run();
    const double h = probe.getSpec().plateThickness;
    const double expected = h * 1e6 / oneMc.steps.back().measures.back().wearDepth;

    const std::string path = kTmp + "/worn_through.checkpoint.json";
    std::remove(path.c_str());
    s.totalCycles = 50 * expected;
    s.checkpointPath = path;
    CylinderOnPlateRig rig;
    DamageDriver driver(rig, s);
    try {
        driver.run();
        FAIL() << "expected WearThroughError";
    } catch (const WearThroughError& e) {
        EXPECT_NEAR(e.getCycles() / expected, 1, 1e-9);
        const std::string what = e.what();
        for (const char* part : {"worn through at", "in simulation 1", "element ", "mm of 10 mm", "results up to"})
            EXPECT_NE(what.find(part), std::string::npos) << "missing '" << part << "' in: " << what;
    }
    // The run ends at the wear-through with that simulation committed.
    ASSERT_EQ(driver.getResult().steps.size(), 1u);
    EXPECT_NEAR(getMaxDamageOverThickness(rig, driver.getResult().finalState), 1, 1e-9);
    EXPECT_EQ(readCheckpoint(path, makeShape(rig, s.totalCycles)).steps.size(), 1u);
    // Resuming a worn-through run stops again, before simulating.
    CylinderOnPlateRig again;
    DamageDriver resumed(again, s);
    EXPECT_THROW(resumed.run(true), WearThroughError);
    EXPECT_EQ(resumed.getResult().steps.size(), 1u);
}

TEST(DamageDriver, FixedStepsNeverStepPastTheWearThrough) {
    // As in the issue: 30 Mc steps, 60 Mc in all, the first step already
    // deeper than the layer (here by a wear factor 100 times the cylinder's).
    DriverSettings s = makeSettings("");
    s.probeCycles.clear();
    s.laws.wearFactor *= 100;
    s.evolution.interval = 3e7;
    s.totalCycles = 6e7;
    CylinderOnPlateRig rig;
    DamageDriver driver(rig, s);
    EXPECT_THROW(driver.run(), WearThroughError);
    const DriverResult& r = driver.getResult();
    ASSERT_EQ(r.steps.size(), 1u);  // no second simulation on a worn-through insert
    EXPECT_LT(r.steps.back().cycles, 3e7);
    EXPECT_NEAR(getMaxDamageOverThickness(rig, r.finalState), 1, 1e-9);
}

TEST(DamageDriver, ResumeNamesTheFingerprintFieldThatDiffers) {
    const std::string path = kTmp + "/fingerprint_field.checkpoint.json";
    DriverSettings s = makeSettings(path);
    s.totalCycles = 5e5;
    s.fingerprint = R"({"study":{"run":{"cycles_Mc":0.5}},"input_contents_fnv1a":{"waveforms.file":"0123"}})";
    {
        CylinderOnPlateRig rig;
        DamageDriver(rig, s).run();
    }
    s.fingerprint = R"({"study":{"run":{"cycles_Mc":0.5}},"input_contents_fnv1a":{"waveforms.file":"4567"}})";
    CylinderOnPlateRig rig;
    testing::expectInputError([&] { DamageDriver(rig, s).run(true); },
                              {path, "different run", "'input_contents_fnv1a.waveforms.file' was \"0123\", is now \"4567\""});
}

TEST(DamageDriver, ResumeRefusesAnotherRunsCheckpoint) {
    const std::string path = kTmp + "/other_run.checkpoint.json";
    {
        CylinderOnPlateRig rig;
        DriverSettings s = makeSettings(path);
        s.totalCycles = 5e5;
        DamageDriver(rig, s).run();
    }
    CylinderOnPlateRig rig;
    DriverSettings s = makeSettings(path);
    s.fingerprint = "cylinder variable 0.5 %";
    try {
        DamageDriver(rig, s).run(true);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("different run"), std::string::npos) << e.what();
    }
    testing::expectInputError([&] { DamageDriver(rig, makeSettings(kTmp + "/missing.checkpoint.json")).run(true); },
                              {"missing.checkpoint.json", "no checkpoint to resume from", "without --resume"});
}

TEST(DamageDriver, InvalidSettingsNameTheField) {
    CylinderOnPlateRig rig;
    DriverSettings s = makeSettings("");
    const auto expectMessage = [&](const DriverSettings& bad, const std::string& part) {
        try {
            DamageDriver(rig, bad);
            FAIL() << "expected std::invalid_argument with '" << part << "'";
        } catch (const std::invalid_argument& e) {
            EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
        }
    };
    s.framesPerCycle = 0;
    expectMessage(s, "DamageDriver: framesPerCycle = 0; expected >= 1");
    s = makeSettings("");
    s.totalCycles = -1;
    expectMessage(s, "DamageDriver: totalCycles = -1");
}

}  // namespace kneewear
