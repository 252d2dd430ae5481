// The gas velocity sweep's bookkeeping: which velocity each gas step uses follows from the step
// count alone (so a restart resumes a sweep exactly), with each level held a whole number of steps.
#include <gtest/gtest.h>

#include "apps/gas_sweep.hpp"
#include "tests/test_harness.hpp"

namespace {

using fluidize::GasSweep;

TEST(GasSweep, LevelsFollowTheStepCount) {
  // Holds of 0.01, 0.004 and 0.0101 s in gas steps of 1e-3 s: 10, 4 and 10 steps.
  const GasSweep sweep({0.1, 0.2, 0.8}, {0.01, 0.004, 0.0101}, 1e-3);
  EXPECT_EQ(sweep.steps_of_level(0), 10);
  EXPECT_EQ(sweep.steps_of_level(1), 4);
  EXPECT_EQ(sweep.steps_of_level(2), 10);
  for (long long step = 1; step <= 24; ++step) {
    const int expected = step <= 10 ? 0 : (step <= 14 ? 1 : 2);
    EXPECT_EQ(sweep.level_of_step(step), expected) << "gas step " << step;
    EXPECT_EQ(sweep.level_boundary(step), step == 10 || step == 14 || step == 24) << "gas step " << step;
    EXPECT_EQ(sweep.finished(step), step >= 24);
  }
  EXPECT_EQ(sweep.velocity_after(0), 0.1);
  EXPECT_EQ(sweep.velocity_after(10), 0.2);
  EXPECT_EQ(sweep.velocity_after(14), 0.8);
  EXPECT_EQ(sweep.velocity_after(100), 0.8);  // past the end: the last level's
  EXPECT_FALSE(GasSweep().active());
  // A hold shorter than a step still takes one step (the case check refuses under two).
  EXPECT_EQ(GasSweep({0.5}, {1e-5}, 1e-3).steps_of_level(0), 1);
}

TEST(GasSweep, ALevelEndedOnceSteadyMovesTheLaterOnes) {
  // Levels of 10, 4 and 10 gas steps; the first ends steady at step 6: the second then runs
  // steps 7-10 and the third 11-20, each its full hold.
  GasSweep sweep({0.1, 0.2, 0.8}, {0.01, 0.004, 0.01}, 1e-3);
  sweep.end_level_at(6);
  EXPECT_EQ(sweep.ends, (std::vector<long long>{6, 10, 20}));
  EXPECT_TRUE(sweep.level_boundary(6));
  EXPECT_EQ(sweep.level_of_step(6), 0);
  EXPECT_EQ(sweep.velocity_after(6), 0.2);
  EXPECT_EQ(sweep.steps_of_level(1), 4);
  // The last level ended early ends the sweep there.
  sweep.end_level_at(15);
  EXPECT_EQ(sweep.ends.back(), 15);
  EXPECT_TRUE(sweep.finished(15));
  EXPECT_FALSE(sweep.finished(14));
}

}  // namespace
