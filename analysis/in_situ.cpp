#include "in_situ.h"

#include <H5Cpp.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "flow_units.h"
#include "sim/hdf5_io.h"
#include "sim/trajectory_layout.h"

namespace drumseg::analysis {

namespace layout = drumseg::sim::layout;
using H5::PredType;

namespace {

std::vector<double> read_doubles(const H5::Group& g, const char* name, std::vector<hsize_t>& dims) {
  const H5::DataSet ds = g.openDataSet(name);
  const H5::DataSpace s = ds.getSpace();
  dims.assign(static_cast<size_t>(s.getSimpleExtentNdims()), 0);
  s.getSimpleExtentDims(dims.data());
  hsize_t total = 1;
  for (const auto d : dims) total *= d;
  std::vector<double> out(total);
  if (total > 0) ds.read(out.data(), PredType::NATIVE_DOUBLE);
  return out;
}

template <class T>
T attribute(const H5::Group& g, const char* name, const H5::DataType& type) {
  T v{};
  if (g.attrExists(name)) g.openAttribute(name).read(type, &v);
  return v;
}

template <class F>
auto guarded(const std::string& path, F&& f) {
  try {
    sim::hdf5::record_errors();
    return f();
  } catch (const H5::Exception& e) {
    throw std::runtime_error(path + ": in-situ averages: " + sim::hdf5::error_text(e));
  }
}

const char* group_of(FlowEstimator e) {
  switch (e) {
    case FlowEstimator::eulerian_lab: return layout::kFlowRateLab;
    case FlowEstimator::eulerian_drum: return layout::kFlowRateDrum;
    case FlowEstimator::transport:
    case FlowEstimator::period_mean_eulerian: break;
  }
  throw std::invalid_argument("in-situ flow rates are Eulerian only (eulerian-lab, eulerian-drum)");
}

}  // namespace

bool has_legacy_in_situ_flow_rate(const std::string& path) {
  return guarded(path, [&] {
    H5::H5File f(path, H5F_ACC_RDONLY);
    return f.nameExists(layout::kLegacyFlowRate);
  });
}

std::optional<InSituFlowRecord> read_in_situ_flow_record(const std::string& path, FlowEstimator estimator) {
  const char* group = group_of(estimator);
  return guarded(path, [&]() -> std::optional<InSituFlowRecord> {
    H5::H5File f(path, H5F_ACC_RDONLY);
    if (!f.nameExists(group)) return std::nullopt;
    H5::Group g = f.openGroup(group);
    if (!g.nameExists(layout::kFlowMean)) return std::nullopt;
    InSituFlowRecord r;
    r.samples = attribute<long>(g, layout::kSamplesAttr, PredType::NATIVE_LONG);
    if (r.samples <= 0) return std::nullopt;
    std::vector<hsize_t> dims;
    r.mean = read_doubles(g, layout::kFlowMean, dims);
    r.first_time = attribute<double>(g, layout::kFirstTimeAttr, PredType::NATIVE_DOUBLE);
    r.last_time = attribute<double>(g, layout::kLastTimeAttr, PredType::NATIVE_DOUBLE);
    r.block_time = attribute<double>(g, layout::kBlockTimeAttr, PredType::NATIVE_DOUBLE);
    const size_t bins = r.mean.size();
    if (g.nameExists(layout::kFlowBlockMeans)) {
      const std::vector<double> flat = read_doubles(g, layout::kFlowBlockMeans, dims);
      for (size_t k = 0; bins > 0 && k + bins <= flat.size(); k += bins)
        r.blocks.emplace_back(flat.begin() + static_cast<long>(k), flat.begin() + static_cast<long>(k + bins));
    }
    return r;
  });
}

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
  const std::optional<InSituFlowRecord> record = read_in_situ_flow_record(path, estimator);
  if (!record) return std::nullopt;
  return in_situ_flow_rate(*record, from_time, min_blocks);
}

std::optional<InSituWallMapRecord> read_in_situ_wall_map_record(const std::string& path) {
  return guarded(path, [&]() -> std::optional<InSituWallMapRecord> {
    H5::H5File f(path, H5F_ACC_RDONLY);
    if (!f.nameExists(layout::kWallMap)) return std::nullopt;
    H5::Group grp = f.openGroup(layout::kWallMap);
    InSituWallMapRecord m;
    m.samples = attribute<long>(grp, layout::kSamplesAttr, PredType::NATIVE_LONG);
    if (m.samples <= 0 || !grp.nameExists("count")) return std::nullopt;
    std::vector<hsize_t> dims;
    m.count = read_doubles(grp, "count", dims);
    if (dims.size() != 2) throw std::runtime_error(path + ": " + layout::kWallMap + "/count is not [theta][phase]");
    m.theta_bins = static_cast<int>(dims[0]);
    m.phase_bins = static_cast<int>(dims[1]);
    std::vector<hsize_t> d2;
    m.sum_fn = read_doubles(grp, "sum_fn", d2);
    m.sum_ftau = read_doubles(grp, "sum_ftau", d2);
    if (m.sum_fn.size() != m.count.size() || m.sum_ftau.size() != m.count.size())
      throw std::runtime_error(path + ": " + layout::kWallMap + " sums and counts differ in shape");
    if (grp.nameExists("slip_count")) {
      m.sum_slip = read_doubles(grp, "sum_slip", d2);
      m.sliding = read_doubles(grp, "sliding", d2);
      m.sliding_signed_fn = read_doubles(grp, "sliding_signed_fn", d2);
      m.slip_count = read_doubles(grp, "slip_count", d2);
      if (m.sum_slip.size() != m.count.size() || m.sliding.size() != m.count.size() ||
          m.sliding_signed_fn.size() != m.count.size() || m.slip_count.size() != m.count.size())
        throw std::runtime_error(path + ": " + layout::kWallMap + " slip sums and counts differ in shape");
    }
    const char* span = f.nameExists(layout::kFlowRateLab) ? layout::kFlowRateLab : layout::kLegacyFlowRate;
    if (f.nameExists(span)) {  // the wall map is sampled with the flow rates
      H5::Group flow = f.openGroup(span);
      m.t_first = attribute<double>(flow, layout::kFirstTimeAttr, PredType::NATIVE_DOUBLE);
      m.t_last = attribute<double>(flow, layout::kLastTimeAttr, PredType::NATIVE_DOUBLE);
    }
    return m;
  });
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
  const std::optional<InSituWallMapRecord> record = read_in_situ_wall_map_record(path);
  if (!record) return std::nullopt;
  return wall_force_map_of(*record, frequency, mean_mass, g);
}

std::optional<WallDriveSeries> read_in_situ_wall_drive(const std::string& path) {
  return guarded(path, [&]() -> std::optional<WallDriveSeries> {
    H5::H5File f(path, H5F_ACC_RDONLY);
    if (!f.nameExists(layout::kWallDrive)) return std::nullopt;
    H5::Group g = f.openGroup(layout::kWallDrive);
    WallDriveSeries s;
    s.source = "in-situ";
    s.phase_bins = attribute<int>(g, "phase_bins", PredType::NATIVE_INT);
    s.block_time = attribute<double>(g, layout::kBlockTimeAttr, PredType::NATIVE_DOUBLE);
    s.g = attribute<double>(g, "g", PredType::NATIVE_DOUBLE);
    std::vector<hsize_t> dims;
    const auto t0 = read_doubles(g, "t_start", dims);
    const auto t1 = read_doubles(g, "t_end", dims);
    const char* names[] = {"steps", "contacts", "friction", "gravity"};
    std::vector<double> cols[4];
    for (int c = 0; c < 4; ++c) {
      cols[c] = read_doubles(g, names[c], dims);
      if (s.phase_bins < 1 || t1.size() != t0.size() || cols[c].size() != t0.size() * static_cast<size_t>(s.phase_bins))
        throw std::runtime_error(path + ": " + layout::kWallDrive + "/" + names[c] + " is not [" +
                                 std::to_string(t0.size()) + " blocks][" + std::to_string(s.phase_bins) +
                                 " phase bins]");
    }
    if (t0.empty()) return std::nullopt;
    const size_t np = static_cast<size_t>(s.phase_bins);
    for (size_t b = 0; b < t0.size(); ++b) {
      sim::WallDriveBlock block(s.phase_bins);
      block.t_start = t0[b];
      block.t_end = t1[b];
      std::vector<double>* dest[] = {&block.steps, &block.contacts, &block.friction, &block.gravity};
      for (int c = 0; c < 4; ++c) dest[c]->assign(cols[c].begin() + b * np, cols[c].begin() + (b + 1) * np);
      s.blocks.push_back(std::move(block));
    }
    return s;
  });
}

}  // namespace drumseg::analysis
