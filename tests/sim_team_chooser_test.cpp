// The choice of team per chunk, on made-up timings (not a timing test).
#include <gtest/gtest.h>

#include "sim/team_chooser.h"

namespace {

using drumseg::sim::TeamChooser;

// Runs `chunks` chunks whose seconds per step are `full` on the team and
// `single` on one thread; returns how many ran on one thread.
int run(TeamChooser& c, int chunks, double full, double single) {
  int alone = 0;
  for (int k = 0; k < chunks; ++k) {
    const int t = c.next();
    alone += t == 1;
    c.record(t, t == 1 ? single : full);
  }
  return alone;
}

TEST(TeamChooser, KeepsTheTeamWhenItIsFasterAndProbesRarely) {
  TeamChooser c(2, 128);
  const int alone = run(c, 1280 * 8, 1.0, 1.85);
  // Two chunks to measure, then probes after 128, 256, 512, 1024, 1024, ...
  // chunks: 2 + 4 + (10240 - 1920) / 1024 = 14.
  EXPECT_GE(alone, 12);
  EXPECT_LE(alone, 16);
}

TEST(TeamChooser, RunsAloneWhenANeighbourSlowsTheTeamAndComesBackAfter) {
  TeamChooser c(2, 128);
  run(c, 50, 1.0, 1.85);  // idle machine: the team
  // A busy neighbour: the team takes 6x as long; within a few chunks the
  // moving average passes the single thread's 1.85 and one thread runs.
  int first_alone = -1;
  for (int k = 0; k < 50 && first_alone < 0; ++k) {
    const int t = c.next();
    if (t == 1) first_alone = k;
    c.record(t, t == 1 ? 1.85 : 6.0);
  }
  ASSERT_GE(first_alone, 0);
  EXPECT_LE(first_alone, 3);
  const int alone = run(c, 1280, 6.0, 1.85);
  EXPECT_GE(alone, 1280 - 1280 / 128 - 1) << "the team only for its probes";
  // The neighbour gone: the next probe of the team brings it back, at most
  // 8 x 128 chunks on.
  const int after = run(c, 2048, 1.0, 1.85);
  EXPECT_LE(after, 8 * 128 + 2);
  EXPECT_EQ(c.next(), 2);
}

TEST(TeamChooser, ASingleThreadSimulationNeverAsksForMore) {
  TeamChooser c(1);
  for (int k = 0; k < 10; ++k) {
    EXPECT_EQ(c.next(), 1);
    c.record(1, 1.0);
  }
}

TEST(TeamChooser, ABadTimingIsIgnored) {
  TeamChooser c(2);
  EXPECT_EQ(c.next(), 2);
  c.record(2, 5.0);  // the first chunk: its threads' start, not counted
  EXPECT_EQ(c.full_seconds_per_step(), 0.0);
  c.record(2, 0.0);
  c.record(2, -1.0);
  EXPECT_EQ(c.full_seconds_per_step(), 0.0);
  EXPECT_EQ(c.next(), 2) << "still unmeasured";
}

}  // namespace
