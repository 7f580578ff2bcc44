#include "in_situ_records.h"

#include <H5Cpp.h>

#include <stdexcept>

#include "hdf5_reader.h"
#include "sim/hdf5_io.h"
#include "sim/trajectory_layout.h"

namespace drumseg::io {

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
  try {
    if (total > 0) ds.read(out.data(), PredType::NATIVE_DOUBLE);
  } catch (const H5::Exception& e) {  // named: "HDF5 error in reading /observables/wall_drive/friction: ..."
    throw H5::DataSetIException("reading " + g.getObjName() + "/" + name, e.getDetailMsg());
  }
  return out;
}

template <class T>
T attribute(const H5::Group& g, const char* name, const H5::DataType& type) {
  T v{};
  if (g.attrExists(name)) g.openAttribute(name).read(type, &v);
  return v;
}

// A group of format 5 on carries a digest of its contents. One that fails
// it in a run that did not finish (killed while a checkpoint rewrote the
// group) is read as absent, with a warning: the frames and their own
// estimates are still there. In a finished run it is damage.
bool sealed(const H5::H5File& f, const H5::Group& g, const std::string& path) {
  try {
    sim::hdf5::check_group_seal(g, path, sim::hdf5::file_format(f) >= layout::kFirstFormatWithSeriesDigests);
    return true;
  } catch (const std::runtime_error& e) {
    if (sim::hdf5::file_complete(f)) throw;
    stderr_warnings()(std::string(e.what()) + "; the run did not finish: its in-situ record is left out");
    return false;
  }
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

}  // namespace

bool has_legacy_in_situ_flow_rate(const std::string& path) {
  return guarded(path, [&] {
    H5::H5File f(path, H5F_ACC_RDONLY);
    return f.nameExists(layout::kLegacyFlowRate);
  });
}

std::optional<InSituFlowRecord> read_in_situ_flow_record(const std::string& path, InSituFrame frame) {
  const char* group = frame == InSituFrame::lab ? layout::kFlowRateLab : layout::kFlowRateDrum;
  return guarded(path, [&]() -> std::optional<InSituFlowRecord> {
    H5::H5File f(path, H5F_ACC_RDONLY);
    if (!f.nameExists(group)) return std::nullopt;
    H5::Group g = f.openGroup(group);
    if (!g.nameExists(layout::kFlowMean) || !sealed(f, g, path)) return std::nullopt;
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

std::optional<InSituWallMapRecord> read_in_situ_wall_map_record(const std::string& path) {
  return guarded(path, [&]() -> std::optional<InSituWallMapRecord> {
    H5::H5File f(path, H5F_ACC_RDONLY);
    if (!f.nameExists(layout::kWallMap)) return std::nullopt;
    H5::Group grp = f.openGroup(layout::kWallMap);
    if (!sealed(f, grp, path)) return std::nullopt;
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

std::optional<WallDriveSeries> read_in_situ_wall_drive(const std::string& path) {
  return guarded(path, [&]() -> std::optional<WallDriveSeries> {
    H5::H5File f(path, H5F_ACC_RDONLY);
    if (!f.nameExists(layout::kWallDrive)) return std::nullopt;
    H5::Group g = f.openGroup(layout::kWallDrive);
    if (!sealed(f, g, path)) return std::nullopt;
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

}  // namespace drumseg::io
