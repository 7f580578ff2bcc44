#include "trajectory_writer.h"

#include <filesystem>
#include <optional>
#include <stdexcept>

#include "checkpoint.h"
#include "drumseg_version.h"
#include "frame_digest.h"
#include "hdf5_io.h"
#include "trajectory_layout.h"
#include "xdmf.h"

namespace drumseg::sim {

namespace {

using H5::PredType;
using namespace hdf5;

std::vector<float> to_float(const std::vector<Vec3>& v) {
  std::vector<float> out(3 * v.size());
  for (size_t i = 0; i < v.size(); ++i)
    for (int k = 0; k < 3; ++k) out[3 * i + k] = static_cast<float>(v[i][k]);
  return out;
}

std::vector<double> flatten(const std::vector<std::vector<double>>& rows) {
  std::vector<double> out;
  for (const auto& r : rows) out.insert(out.end(), r.begin(), r.end());
  return out;
}

void write_drive_results(H5::H5File& f, const WallDriveAccumulator& d, bool seal) {
  H5::Group g = ensure_group(f, layout::kWallDrive);
  std::vector<double> t0, t1, steps, contacts, friction, gravity;
  for (const auto& b : d.blocks()) {
    t0.push_back(b.t_start);
    t1.push_back(b.t_end);
    steps.insert(steps.end(), b.steps.begin(), b.steps.end());
    contacts.insert(contacts.end(), b.contacts.begin(), b.contacts.end());
    friction.insert(friction.end(), b.friction.begin(), b.friction.end());
    gravity.insert(gravity.end(), b.gravity.begin(), b.gravity.end());
  }
  const hsize_t np = static_cast<hsize_t>(d.phase_bins());
  put_doubles(g, "t_start", t0);
  put_doubles(g, "t_end", t1);
  put_doubles(g, "steps", steps, np);
  put_doubles(g, "contacts", contacts, np);
  put_doubles(g, "friction", friction, np);
  put_doubles(g, "gravity", gravity, np);
  set_attr(g, "phase_bins", d.phase_bins(), PredType::NATIVE_INT);
  set_attr(g, "block_time", d.block_time(), PredType::NATIVE_DOUBLE);
  set_attr(g, "g", d.g(), PredType::NATIVE_DOUBLE);
  if (seal) seal_group(g);
}

void write_flow_results(H5::H5File& f, const char* group, const FlowRateAccumulator& a, bool seal) {
  H5::Group flow = ensure_group(f, group);
  const hsize_t bins = static_cast<hsize_t>(a.grid().bins);
  set_str_attr(flow, layout::kEstimatorAttr, estimator_name(a.frame()));
  put_doubles(flow, layout::kFlowMean, a.mean());
  put_doubles(flow, layout::kFlowBlockMeans, flatten(a.block_means()), bins);
  set_attr(flow, layout::kSamplesAttr, a.samples(), PredType::NATIVE_LONG);
  set_attr(flow, layout::kFirstTimeAttr, a.first_time(), PredType::NATIVE_DOUBLE);
  set_attr(flow, layout::kLastTimeAttr, a.last_time(), PredType::NATIVE_DOUBLE);
  set_attr(flow, "lx", a.grid().lx, PredType::NATIVE_DOUBLE);
  set_attr(flow, "lz", a.grid().lz, PredType::NATIVE_DOUBLE);
  set_attr(flow, layout::kBlockTimeAttr, a.block_time(), PredType::NATIVE_DOUBLE);
  if (seal) seal_group(flow);
}

// The wall-contact samples' ends and digests up to the checkpoint's rows.
void copy_wall_blocks(const H5::Group& from, H5::Group& to, long wall_rows, const std::string& path) {
  const H5::DataSet ends = from.openDataSet(layout::kWallBlockEnd), digests = from.openDataSet(layout::kWallBlockDigest);
  const hsize_t n = std::min(dims_of(ends).at(0), dims_of(digests).at(0));
  // Read only to count the samples kept; copy_rows reads them again, checked.
  std::vector<int64_t> end(dims_of(ends).at(0));
  if (!end.empty()) ends.read(end.data(), PredType::NATIVE_INT64, H5::DataSpace::ALL, H5::DataSpace::ALL, unchecked());
  // The samples up to the checkpoint's rows; the rows after them may be cut.
  hsize_t kept = 0;
  if (wall_rows > 0) {
    while (kept < n && end[kept] < wall_rows) ++kept;
    if (kept < n && end[kept] == wall_rows) ++kept;
  }
  if ((kept == 0 ? 0 : end[kept - 1]) != wall_rows)
    throw std::runtime_error(path + ": the wall-contact samples do not end at the checkpoint's row " +
                             std::to_string(wall_rows) + ": the file is damaged and cannot be resumed");
  H5::DataSet to_ends = to.openDataSet(layout::kWallBlockEnd), to_digests = to.openDataSet(layout::kWallBlockDigest);
  copy_rows(ends, to_ends, kept);
  copy_rows(digests, to_digests, kept);
}

// The results of the averages, where readers look for them; each group
// sealed by its digest when `seal` (format 5 on).
void write_results(H5::H5File& f, const Averages& a, bool seal) {
  write_flow_results(f, layout::kFlowRateLab, a.flow_lab, seal);
  write_flow_results(f, layout::kFlowRateDrum, a.flow_drum, seal);
  H5::Group map = ensure_group(f, layout::kWallMap);
  const hsize_t np = static_cast<hsize_t>(a.map.phase_bins());
  put_doubles(map, "sum_fn", a.map.sum_fn(), np);
  put_doubles(map, "sum_ftau", a.map.sum_ftau(), np);
  put_doubles(map, "count", a.map.count(), np);
  put_doubles(map, "phase_samples", a.map.phase_samples());
  put_doubles(map, "sum_slip", a.map.sum_slip(), np);
  put_doubles(map, "sliding", a.map.sliding(), np);
  put_doubles(map, "sliding_signed_fn", a.map.sliding_signed_fn(), np);
  put_doubles(map, "slip_count", a.map.slip_count(), np);
  set_attr(map, "samples", a.map.samples(), PredType::NATIVE_LONG);
  if (seal) seal_group(map);
  write_drive_results(f, a.drive, seal);
}

}  // namespace

TrajectoryWriter::TrajectoryWriter(const std::string& path, const SimConfig& c, const std::vector<int>& species,
                                   const std::vector<double>& radius, const std::vector<double>& mass,
                                   bool overwrite, const std::map<std::string, std::string>& extra)
    : path_(path), n_(static_cast<int>(species.size())) {
  if (radius.size() != species.size() || mass.size() != species.size())
    throw std::invalid_argument("TrajectoryWriter: species, radius and mass differ in length");
  if (!overwrite && std::filesystem::exists(path))
    throw OutputExists(path);
  with_hdf5_errors(path, [&] {
    // Superblock v2 and version-2 object headers carry checksums: a changed
    // byte in the superblock or in an object's header and attributes (a
    // checkpoint's step) is refused on open instead of read. Not 1.10's
    // latest (superblock v3): its consistency flags leave a killed writer's
    // file unreadable until h5clear, and a run must survive a kill.
    H5::FileAccPropList access;
    access.setLibverBounds(H5F_LIBVER_V18, H5F_LIBVER_V18);
    file_ = H5::H5File(path, H5F_ACC_TRUNC, H5::FileCreatPropList::DEFAULT, access);
    const hsize_t n = static_cast<hsize_t>(n_);
    H5::Group root = file_.openGroup("/");
    set_attr(root, layout::kFormatAttr, layout::kFormatVersion, PredType::NATIVE_INT);
    set_str_attr(root, layout::kFrameAttr, "drum");
    set_attr(root, layout::kCompleteAttr, 0, PredType::NATIVE_INT);

    H5::Group h5md = ensure_group(file_, "/h5md");
    const int version[2] = {1, 1};
    const hsize_t two = 2;
    h5md.createAttribute("version", PredType::NATIVE_INT, H5::DataSpace(1, &two)).write(PredType::NATIVE_INT, version);
    H5::Group author = ensure_group(file_, "/h5md/author");
    set_str_attr(author, "name", "drumseg user");
    H5::Group creator = ensure_group(file_, layout::kCreator);
    set_str_attr(creator, "name", "drumseg");
    set_str_attr(creator, "version", kVersion);

    H5::Group box = ensure_group(file_, layout::kBox);
    set_attr(box, "dimension", 3, PredType::NATIVE_INT);
    const H5::StrType fixed(PredType::C_S1, 5);
    const hsize_t three = 3;
    const char boundary[3][5] = {"none", "none", "none"};
    box.createAttribute("boundary", fixed, H5::DataSpace(1, &three)).write(fixed, boundary);
    const double edges[3] = {2 * c.drum_radius, c.drum_thickness, 2 * c.drum_radius};
    box.createDataSet("edges", PredType::IEEE_F64LE, H5::DataSpace(1, &three)).write(edges, PredType::NATIVE_DOUBLE);

    make_series(file_, layout::kPosition, PredType::IEEE_F32LE, {n, 3});
    make_series(file_, layout::kVelocity, PredType::IEEE_F32LE, {n, 3});
    make_series(file_, layout::kAngularVelocity, PredType::IEEE_F32LE, {n, 3});
    make_series(file_, layout::kDrumPosition, PredType::IEEE_F64LE, {});
    make_series(file_, layout::kDrumPhase, PredType::IEEE_F64LE, {});
    make_series(file_, layout::kFrameDigest, PredType::STD_U64LE, {});
    make_series(file_, layout::kSpinDigest, PredType::STD_U64LE, {});

    H5::Group grains = file_.openGroup(layout::kGrains);
    make_fixed(grains, "species", PredType::STD_I32LE, n).write(species.data(), PredType::NATIVE_INT);
    make_fixed(grains, "radius", PredType::IEEE_F64LE, n).write(radius.data(), PredType::NATIVE_DOUBLE);
    make_fixed(grains, "mass", PredType::IEEE_F64LE, n).write(mass.data(), PredType::NATIVE_DOUBLE);

    H5::Group walls = ensure_group(file_, layout::kWallContacts);
    for (const char* col : layout::kWallColumns)
      make_growing(walls, col, std::string(col) == "grain" ? PredType::STD_I32LE : PredType::IEEE_F64LE, {}, 4096);
    make_growing(walls, layout::kWallBlockEnd, PredType::STD_I64LE, {}, 256);
    make_growing(walls, layout::kWallBlockDigest, PredType::STD_U64LE, {}, 256);

    H5::Group params = ensure_group(file_, layout::kParameters);
    parameters_ = to_key_values(c);
    for (const auto& [k, v] : extra) parameters_[k] = v;
    for (const auto& [k, v] : parameters_) set_str_attr(params, k, v);
    seal_parameters(params);
    ensure_group(file_, layout::kCheckpoint);
    flush();
  });
}

void write_state_file(const std::string& path, const Simulation& sim, bool overwrite,
                      const std::map<std::string, std::string>& extra) {
  TrajectoryWriter w(path, sim, overwrite, extra);
  w.write_checkpoint(sim, Averages(sim.config()));
  w.mark_complete();
}

TrajectoryWriter TrajectoryWriter::resume(const std::string& path, Simulation& sim, Averages& averages,
                                          const std::map<std::string, std::string>& changed) {
  // The new file is written beside the old one and replaces it only when
  // complete: a kill during the resume leaves the old file as it was.
  const std::string fresh = path + ".resuming";
  std::optional<TrajectoryWriter> w;
  try {
    with_hdf5_errors(path, [&] {
      const H5::H5File old(path, H5F_ACC_RDONLY);
      const Checkpoint c = read_newest_checkpoint(old, path, &averages);
      sim.restore(c.state);
      std::map<std::string, std::string> parameters =
          c.parameters.empty() ? checked_parameters(old.openGroup(layout::kParameters), path) : c.parameters;
      for (const auto& [k, v] : changed) parameters[k] = v;
      w.emplace(fresh, sim, true, parameters);
      for (const char* p : {layout::kPosition, layout::kVelocity, layout::kAngularVelocity, layout::kDrumPosition,
                            layout::kDrumPhase})
        copy_series(old, w->file_, p, c.mark.frames);
      // A run goes on in its own format: one begun before the digests goes
      // on without them (its rows have none); one of a format with them
      // that has lost them is damaged.
      const int format = file_format(old);
      const auto require = [&](bool there, const char* what) {
        if (!there)
          throw std::runtime_error(path + ": missing " + std::string(what) + " (format " + std::to_string(format) +
                                   " has it): the file is damaged and cannot be resumed");
      };
      if (format >= layout::kFirstFormatWithFrameDigests) {
        require(old.nameExists(layout::kFrameDigest), layout::kFrameDigest);
        copy_series(old, w->file_, layout::kFrameDigest, c.mark.frames);
      } else {
        w->drop_frame_digests();
      }
      const H5::Group from = old.openGroup(layout::kWallContacts);
      H5::Group to = w->file_.openGroup(layout::kWallContacts);
      for (const char* col : layout::kWallColumns) {
        H5::DataSet out = to.openDataSet(col);
        copy_rows(from.openDataSet(col), out, c.mark.wall_rows);
      }
      if (format >= layout::kFirstFormatWithSeriesDigests) {
        require(old.nameExists(layout::kSpinDigest), layout::kSpinDigest);
        require(from.nameExists(layout::kWallBlockEnd) && from.nameExists(layout::kWallBlockDigest),
                "/observables/wall_contacts/block_end and block_digest");
        copy_series(old, w->file_, layout::kSpinDigest, c.mark.frames);
        copy_wall_blocks(from, to, c.mark.wall_rows, path);
      } else {
        w->drop_series_digests();
      }
      w->wall_rows_ = c.mark.wall_rows;
      w->frame_times_ =
          read_all<double>(w->file_.openGroup(layout::kPosition).openDataSet(layout::kTime), PredType::NATIVE_DOUBLE);
      w->checkpoint_seq_ = c.seq;
    });
    w->write_checkpoint(sim, averages);  // the same checkpoint, in the new file
  } catch (...) {
    w.reset();
    std::filesystem::remove(fresh);
    throw;
  }
  std::filesystem::rename(fresh, path);
  w->path_ = path;
  return std::move(*w);
}

void TrajectoryWriter::drop_frame_digests() {
  file_.unlink(layout::kFrameDigest);
  H5::Group root = file_.openGroup("/");
  set_attr(root, layout::kFormatAttr, layout::kFirstFormatWithFrameDigests - 1, PredType::NATIVE_INT);
  frame_digests_ = false;
}

void TrajectoryWriter::drop_series_digests() {
  file_.unlink(layout::kSpinDigest);
  H5::Group walls = file_.openGroup(layout::kWallContacts);
  walls.unlink(layout::kWallBlockEnd);
  walls.unlink(layout::kWallBlockDigest);
  H5::Group root = file_.openGroup("/");
  const int format = get_attr<int>(root, layout::kFormatAttr, PredType::NATIVE_INT);
  set_attr(root, layout::kFormatAttr, std::min(format, layout::kFirstFormatWithSeriesDigests - 1), PredType::NATIVE_INT);
  series_digests_ = false;
}

void TrajectoryWriter::append_frame(const Frame& fr) {
  if (static_cast<int>(fr.x.size()) != n_ || static_cast<int>(fr.v.size()) != n_ || static_cast<int>(fr.w.size()) != n_)
    throw std::invalid_argument("TrajectoryWriter: frame size differs from the number of grains");
  with_hdf5_errors(path_, [&] {
    const long step = fr.step;
    const double t = fr.time;
    const auto x = to_float(fr.x), v = to_float(fr.v), w = to_float(fr.w);
    append_series(file_, layout::kPosition, step, t, x.data(), PredType::NATIVE_FLOAT);
    append_series(file_, layout::kVelocity, step, t, v.data(), PredType::NATIVE_FLOAT);
    append_series(file_, layout::kAngularVelocity, step, t, w.data(), PredType::NATIVE_FLOAT);
    const double z = fr.drum_position, psi = fr.phase;
    append_series(file_, layout::kDrumPosition, step, t, &z, PredType::NATIVE_DOUBLE);
    append_series(file_, layout::kDrumPhase, step, t, &psi, PredType::NATIVE_DOUBLE);
    if (frame_digests_) {  // last: a frame cut short by a kill has none
      FrameDigest d(step, t, z, psi);
      d.add(x.data(), x.size());
      d.add(v.data(), v.size());
      const uint64_t value = d.value();
      append_series(file_, layout::kFrameDigest, step, t, &value, PredType::NATIVE_UINT64);
    }
    if (series_digests_) {
      FrameDigest d(step, t);
      d.add(w.data(), w.size());
      const uint64_t value = d.value();
      append_series(file_, layout::kSpinDigest, step, t, &value, PredType::NATIVE_UINT64);
    }
    frame_times_.push_back(t);
    flush();
  });
}

void TrajectoryWriter::append_wall_contacts(double t, double psi, const std::vector<WallContact>& contacts) {
  const size_t k = contacts.size();
  std::vector<double> time(k, t), phase(k, psi), theta(k), fn(k), ftau(k);
  std::vector<int> grain(k);
  for (size_t i = 0; i < k; ++i) {
    theta[i] = contacts[i].theta;
    fn[i] = contacts[i].fn;
    ftau[i] = contacts[i].ftau;
    grain[i] = contacts[i].grain;
  }
  with_hdf5_errors(path_, [&] {
    H5::Group g = file_.openGroup(layout::kWallContacts);
    const std::vector<double>* cols[] = {&time, &phase, &theta, &fn, &ftau};
    for (int c = 0; c < 5; ++c) {
      H5::DataSet ds = g.openDataSet(layout::kWallColumns[c]);
      append_rows(ds, cols[c]->data(), k, PredType::NATIVE_DOUBLE);
    }
    H5::DataSet ds = g.openDataSet("grain");
    append_rows(ds, grain.data(), k, PredType::NATIVE_INT);
    if (series_digests_ && k > 0) {  // last: a sample cut short by a kill has none
      const int64_t end = wall_rows_ + static_cast<int64_t>(k);
      const uint64_t digest = wall_block_digest(time, phase, theta, fn, ftau, grain);
      H5::DataSet ends = g.openDataSet(layout::kWallBlockEnd), digests = g.openDataSet(layout::kWallBlockDigest);
      append_rows(ends, &end, 1, PredType::NATIVE_INT64);
      append_rows(digests, &digest, 1, PredType::NATIVE_UINT64);
    }
  });
  wall_rows_ += static_cast<long>(k);
}

void TrajectoryWriter::write_checkpoint(const Simulation& sim, const Averages& averages) {
  with_hdf5_errors(path_, [&] {
    // The first checkpoint also makes the other slot's group (invalid, empty)
    // and the results: after it, no group but a slot's own changes, and a
    // kill during a later write cannot break the way to the valid slot.
    const std::string other = checkpoint_slot_name(checkpoint_seq_ + 1);
    if (!file_.nameExists(other)) {
      H5::Group g = ensure_group(file_, other);
      set_attr(g, layout::checkpoint::kSeq, -1L, PredType::NATIVE_LONG);
    }
    write_results(file_, averages, series_digests_);
    write_checkpoint_slot(file_, checkpoint_seq_, sim.save(), averages, OutputMark{frames(), wall_rows_}, parameters_);
  });
  ++checkpoint_seq_;
}

void TrajectoryWriter::set_checkpointed_parameter(const std::string& key, const std::string& value) {
  parameters_[key] = value;
}

void TrajectoryWriter::set_attribute(const std::string& key, const std::string& value) {
  parameters_[key] = value;
  with_hdf5_errors(path_, [&] {
    H5::Group params = file_.openGroup(layout::kParameters);
    set_str_attr(params, key, value);
    seal_parameters(params);
  });
}

void TrajectoryWriter::mark_complete() {
  with_hdf5_errors(path_, [&] {
    H5::Group root = file_.openGroup("/");
    set_attr(root, layout::kCompleteAttr, 1, PredType::NATIVE_INT);
    flush();
  });
}

void TrajectoryWriter::flush() { file_.flush(H5F_SCOPE_GLOBAL); }

void TrajectoryWriter::write_xdmf(const std::string& xdmf_path) const {
  sim::write_xdmf(xdmf_path, path_, n_, frame_times_);
}

}  // namespace drumseg::sim
