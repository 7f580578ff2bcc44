#include "pass_split.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace drumseg::sim {

double PassSplit::share(int t, int team) const {
  return static_cast<int>(share_.size()) == team ? share_[t] : 1.0 / team;
}

std::pair<int, int> PassSplit::range(int t, int team, int n) const {
  double before = 0.0;
  for (int s = 0; s < t; ++s) before += share(s, team);
  const auto at = [n](double fraction) { return std::clamp(static_cast<int>(std::lround(fraction * n)), 0, n); };
  return {at(before), t == team - 1 ? n : at(before + share(t, team))};
}

void PassSplit::reset(int team) {
  share_.assign(team, 1.0 / team);
  seconds_.assign(team, 0.0);
  grain_steps_.assign(team, 0);
}

void PassSplit::add(int team, const std::vector<double>& seconds, const std::vector<long>& grain_steps) {
  if (team < 2) return;
  if (static_cast<int>(share_.size()) != team) reset(team);
  for (int t = 0; t < team; ++t) {
    seconds_[t] += seconds[t];
    grain_steps_[t] += grain_steps[t];
  }
  if (std::accumulate(grain_steps_.begin(), grain_steps_.end(), 0L) < kRebalanceGrainSteps) return;
  // The speed of each thread in grains per second; equal times want shares in proportion to it.
  std::vector<double> speed(team);
  for (int t = 0; t < team; ++t)
    speed[t] = seconds_[t] > 0.0 && grain_steps_[t] > 0 ? grain_steps_[t] / seconds_[t] : 0.0;
  const double total = std::accumulate(speed.begin(), speed.end(), 0.0);
  if (total > 0.0 && std::all_of(speed.begin(), speed.end(), [](double s) { return s > 0.0; })) {
    // Halfway to equal times, but by at most kLargestMove: one chunk with a
    // thread held up by the host moves the split a little, not to its bounds.
    for (int t = 0; t < team; ++t)
      share_[t] += std::clamp(0.5 * (speed[t] / total - share_[t]), -kLargestMove, kLargestMove);
    // Within the bounds and summing to one: clamp and renormalise until both hold.
    for (int k = 0; k < 100; ++k) {
      for (double& s : share_) s = std::clamp(s, 1.0 / (1.5 * team), 1.5 / team);
      const double sum = std::accumulate(share_.begin(), share_.end(), 0.0);
      for (double& s : share_) s /= sum;
    }
  }
  std::fill(seconds_.begin(), seconds_.end(), 0.0);
  std::fill(grain_steps_.begin(), grain_steps_.end(), 0);
}

}  // namespace drumseg::sim
