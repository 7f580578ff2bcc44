// How a team splits the passes over the grains (the first pass: kick, drift,
// walls; the second kick) into contiguous ranges of the grain index: evenly
// at first, then in proportion to each thread's measured speed, so that a
// thread that is slower per grain (on a host whose cores hand lines over
// slowly, the one that takes back the lines of the grains the other thread's
// pairs touched) gets fewer, and the other does not wait for it at the
// barrier after the first pass (bench/README.md, "The slow state is the
// cores' link").
//
// A grain's kick and drift do not depend on the thread that makes them, so
// the split changes no result. It may move only between parallel regions: a
// step's second kick and the next step's first pass must give each grain to
// one thread, with no barrier between them.
#pragma once

#include <utility>
#include <vector>

namespace drumseg::sim {

class PassSplit {
 public:
  // Thread t's grains [first, last) of n in a team of `team`.
  std::pair<int, int> range(int t, int team, int n) const;
  // After a parallel region of `team`: thread t spent seconds[t] on its
  // passes over grain_steps[t] grain-steps. Every kRebalanceGrainSteps
  // grain-steps the shares move halfway to those that would have given each
  // thread the same time, by at most kLargestMove each, and are kept within
  // a factor 1.5 of the even share.
  void add(int team, const std::vector<double>& seconds, const std::vector<long>& grain_steps);
  // The share of the grains thread t gets (1 / team until measured).
  double share(int t, int team) const;

  static constexpr long kRebalanceGrainSteps = 1'000'000;
  static constexpr double kLargestMove = 0.02;

 private:
  void reset(int team);

  std::vector<double> share_;  // per thread; empty: even
  std::vector<double> seconds_;
  std::vector<long> grain_steps_;
};

}  // namespace drumseg::sim
