#include "flow_rate.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "flow_units.h"

namespace drumseg::analysis {

const char* to_string(FlowEstimator e) {
  switch (e) {
    case FlowEstimator::transport: return "transport";
    case FlowEstimator::eulerian_lab: return "eulerian-lab";
    case FlowEstimator::eulerian_drum: return "eulerian-drum";
    case FlowEstimator::period_mean_eulerian: return "period-mean-eulerian";
  }
  return "?";
}

std::optional<FlowEstimator> flow_estimator_from(const std::string& name) {
  for (const FlowEstimator e : kFlowEstimators)
    if (name == to_string(e)) return e;
  return std::nullopt;
}

void validate(const FlowRegions& r) {
  if (r.count < 1 || r.count > 100000) throw std::invalid_argument("flow regions: count must be in [1, 100000]");
  if (!(r.half_width > 0) || !(r.height > 0) || !(r.y_max > r.y_min))
    throw std::invalid_argument("flow regions: need half_width > 0, height > 0 and y_max > y_min");
}

namespace {
// Q_z,j of grains at heights z with velocities vz (the one frame-of-reference
// loop of both estimators), counts per box when asked.
long box_rates(const FlowRegions& r, const std::vector<double>& x, const std::vector<double>& y,
               const std::vector<double>& z, double z_shift, const std::vector<double>& vz, std::vector<double>& q,
               std::vector<double>* counts) {
  q.assign(static_cast<size_t>(r.count), 0.0);
  if (counts) counts->assign(static_cast<size_t>(r.count), 0.0);
  long inside = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    const int j = flow_region_index(r, x[i], y[i], z[i] + z_shift);
    if (j < 0) continue;
    q[static_cast<size_t>(j)] += vz[i];
    if (counts) (*counts)[static_cast<size_t>(j)] += 1;
    ++inside;
  }
  const double inv = 1.0 / r.height;
  for (double& v : q) v *= inv;
  return inside;
}
}  // namespace

long local_flow_rates(const FlowRegions& r, const std::vector<double>& x, const std::vector<double>& y,
                      const std::vector<double>& z, const std::vector<double>& vz, std::vector<double>& q,
                      std::vector<double>* counts) {
  const size_t n = x.size();
  if (y.size() != n || z.size() != n || vz.size() != n)
    throw std::invalid_argument("local_flow_rates: x, y, z and vz differ in length");
  return box_rates(r, x, y, z, 0.0, vz, q, counts);
}

long local_flow_rates(const FlowRegions& r, FlowEstimator e, const io::Frame& fr, std::vector<double>& q,
                      std::vector<double>* counts) {
  if (e == FlowEstimator::transport || e == FlowEstimator::period_mean_eulerian)
    throw std::invalid_argument(std::string("local_flow_rates: ") + to_string(e) + " has no per-frame flow rates");
  if (e == FlowEstimator::eulerian_drum) return local_flow_rates(r, fr.x, fr.y, fr.z, fr.vz, q, counts);
  if (fr.vz_lab.size() != fr.size()) throw std::invalid_argument("local_flow_rates: frame without lab velocities");
  return box_rates(r, fr.x, fr.y, fr.z, fr.drum_position, fr.vz_lab, q, counts);
}

double block_standard_error(const std::vector<double>& series, int blocks) {
  const long n = static_cast<long>(series.size());
  if (blocks > n) blocks = static_cast<int>(n);
  if (n < 2 || blocks < 2) return std::numeric_limits<double>::infinity();
  std::vector<double> means(static_cast<size_t>(blocks), 0.0);
  const long base = n / blocks, extra = n % blocks;
  long at = 0;
  for (int b = 0; b < blocks; ++b) {
    const long len = base + (b >= blocks - extra ? 1 : 0);
    double s = 0;
    for (long k = 0; k < len; ++k) s += series[static_cast<size_t>(at + k)];
    means[static_cast<size_t>(b)] = s / static_cast<double>(len);
    at += len;
  }
  double mean = 0;
  for (const double m : means) mean += m;
  mean /= blocks;
  double var = 0;
  for (const double m : means) var += (m - mean) * (m - mean);
  var /= (blocks - 1);
  return std::sqrt(var / blocks);
}

void set_error(FlowRateEstimate& e, const BlockingError& b) {
  e.q_bar = with_error(e.q_bar.value, b);
  e.block_length = b.block_length;
}

void split_signs(FlowRateEstimate& e) {
  e.q_plus = e.q_minus = 0.0;
  for (const double v : e.mean) (v > 0 ? e.q_plus : e.q_minus) += v;
  e.q_bar.value = e.q_plus + e.q_minus;
}

Estimate difference(const FlowRateEstimate& a, const FlowRateEstimate& b) {
  return {a.q_bar.value - b.q_bar.value, std::hypot(a.q_bar.std_error, b.q_bar.std_error)};
}

FlowRateAverage::FlowRateAverage(int regions)
    : sum_(static_cast<size_t>(regions), 0.0), count_sum_(static_cast<size_t>(regions), 0.0) {}

void FlowRateAverage::add(const std::vector<double>& q, const std::vector<double>& counts, double time) {
  if (q.size() != sum_.size() || counts.size() != sum_.size())
    throw std::invalid_argument("FlowRateAverage: wrong number of subregions");
  for (size_t j = 0; j < q.size(); ++j) {
    sum_[j] += q[j];
    count_sum_[j] += counts[j];
  }
  rows_.insert(rows_.end(), q.begin(), q.end());
  if (rows_.size() == q.size()) first_time_ = time;
  last_time_ = time;
}

namespace {
// The estimate from per-subregion sums of the rates and the grain counts
// and the per-sample rates `rows` (samples x boxes, spanning first..last
// seconds).
FlowRateEstimate estimate_from(const std::vector<double>& sum, const std::vector<double>& count_sum,
                               const std::vector<double>& rows, double first, double last, int min_blocks,
                               int base_block) {
  FlowRateEstimate e;
  const size_t boxes = sum.size();
  e.samples = boxes > 0 ? static_cast<long>(rows.size() / boxes) : 0;
  e.mean.assign(boxes, 0.0);
  e.box_grains.assign(boxes, 0.0);
  std::vector<double> total(static_cast<size_t>(e.samples), 0.0);
  for (size_t s = 0; s < total.size(); ++s)
    for (size_t j = 0; j < boxes; ++j) total[s] += rows[s * boxes + j];
  if (e.samples > 0) {
    for (size_t j = 0; j < boxes; ++j) {
      e.mean[j] = sum[j] / static_cast<double>(e.samples);
      e.box_grains[j] = count_sum[j] / static_cast<double>(e.samples);
      e.column_grains += e.box_grains[j];
    }
  }
  split_signs(e);
  BlockingOptions o;
  o.min_blocks = min_blocks;
  o.base_block = base_block;
  if (e.samples > 1 && last > first) o.spacing = (last - first) / static_cast<double>(e.samples - 1);
  set_error(e, blocking_error(total, o));
  e.box_mean = box_mean_reading(rows, e.box_grains, o);
  return e;
}
}  // namespace

FlowRateEstimate FlowRateAverage::result(int min_blocks, int base_block) const {
  return estimate_from(sum_, count_sum_, rows_, first_time_, last_time_, min_blocks, base_block);
}

StroboscopicFlowRate::StroboscopicFlowRate(const FlowRegions& regions, double frequency,
                                           const StroboscopicOptions& options)
    : regions_(regions), frequency_(frequency), options_(options),
      sum_(static_cast<size_t>(regions.count), 0.0), count_sum_(sum_), pair_q_(sum_), pair_count_(sum_) {
  validate(regions);
  validate_stroboscopic(frequency, options, "StroboscopicFlowRate");
}

void StroboscopicFlowRate::add(const io::Frame& fr) {
  const size_t n = fr.size();
  const Kept* partner = stroboscopic_partner(kept_, fr.time, fr.phase, frequency_, options_);
  if (partner && partner->z.size() == n) {
    std::fill(pair_q_.begin(), pair_q_.end(), 0.0);
    std::fill(pair_count_.begin(), pair_count_.end(), 0.0);
    for (size_t i = 0; i < n; ++i) {
      const int j = partner->box[i];
      if (j < 0) continue;
      pair_q_[static_cast<size_t>(j)] += fr.z[i] - partner->z[i];
      pair_count_[static_cast<size_t>(j)] += 1;
    }
    const double scale = 1.0 / ((fr.time - partner->time) * regions_.height);
    for (size_t j = 0; j < pair_q_.size(); ++j) {
      pair_q_[j] *= scale;
      sum_[j] += pair_q_[j];
      count_sum_[j] += pair_count_[j];
    }
    rows_.insert(rows_.end(), pair_q_.begin(), pair_q_.end());
    if (rows_.size() == pair_q_.size()) first_time_ = fr.time;
    last_time_ = fr.time;
  }
  Kept& k = next_kept(kept_, options_.history);
  k.time = fr.time;
  k.phase = fr.phase;
  k.z.assign(fr.z.begin(), fr.z.end());
  k.box.resize(n);
  for (size_t i = 0; i < n; ++i) k.box[i] = flow_region_index(regions_, fr.x[i], fr.y[i], fr.z[i]);
}

FlowRateEstimate StroboscopicFlowRate::result(int min_blocks) const {
  return estimate_from(sum_, count_sum_, rows_, first_time_, last_time_, min_blocks, 1);
}

}  // namespace drumseg::analysis
