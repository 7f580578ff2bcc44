#include "observables.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace drumseg::sim {

const char* estimator_name(FlowFrame frame) { return frame == FlowFrame::lab ? "eulerian-lab" : "eulerian-drum"; }

std::vector<double> flow_rates(const FlowRateGrid& grid, FlowFrame frame, const std::vector<Vec3>& x,
                               const std::vector<Vec3>& v, double drum_position, double drum_velocity) {
  std::vector<double> q(grid.bins, 0.0);
  const bool lab = frame == FlowFrame::lab;
  const double half = grid.lx / 2.0, dz = lab ? drum_position : 0.0, dv = lab ? drum_velocity : 0.0;
  for (size_t i = 0; i < x.size(); ++i) {
    const double z = x[i].z() + dz;
    if (std::abs(x[i].x()) >= half || z < 0.0) continue;
    const auto j = static_cast<long>(z / grid.lz);
    if (j < grid.bins) q[j] += (v[i].z() + dv) / grid.lz;
  }
  return q;
}

FlowRateAccumulator::FlowRateAccumulator(FlowRateGrid grid, FlowFrame frame, double block_time)
    : grid_(grid), frame_(frame), block_time_(block_time), sum_(grid.bins, 0.0), block_sum_(grid.bins, 0.0) {
  if (grid.bins < 1 || !(grid.lx > 0) || !(grid.lz > 0) || !(block_time > 0))
    throw std::invalid_argument("FlowRateAccumulator: bins, lx, lz and block_time must be > 0");
}

void FlowRateAccumulator::add(double t, const std::vector<double>& q) {
  if (static_cast<int>(q.size()) != grid_.bins)
    throw std::invalid_argument("FlowRateAccumulator: a sample has the wrong number of bins");
  if (samples_ == 0) first_time_ = block_start_ = t;
  for (int j = 0; j < grid_.bins; ++j) {
    sum_[j] += q[j];
    block_sum_[j] += q[j];
  }
  ++samples_;
  ++block_samples_;
  last_time_ = t;
  if (t - block_start_ >= block_time_) {
    std::vector<double> m(grid_.bins);
    for (int j = 0; j < grid_.bins; ++j) m[j] = block_sum_[j] / static_cast<double>(block_samples_);
    blocks_.push_back(m);
    block_sum_.assign(grid_.bins, 0.0);
    block_samples_ = 0;
    block_start_ = t;
  }
}

std::vector<double> FlowRateAccumulator::mean() const {
  std::vector<double> m(grid_.bins, 0.0);
  if (samples_ > 0)
    for (int j = 0; j < grid_.bins; ++j) m[j] = sum_[j] / static_cast<double>(samples_);
  return m;
}

FlowRateAccumulator::State FlowRateAccumulator::save() const {
  return {samples_, block_samples_, first_time_, last_time_, block_start_, sum_, block_sum_, blocks_};
}

void FlowRateAccumulator::restore(const State& s) {
  if (s.sum.size() != sum_.size() || s.block_sum.size() != sum_.size())
    throw std::invalid_argument("FlowRateAccumulator: checkpoint has a different number of bins");
  samples_ = s.samples;
  block_samples_ = s.block_samples;
  first_time_ = s.first_time;
  last_time_ = s.last_time;
  block_start_ = s.block_start;
  sum_ = s.sum;
  block_sum_ = s.block_sum;
  blocks_ = s.blocks;
}

WallMapAccumulator::WallMapAccumulator(int theta_bins, int phase_bins)
    : nt_(theta_bins), np_(phase_bins) {
  if (nt_ < 1 || np_ < 1) throw std::invalid_argument("WallMapAccumulator: bins must be >= 1");
  fn_.assign(static_cast<size_t>(nt_) * np_, 0.0);
  ft_ = count_ = slip_ = sliding_ = sliding_fn_ = slip_count_ = fn_;
  phase_samples_.assign(np_, 0.0);
}

void WallMapAccumulator::add(double phase, const std::vector<WallContact>& contacts) {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  const int p = std::min(np_ - 1, static_cast<int>(phase / two_pi * np_));
  phase_samples_[p] += 1.0;
  for (const auto& c : contacts) {
    const int t = std::clamp(static_cast<int>((c.theta + std::numbers::pi) / two_pi * nt_), 0, nt_ - 1);
    const size_t k = static_cast<size_t>(t) * np_ + p;
    fn_[k] += c.fn;
    ft_[k] += c.ftau;
    count_[k] += 1.0;
    slip_[k] += c.slip;
    sliding_[k] += c.sliding ? 1.0 : 0.0;
    if (c.sliding) sliding_fn_[k] += c.slip > 0 ? c.fn : c.slip < 0 ? -c.fn : 0.0;
    slip_count_[k] += 1.0;
  }
  ++samples_;
}

void WallMapAccumulator::restore(long samples, std::vector<double> fn, std::vector<double> ft,
                                 std::vector<double> count, std::vector<double> phase_samples, SlipSums slip) {
  if (slip.slip.empty() && slip.sliding.empty() && slip.sliding_signed_fn.empty() && slip.count.empty())
    slip.slip = slip.sliding = slip.sliding_signed_fn = slip.count = std::vector<double>(fn_.size(), 0.0);
  if (fn.size() != fn_.size() || ft.size() != fn_.size() || count.size() != fn_.size() ||
      phase_samples.size() != phase_samples_.size() || slip.slip.size() != fn_.size() ||
      slip.sliding.size() != fn_.size() || slip.sliding_signed_fn.size() != fn_.size() || slip.count.size() != fn_.size())
    throw std::invalid_argument("WallMapAccumulator: checkpoint has a different number of bins");
  slip_ = std::move(slip.slip);
  sliding_ = std::move(slip.sliding);
  sliding_fn_ = std::move(slip.sliding_signed_fn);
  slip_count_ = std::move(slip.count);
  samples_ = samples;
  fn_ = std::move(fn);
  ft_ = std::move(ft);
  count_ = std::move(count);
  phase_samples_ = std::move(phase_samples);
}

bool WallDriveBlock::empty() const {
  return std::all_of(steps.begin(), steps.end(), [](double n) { return n == 0.0; });
}

WallDriveAccumulator::WallDriveAccumulator(int phase_bins, double block_time, double g)
    : np_(phase_bins), block_time_(block_time), g_(g), open_(phase_bins) {
  if (np_ < 1 || !(block_time > 0) || !(g > 0))
    throw std::invalid_argument("WallDriveAccumulator: phase_bins, block_time and g must be > 0");
}

void WallDriveAccumulator::add(double time, double phase, const std::vector<WallContact>& contacts,
                               const std::vector<double>& mass) {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  const int p = std::clamp(static_cast<int>(phase / two_pi * np_), 0, np_ - 1);
  if (open_.empty()) open_.t_start = time;
  open_.t_end = time;
  open_.steps[p] += 1.0;
  for (const auto& c : contacts) {
    if (!(c.theta >= 0.0 && c.theta < std::numbers::pi)) continue;  // right half only
    open_.contacts[p] += 1.0;
    open_.friction[p] += c.ftau / (mass.at(static_cast<size_t>(c.grain)) * g_);
    open_.gravity[p] -= std::sin(c.theta);
  }
  if (time - open_.t_start >= block_time_) {
    blocks_.push_back(std::move(open_));
    open_ = WallDriveBlock(np_);
  }
}

void WallDriveAccumulator::restore(std::vector<WallDriveBlock> blocks, WallDriveBlock open) {
  auto fits = [&](const WallDriveBlock& b) {
    const size_t n = static_cast<size_t>(np_);
    return b.steps.size() == n && b.contacts.size() == n && b.friction.size() == n && b.gravity.size() == n;
  };
  if (!fits(open) || !std::all_of(blocks.begin(), blocks.end(), fits))
    throw std::invalid_argument("WallDriveAccumulator: checkpoint has a different number of phase bins");
  blocks_ = std::move(blocks);
  open_ = std::move(open);
}

}  // namespace drumseg::sim
