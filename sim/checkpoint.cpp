#include "checkpoint.h"

#include <algorithm>
#include <array>
#include <stdexcept>

#include "hdf5_io.h"
#include "trajectory_layout.h"

namespace drumseg::sim {

namespace {

using H5::PredType;
using namespace hdf5;
namespace names = layout::checkpoint;

std::vector<double> flatten(const std::vector<std::vector<double>>& rows) {
  std::vector<double> out;
  for (const auto& r : rows) out.insert(out.end(), r.begin(), r.end());
  return out;
}

std::vector<Vec3> to_vec3(const std::vector<double>& flat) {
  std::vector<Vec3> v(flat.size() / 3);
  for (size_t i = 0; i < v.size(); ++i) v[i] = Vec3(flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]);
  return v;
}

// Checkpoint dataset names of one flow-rate accumulator: flow_<estimator>_*.
std::string flow_key(const FlowRateAccumulator& a, const char* what) {
  std::string name = estimator_name(a.frame());
  std::replace(name.begin(), name.end(), '-', '_');
  return names::kFlowPrefix + name + "_" + what;
}

// A wall-drive block as one row: t_start, t_end, steps, contacts, friction, gravity.
std::vector<double> drive_row(const WallDriveBlock& b) {
  std::vector<double> row{b.t_start, b.t_end};
  for (const auto* v : {&b.steps, &b.contacts, &b.friction, &b.gravity}) row.insert(row.end(), v->begin(), v->end());
  return row;
}

std::vector<WallDriveBlock> drive_blocks_of(const std::vector<double>& flat, int np) {
  const size_t n = static_cast<size_t>(np), width = 4 * n + 2;
  std::vector<WallDriveBlock> out;
  for (size_t k = 0; k + width <= flat.size(); k += width) {
    WallDriveBlock b(np);
    b.t_start = flat[k];
    b.t_end = flat[k + 1];
    auto* cols = &flat[k + 2];
    for (auto* v : {&b.steps, &b.contacts, &b.friction, &b.gravity}) {
      v->assign(cols, cols + n);
      cols += n;
    }
    out.push_back(std::move(b));
  }
  return out;
}

void write_drive_state(H5::Group& g, const WallDriveAccumulator& d) {
  std::vector<double> flat;
  for (const auto& b : d.blocks()) {
    const auto row = drive_row(b);
    flat.insert(flat.end(), row.begin(), row.end());
  }
  const hsize_t width = 4 * static_cast<hsize_t>(d.phase_bins()) + 2;
  put_doubles(g, names::kDriveBlocks, flat, width);
  put_doubles(g, names::kDriveOpen, drive_row(d.open_block()), width);
}

// A checkpoint written before the drive was accumulated leaves it empty: its
// blocks then start at the resume (analysis reads their times).
void read_drive_state(const H5::Group& g, WallDriveAccumulator& d) {
  if (!g.nameExists(names::kDriveOpen)) return;
  auto open = drive_blocks_of(get_doubles(g, names::kDriveOpen), d.phase_bins());
  if (open.size() != 1) throw std::runtime_error("checkpoint: drive_open does not match the phase bins");
  d.restore(drive_blocks_of(get_doubles(g, names::kDriveBlocks), d.phase_bins()), std::move(open.front()));
}

void write_flow_state(H5::Group& g, const FlowRateAccumulator& a) {
  const auto f = a.save();
  const hsize_t bins = static_cast<hsize_t>(a.grid().bins);
  put_doubles(g, flow_key(a, names::kFlowSum), f.sum);
  put_doubles(g, flow_key(a, names::kFlowBlockSum), f.block_sum);
  put_doubles(g, flow_key(a, names::kFlowBlocks), flatten(f.blocks), bins);
  put_doubles(g, flow_key(a, names::kFlowScalars), {static_cast<double>(f.samples), static_cast<double>(f.block_samples),
                                          f.first_time, f.last_time, f.block_start});
}

void read_flow_state(const H5::Group& g, FlowRateAccumulator& a) {
  const auto sc = get_doubles(g, flow_key(a, names::kFlowScalars));
  if (sc.size() != 5) throw std::runtime_error("checkpoint: bad " + flow_key(a, names::kFlowScalars));
  FlowRateAccumulator::State f;
  f.samples = static_cast<long>(sc[0]);
  f.block_samples = static_cast<long>(sc[1]);
  f.first_time = sc[2];
  f.last_time = sc[3];
  f.block_start = sc[4];
  f.sum = get_doubles(g, flow_key(a, names::kFlowSum));
  f.block_sum = get_doubles(g, flow_key(a, names::kFlowBlockSum));
  const auto flat = get_doubles(g, flow_key(a, names::kFlowBlocks));
  const size_t bins = static_cast<size_t>(a.grid().bins);
  for (size_t k = 0; k + bins <= flat.size(); k += bins) f.blocks.emplace_back(flat.begin() + k, flat.begin() + k + bins);
  a.restore(f);
}

void write_averages(H5::Group& g, const Averages& a) {
  write_flow_state(g, a.flow_lab);
  write_flow_state(g, a.flow_drum);
  put_doubles(g, names::kMapSamples, {static_cast<double>(a.map.samples())});
  // The map's sums deflated: mostly zeros (bins no grain reaches), 0.1 MB
  // each of a state file otherwise.
  put_doubles(g, names::kMapFn, a.map.sum_fn());
  put_doubles(g, names::kMapFtau, a.map.sum_ftau());
  put_doubles(g, names::kMapCount, a.map.count());
  put_doubles(g, names::kMapPhaseSamples, a.map.phase_samples());
  put_doubles(g, names::kMapSlip, a.map.sum_slip());
  put_doubles(g, names::kMapSliding, a.map.sliding());
  put_doubles(g, names::kMapSlidingSignedFn, a.map.sliding_signed_fn());
  put_doubles(g, names::kMapSlipCount, a.map.slip_count());
  write_drive_state(g, a.drive);
}

void read_averages(const H5::Group& g, Averages& a, const std::string& path) {
  if (!g.nameExists(flow_key(a.flow_lab, names::kFlowScalars)))
    throw std::runtime_error(path + ": the checkpoint was written by an older drumseg (format 1, one mixed-frame "
                                    "flow-rate accumulator) and cannot be resumed by this version; start the run again");
  read_flow_state(g, a.flow_lab);
  read_flow_state(g, a.flow_drum);
  const auto samples = get_doubles(g, names::kMapSamples);
  if (samples.size() != 1) throw std::runtime_error("checkpoint: bad map_samples");
  // A format-2 checkpoint has no slip sums: they start from the resume.
  WallMapAccumulator::SlipSums slip;
  if (g.nameExists(names::kMapSlip))
    slip = {get_doubles(g, names::kMapSlip), get_doubles(g, names::kMapSliding),
            get_doubles(g, names::kMapSlidingSignedFn), get_doubles(g, names::kMapSlipCount)};
  a.map.restore(static_cast<long>(samples[0]), get_doubles(g, names::kMapFn), get_doubles(g, names::kMapFtau),
                get_doubles(g, names::kMapCount), get_doubles(g, names::kMapPhaseSamples), std::move(slip));
  read_drive_state(g, a.drive);
}

// The vectors of a DynamicState (const or not) in layout::checkpoint::kVectors order.
template <class State>
auto vectors_of(State& s) {
  return std::array{&s.x, &s.v, &s.w, &s.f, &s.torque, &s.wall_spring, &s.neighbors.spring, &s.neighbors.x_ref};
}
static_assert(std::size(names::kVectors) == 8);

void write_state(H5::Group& g, const DynamicState& s) {
  const auto vectors = vectors_of(s);
  for (size_t k = 0; k < vectors.size(); ++k)
    write_resizable(g, names::kVectors[k], vectors[k]->data(), vectors[k]->size(), 3, PredType::IEEE_F64LE,
                    PredType::NATIVE_DOUBLE, true);
  auto put_ints = [&](const char* name, const std::vector<int>& v) {
    write_resizable(g, name, v.data(), v.size(), 1, PredType::STD_I32LE, PredType::NATIVE_INT, true);
  };
  put_ints(names::kSpecies, s.species);
  write_resizable(g, names::kRadius, s.radius.data(), s.radius.size(), 1, PredType::IEEE_F64LE,
                  PredType::NATIVE_DOUBLE, true);
  put_ints(names::kNeighborOffset, s.neighbors.offset);
  put_ints(names::kNeighborPartner, s.neighbors.partner);
  // Always written: a slot is rewritten in place, and an order left from an
  // earlier checkpoint would not fit this one.
  std::vector<int> order = s.order;
  if (order.empty())
    for (int k = 0; k < static_cast<int>(s.x.size()); ++k) order.push_back(k);
  put_ints(names::kGrainOrder, order);
  set_attr(g, names::kSortedStep, s.sorted_step, PredType::NATIVE_LONG);
}

DynamicState read_state(const H5::Group& g) {
  DynamicState s;
  s.step = get_attr<long>(g, names::kStep, PredType::NATIVE_LONG);
  s.time = get_attr<double>(g, names::kTime, PredType::NATIVE_DOUBLE);
  s.vibrating = get_attr<int>(g, names::kVibrating, PredType::NATIVE_INT) != 0;
  s.species = read_all<int>(g.openDataSet(names::kSpecies), PredType::NATIVE_INT);
  if (g.nameExists(names::kRadius)) s.radius = read_all<double>(g.openDataSet(names::kRadius), PredType::NATIVE_DOUBLE);
  const auto vectors = vectors_of(s);
  for (size_t k = 0; k < vectors.size(); ++k)
    *vectors[k] = to_vec3(read_all<double>(g.openDataSet(names::kVectors[k]), PredType::NATIVE_DOUBLE));
  s.neighbors.offset = read_all<int>(g.openDataSet(names::kNeighborOffset), PredType::NATIVE_INT);
  s.neighbors.partner = read_all<int>(g.openDataSet(names::kNeighborPartner), PredType::NATIVE_INT);
  if (g.nameExists(names::kGrainOrder)) s.order = read_all<int>(g.openDataSet(names::kGrainOrder), PredType::NATIVE_INT);
  if (g.attrExists(names::kSortedStep)) s.sorted_step = get_attr<long>(g, names::kSortedStep, PredType::NATIVE_LONG);
  return s;
}

// The sequence number of the newest valid slot.
long newest_slot(const H5::H5File& f, const std::string& path) {
  const long best = newest_checkpoint_slot(f).second;
  if (best < 0) throw std::runtime_error(path + ": no checkpoint is complete");
  return best;
}

}  // namespace

void write_checkpoint_slot(H5::H5File& f, long seq, const DynamicState& s, const Averages& averages,
                           OutputMark mark, const std::map<std::string, std::string>& parameters) {
  H5::Group g = ensure_group(f, checkpoint_slot_name(seq));
  set_attr(g, names::kSeq, -1L, PredType::NATIVE_LONG);  // invalid while being written
  f.flush(H5F_SCOPE_GLOBAL);
  write_state(g, s);
  write_averages(g, averages);
  set_attr(g, names::kStep, s.step, PredType::NATIVE_LONG);
  set_attr(g, names::kTime, s.time, PredType::NATIVE_DOUBLE);
  set_attr(g, names::kVibrating, s.vibrating ? 1 : 0, PredType::NATIVE_INT);
  set_attr(g, names::kFrames, mark.frames, PredType::NATIVE_LONG);
  set_attr(g, names::kWallRows, mark.wall_rows, PredType::NATIVE_LONG);
  put_string_map(g, names::kParameters, parameters);
  f.flush(H5F_SCOPE_GLOBAL);
  seal_checkpoint_slot(g, seq);
  f.flush(H5F_SCOPE_GLOBAL);
}

Checkpoint read_newest_checkpoint(const H5::H5File& f, const std::string& path, Averages* averages) {
  Checkpoint c;
  c.seq = newest_slot(f, path);
  const H5::Group g = f.openGroup(checkpoint_slot_name(c.seq));
  c.state = read_state(g);
  if (averages) read_averages(g, *averages, path);
  c.mark.frames = get_attr<long>(g, names::kFrames, PredType::NATIVE_LONG);
  c.mark.wall_rows = get_attr<long>(g, names::kWallRows, PredType::NATIVE_LONG);
  if (g.nameExists(names::kParameters)) c.parameters = get_string_map(g, names::kParameters);
  return c;
}

double checkpoint_time(const std::string& path) {
  return with_hdf5_errors(path, [&] {
    H5::H5File f(path, H5F_ACC_RDONLY);
    return get_attr<double>(f.openGroup(checkpoint_slot_name(newest_slot(f, path))), names::kTime, PredType::NATIVE_DOUBLE);
  });
}

DynamicState read_checkpoint_state(const std::string& path) {
  return with_hdf5_errors(path, [&] {
    H5::H5File f(path, H5F_ACC_RDONLY);
    return read_newest_checkpoint(f, path).state;
  });
}

}  // namespace drumseg::sim
