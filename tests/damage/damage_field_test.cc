#include "damage/damage_field.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace kneewear {

TEST(DamageField, CommitSumsWearAndCreepAndBumpsRevision) {
    DamageField field(3);
    EXPECT_EQ(field.getRevision(), 0u);
    for (double d : field.getDamageDepths()) EXPECT_EQ(d, 0);
    DamageState next(3);
    next.wearDepth = {1e-6, 2e-6, 0};
    next.creepDepth = {5e-6, -1e-6, 0};  // creep may recover below zero
    next.cycles = 1e5;
    field.commit(next);
    EXPECT_EQ(field.getRevision(), 1u);
    EXPECT_DOUBLE_EQ(field.getDamageDepths()[0], 6e-6);
    EXPECT_DOUBLE_EQ(field.getDamageDepths()[1], 1e-6);
    EXPECT_DOUBLE_EQ(field.getWearDepths()[1], 2e-6);
    EXPECT_DOUBLE_EQ(field.getCreepDepths()[1], -1e-6);
    EXPECT_EQ(field.getState().cycles, 1e5);
}

TEST(DamageField, RejectsBadCommitsWithoutChanging) {
    DamageField field(2);
    DamageState good(2);
    good.wearDepth = {1e-6, 1e-6};
    good.cycles = 10;
    field.commit(good);
    auto expectRejected = [&](DamageState bad) {
        EXPECT_THROW(field.commit(std::move(bad)), std::invalid_argument);
        EXPECT_EQ(field.getRevision(), 1u);
        EXPECT_DOUBLE_EQ(field.getDamageDepths()[0], 1e-6);
    };
    expectRejected(DamageState(1));  // wrong size
    DamageState bad = good;
    bad.wearDepth[0] = -1e-6;
    expectRejected(bad);
    bad = good;
    bad.creepDepth[1] = std::nan("");
    expectRejected(bad);
    bad = good;
    bad.cycles = 5;  // backwards
    expectRejected(bad);
    bad = good;
    bad.pressureCycleSum[0] = -1;
    expectRejected(bad);
}

}  // namespace kneewear
