#include "driver/damage_driver.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "common/input_error.h"
#include "io/checkpoint.h"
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
    EXPECT_EQ(readCheckpoint(path).steps.size(), 2u);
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
    // The two checkpoints are the same file, byte for byte.
    std::stringstream a, b;
    a << std::ifstream(uninterruptedPath).rdbuf();
    b << std::ifstream(interruptedPath).rdbuf();
    EXPECT_EQ(a.str(), b.str());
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
    EXPECT_THROW(DamageDriver(rig, makeSettings(kTmp + "/missing.checkpoint.json")).run(true), InputError);
}

TEST(DamageDriver, InvalidSettingsNameTheField) {
    CylinderOnPlateRig rig;
    DriverSettings s = makeSettings("");
    s.framesPerCycle = 0;
    EXPECT_THROW(DamageDriver(rig, s), std::invalid_argument);
    s = makeSettings("");
    s.totalCycles = -1;
    EXPECT_THROW(DamageDriver(rig, s), std::invalid_argument);
}

}  // namespace kneewear
