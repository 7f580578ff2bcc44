// The split of the grain passes among a team: even at first, then toward
// equal times from measured speeds, bounded, and reset by a new team size.
#include "sim/pass_split.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace drumseg::sim {
namespace {

// Threads whose time is cost[t] per grain, for `steps` steps of n grains.
void run_modelled(PassSplit& split, const std::vector<double>& cost, int n, long steps) {
  const int team = static_cast<int>(cost.size());
  std::vector<double> seconds(team);
  std::vector<long> grain_steps(team);
  for (int t = 0; t < team; ++t) {
    const auto [first, last] = split.range(t, team, n);
    grain_steps[t] = (last - first) * steps;
    seconds[t] = cost[t] * static_cast<double>(grain_steps[t]);
  }
  split.add(team, seconds, grain_steps);
}

TEST(PassSplit, StartsEvenAndCoversEveryGrainOnce) {
  PassSplit split;
  for (const int team : {2, 3}) {
    int next = 0;
    for (int t = 0; t < team; ++t) {
      const auto [first, last] = split.range(t, team, 2400);
      EXPECT_EQ(first, next);
      EXPECT_EQ(last - first, 2400 / team);
      next = last;
    }
    EXPECT_EQ(next, 2400);
  }
  EXPECT_EQ(split.range(1, 2, 7).second, 7) << "the last thread takes the rest";
}

TEST(PassSplit, MovesGrainsFromTheSlowerThreadUntilTheTimesAreEqual) {
  PassSplit split;
  const std::vector<double> cost{1.0, 1.25};  // thread 1 a quarter slower per grain
  const int n = 2400;
  run_modelled(split, cost, n, 100);  // under a rebalance's worth: still even
  EXPECT_DOUBLE_EQ(split.share(0, 2), 0.5);
  for (int k = 0; k < 30; ++k) run_modelled(split, cost, n, PassSplit::kRebalanceGrainSteps / n + 1);
  // Equal times: s0 * 1.0 = s1 * 1.25, so s0 = 1.25 / 2.25.
  EXPECT_NEAR(split.share(0, 2), 1.25 / 2.25, 1e-3);
  const auto [first, last] = split.range(1, 2, n);
  EXPECT_EQ(last, n);
  EXPECT_NEAR(first, std::lround(n * 1.25 / 2.25), 2);
}

TEST(PassSplit, OneChunkWithAThreadHeldUpMovesTheSplitALittle) {
  PassSplit split;
  run_modelled(split, {1.0, 20.0}, 2400, PassSplit::kRebalanceGrainSteps / 2400 + 1);
  EXPECT_NEAR(split.share(0, 2), 0.5 + PassSplit::kLargestMove, 1e-12);
  for (int k = 0; k < 30; ++k) run_modelled(split, {1.0, 1.0}, 2400, PassSplit::kRebalanceGrainSteps / 2400 + 1);
  EXPECT_NEAR(split.share(0, 2), 0.5, 1e-6) << "and back once the threads are alike again";
}

TEST(PassSplit, KeepsEachShareWithinAFactorOneAndAHalfOfEven) {
  PassSplit split;
  for (int k = 0; k < 30; ++k) run_modelled(split, {1.0, 100.0}, 2400, PassSplit::kRebalanceGrainSteps / 2400 + 1);
  EXPECT_NEAR(split.share(1, 2), 1.0 / 3.0, 1e-6);  // 1 / (1.5 * 2): the slower thread keeps a third
  EXPECT_NEAR(split.share(0, 2) + split.share(1, 2), 1.0, 1e-12);
}

TEST(PassSplit, AnotherTeamSizeStartsEvenAgain) {
  PassSplit split;
  for (int k = 0; k < 10; ++k) run_modelled(split, {1.0, 2.0}, 2400, PassSplit::kRebalanceGrainSteps / 2400 + 1);
  ASSERT_GT(split.share(0, 2), 0.55);
  EXPECT_DOUBLE_EQ(split.share(0, 3), 1.0 / 3.0);
  run_modelled(split, {1.0, 1.0, 1.0}, 2400, 10);
  EXPECT_DOUBLE_EQ(split.share(0, 2), 0.5) << "the three-thread team reset the shares";
}

}  // namespace
}  // namespace drumseg::sim
