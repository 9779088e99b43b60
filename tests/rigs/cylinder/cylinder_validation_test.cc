// A coarse cylinder-on-plate sweep in the default suite: the trends of
// docs/method.md section 6 and issue 3's acceptance bounds. The full 12-run sweep
// is `kneewear validate cylinder` (README).
#include "cylinder/cylinder_validation.h"

#include <gtest/gtest.h>

namespace kneewear {

TEST(CylinderValidation, CoarseSweepConvergesToTheClosedForm) {
    const std::vector<EvolutionRule> rules = {
        {EvolutionRule::Method::Fixed, 5e6, 0},      {EvolutionRule::Method::Fixed, 1e6, 0},
        {EvolutionRule::Method::Fixed, 2.5e5, 0},    {EvolutionRule::Method::Variable, 0, 0.05},
        {EvolutionRule::Method::Variable, 0, 0.01},  {EvolutionRule::Method::Variable, 0, 0.005}};
    const std::vector<CylinderRun> runs = runCylinderSweep(rules, CylinderSweepOptions{}, 2);

    // The number of simulations follows from the method: 1, 5, 20 fixed steps.
    EXPECT_EQ(runs[0].result.steps.size(), 1u);
    EXPECT_EQ(runs[1].result.steps.size(), 5u);
    EXPECT_EQ(runs[2].result.steps.size(), 20u);
    for (const CylinderRun& r : runs) {
        SCOPED_TRACE(describeCriterion(r.rule));
        EXPECT_LT(r.volumeRmsPct, 0.01);  // A1 holds whatever the evolution
        EXPECT_EQ(r.result.finalState.cycles, 5e6);
    }
    for (size_t group : {0u, 3u}) {  // fixed, then variable, loosest first
        for (size_t i = group; i < group + 2; ++i) {
            SCOPED_TRACE(describeCriterion(runs[i].rule));
            EXPECT_GT(runs[i].depthRmsPct, runs[i + 1].depthRmsPct);
        }
        // Area converges too, but near convergence it wobbles by a few
        // 0.1 mm cells (2 mm^2 each) and by where steps fall against the
        // 1 Mc probes, so only the loose-to-tight drop is asserted.
        EXPECT_GT(runs[group].areaRmsPct, 1.5 * runs[group + 1].areaRmsPct);
        EXPECT_GT(runs[group].areaRmsPct, 3 * runs[group + 2].areaRmsPct);
        // Loose criteria over-predict depth and under-predict area.
        EXPECT_GT(runs[group].depthFinalPct, 20);
        EXPECT_LT(runs[group].areaFinalPct, -5);
        // The tightest ones (0.25 Mc, 0.5 %) stay within 5 %.
        EXPECT_LE(runs[group + 2].depthRmsPct, 5);
        EXPECT_LE(runs[group + 2].areaRmsPct, 5);
    }
    // The command's verdict: the loose criteria are held only to A1, the
    // chosen ones to 5 %; this sweep passes, a doctored run does not.
    for (const CylinderRun& r : runs) EXPECT_TRUE(findCylinderBoundsMissed(r).empty()) << describeCriterion(r.rule);
    CylinderRun doctored = runs[2];
    doctored.depthRmsPct = 6;
    ASSERT_EQ(findCylinderBoundsMissed(doctored).size(), 1u);
    EXPECT_EQ(findCylinderBoundsMissed(doctored)[0], "depth rms 6 % > 5 %");
}

}  // namespace kneewear
