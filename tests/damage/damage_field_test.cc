#include "damage/damage_field.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace kneewear {

TEST(DamageField, CommitSumsWearAndCreepAndBumpsRevision) {
    DamageField field(3);
    EXPECT_EQ(field.getRevision(), 0u);
    for (double d : field.getDamageDepths()) EXPECT_EQ(d, 0);
    field.commit({1e-6, 2e-6, 0}, {5e-6, -1e-6, 0});  // creep may recover below zero
    EXPECT_EQ(field.getRevision(), 1u);
    EXPECT_DOUBLE_EQ(field.getDamageDepths()[0], 6e-6);
    EXPECT_DOUBLE_EQ(field.getDamageDepths()[1], 1e-6);
    EXPECT_DOUBLE_EQ(field.getWearDepths()[1], 2e-6);
    EXPECT_DOUBLE_EQ(field.getCreepDepths()[1], -1e-6);
}

TEST(DamageField, RejectsBadCommitsWithoutChanging) {
    DamageField field(2);
    field.commit({1e-6, 1e-6}, {0, 0});
    EXPECT_THROW(field.commit({1e-6}, {0, 0}), std::invalid_argument);
    EXPECT_THROW(field.commit({-1e-6, 0}, {0, 0}), std::invalid_argument);
    EXPECT_THROW(field.commit({std::nan(""), 0}, {0, 0}), std::invalid_argument);
    EXPECT_EQ(field.getRevision(), 1u);
    EXPECT_DOUBLE_EQ(field.getDamageDepths()[0], 1e-6);
}

}  // namespace kneewear
