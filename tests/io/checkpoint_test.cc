#include "io/checkpoint.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "common/input_error.h"

namespace kneewear {
namespace {

const std::string kTmp = KNEEWEAR_TEST_TMP;

Checkpoint makeCheckpoint() {
    Checkpoint c;
    c.fingerprint = "cylinder fixed 0.25 Mc";
    c.state = DamageState(3);
    c.state.wearDepth = {1.0 / 3 * 1e-4, std::nextafter(2e-4, 1.0), 0};
    c.state.creepDepth = {-1e-9, 5e-5, 0};
    c.state.pressureCycleSum = {1e12 / 7, 0, 3};
    c.state.cycles = 2.5e5;
    c.state.simulations = 1;
    c.steps.push_back({1, 0, 2.5e5, {{1.0 / 3, 2, 3, 4, 5, 6}}});
    c.probes.push_back({1e5, {{0.1, 0.2, 0.3, 0.4, 0.5, 0.6}}});
    return c;
}

}  // namespace

TEST(Checkpoint, RoundTripsEveryBit) {
    const std::string path = kTmp + "/round_trip.checkpoint.json";
    const Checkpoint c = makeCheckpoint();
    writeCheckpoint(path, c);
    const Checkpoint r = readCheckpoint(path);
    EXPECT_EQ(r.fingerprint, c.fingerprint);
    EXPECT_EQ(r.state.wearDepth, c.state.wearDepth);  // exact, not near
    EXPECT_EQ(r.state.creepDepth, c.state.creepDepth);
    EXPECT_EQ(r.state.pressureCycleSum, c.state.pressureCycleSum);
    EXPECT_EQ(r.state.cycles, c.state.cycles);
    EXPECT_EQ(r.state.simulations, 1);
    ASSERT_EQ(r.steps.size(), 1u);
    EXPECT_EQ(r.steps[0].measures[0].wearVolume, 1.0 / 3);
    ASSERT_EQ(r.probes.size(), 1u);
    EXPECT_EQ(r.probes[0].measures[0].damageArea, 0.6);
}

TEST(Checkpoint, CorruptionAndMissingFilesAreClearErrors) {
    const std::string path = kTmp + "/corrupt.checkpoint.json";
    writeCheckpoint(path, makeCheckpoint());
    std::stringstream text;
    text << std::ifstream(path).rdbuf();
    std::string body = text.str();
    const size_t at = body.find("2.5e5") != std::string::npos ? body.find("2.5e5") : body.find("250000");
    ASSERT_NE(at, std::string::npos);
    body[at] = '3';  // a flipped digit in the cycle count
    std::ofstream(path) << body;
    try {
        readCheckpoint(path);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("checksum"), std::string::npos) << e.what();
    }
    std::ofstream(path) << body.substr(0, body.size() / 2);  // truncated
    EXPECT_THROW(readCheckpoint(path), InputError);
    EXPECT_THROW(readCheckpoint(kTmp + "/none.checkpoint.json"), InputError);
}

}  // namespace kneewear
