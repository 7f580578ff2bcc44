#include "in_situ.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "flow_units.h"

namespace drumseg::analysis {

namespace {

io::InSituFrame frame_of(FlowEstimator e) {
  switch (e) {
    case FlowEstimator::eulerian_lab: return io::InSituFrame::lab;
    case FlowEstimator::eulerian_drum: return io::InSituFrame::drum;
    case FlowEstimator::transport:
    case FlowEstimator::period_mean_eulerian: break;
  }
  throw std::invalid_argument("in-situ flow rates are Eulerian only (eulerian-lab, eulerian-drum)");
}

}  // namespace

std::optional<InSituFlowRate> in_situ_flow_rate(const InSituFlowRecord& record, double from_time, int min_blocks) {
  InSituFlowRate r;
  r.estimate.mean = record.mean;
  r.estimate.samples = record.samples;
  r.first_time = record.first_time;
  r.last_time = record.last_time;
  r.block_time = record.block_time;
  const std::vector<std::vector<double>>& blocks = record.blocks;
  const size_t bins = r.estimate.mean.size();
  // Block k starts at first_time + k block_time (each block closes at the
  // first sample past block_time, so later ones start up to one sampling
  // interval late: negligible for choosing blocks after a time).
  size_t skip = 0;
  if (from_time > r.first_time && r.block_time > 0) {
    while (skip < blocks.size() && r.first_time + static_cast<double>(skip) * r.block_time < from_time - 1e-9) ++skip;
    if (skip == blocks.size()) return std::nullopt;  // no whole block after from_time
    // The mean over the kept blocks (equal lengths) replaces the run's mean.
    const long kept = static_cast<long>(blocks.size() - skip);
    std::fill(r.estimate.mean.begin(), r.estimate.mean.end(), 0.0);
    for (size_t k = skip; k < blocks.size(); ++k)
      for (size_t j = 0; j < bins; ++j) r.estimate.mean[j] += blocks[k][j] / static_cast<double>(kept);
    r.estimate.samples = record.samples * kept / static_cast<long>(blocks.size());
    r.first_time += static_cast<double>(skip) * r.block_time;
    r.last_time = r.first_time + static_cast<double>(kept) * r.block_time;
  }
  split_signs(r.estimate);
  std::vector<double> totals;
  for (size_t k = skip; k < blocks.size(); ++k) {
    double sum = 0;
    for (const double v : blocks[k]) sum += v;
    totals.push_back(sum);
    r.rows.insert(r.rows.end(), blocks[k].begin(), blocks[k].end());
  }
  r.blocks = static_cast<long>(totals.size());
  BlockingOptions o;
  o.min_blocks = min_blocks;
  if (r.block_time > 0) o.spacing = r.block_time;
  set_error(r.estimate, blocking_error(totals, o));
  return r;
}

void set_box_grains(InSituFlowRate& r, const std::vector<double>& box_grains, int min_blocks) {
  r.estimate.box_grains = box_grains;
  r.estimate.column_grains = 0;
  for (const double n : box_grains) r.estimate.column_grains += n;
  BlockingOptions o;
  o.min_blocks = min_blocks;
  if (r.block_time > 0) o.spacing = r.block_time;
  r.estimate.box_mean = box_mean_reading(r.rows, box_grains, o);
}

std::optional<InSituFlowRate> read_in_situ_flow_rate(const std::string& path, FlowEstimator estimator,
                                                     double from_time, int min_blocks) {
  const std::optional<InSituFlowRecord> record = io::read_in_situ_flow_record(path, frame_of(estimator));
  if (!record) return std::nullopt;
  return in_situ_flow_rate(*record, from_time, min_blocks);
}

WallForceMap wall_force_map_of(const InSituWallMapRecord& r, double frequency, double mean_mass, double g) {
  WallForceMap m = make_wall_force_map(r.theta_bins, r.phase_bins, frequency);
  m.g = g;
  m.samples = r.samples;
  const size_t np = static_cast<size_t>(r.phase_bins);
  for (size_t k = 0; k < r.count.size(); ++k) {
    m.sum_fn[k] = r.sum_fn[k];
    m.sum_ftau[k] = r.sum_ftau[k];
    m.count[k] = std::lround(r.count[k]);
    m.rows += m.count[k];
    const size_t i = k / np;
    m.theta_ftau[i] += r.sum_ftau[k];
    m.theta_ftau_over_mg[i] += r.sum_ftau[k] / (mean_mass * g);
    m.theta_mass[i] += r.count[k] * mean_mass;
    m.theta_count[i] += m.count[k];
  }
  m.t_first = r.t_first;
  m.t_last = r.t_last;
  return m;
}

std::optional<WallForceMap> read_in_situ_wall_map(const std::string& path, double frequency, double mean_mass,
                                                  double g) {
  const std::optional<InSituWallMapRecord> record = io::read_in_situ_wall_map_record(path);
  if (!record) return std::nullopt;
  return wall_force_map_of(*record, frequency, mean_mass, g);
}

}  // namespace drumseg::analysis
