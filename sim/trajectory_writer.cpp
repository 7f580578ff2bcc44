#include "trajectory_writer.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "drumseg_version.h"
#include "trajectory_layout.h"

namespace drumseg::sim {

namespace {

using H5::PredType;

H5::Group ensure_group(H5::H5File& f, const std::string& path) {
  std::string partial;
  std::istringstream in(path);
  std::string part;
  while (std::getline(in, part, '/')) {
    if (part.empty()) continue;
    partial += "/" + part;
    if (!f.nameExists(partial)) f.createGroup(partial).close();
  }
  return f.openGroup(path);
}

// A chunked dataset whose first dimension grows: shape [rows][cols...];
// `compress`: shuffled and deflated (the checkpoints' grain arrays: written
// rarely, a third of their size, so that a state file stays small).
H5::DataSet make_growing(H5::Group& g, const std::string& name, const H5::DataType& type,
                         std::vector<hsize_t> inner, hsize_t chunk_rows, bool compress = false) {
  std::vector<hsize_t> dims{0}, maxdims{H5S_UNLIMITED}, chunk{chunk_rows};
  for (auto d : inner) {
    dims.push_back(d);
    maxdims.push_back(d);
    chunk.push_back(std::max<hsize_t>(d, 1));
  }
  H5::DataSpace space(static_cast<int>(dims.size()), dims.data(), maxdims.data());
  H5::DSetCreatPropList props;
  props.setChunk(static_cast<int>(chunk.size()), chunk.data());
  if (compress) {
    props.setShuffle();
    props.setDeflate(4);
  }
  props.setFletcher32();  // a corrupted chunk is a read error, not silently wrong numbers
  return g.createDataSet(name, type, space, props);
}

// A fixed [n] dataset in one checksummed chunk.
H5::DataSet make_fixed(H5::Group& g, const std::string& name, const H5::DataType& type, hsize_t n) {
  H5::DSetCreatPropList props;
  const hsize_t chunk = std::max<hsize_t>(n, 1);
  props.setChunk(1, &chunk);
  props.setFletcher32();
  return g.createDataSet(name, type, H5::DataSpace(1, &n), props);
}

std::vector<hsize_t> dims_of(const H5::DataSet& ds) {
  const H5::DataSpace s = ds.getSpace();
  std::vector<hsize_t> d(s.getSimpleExtentNdims());
  s.getSimpleExtentDims(d.data());
  return d;
}

// The writer's transfers into its own partial chunks skip the checksum
// check: a kill during a chunk's write can leave a checksum that no longer
// matches although every row the run keeps is intact (the cut write held
// the same kept rows), and HDF5 reads a chunk before writing part of it.
const H5::DSetMemXferPropList& unchecked() {
  static const H5::DSetMemXferPropList x = [] {
    H5::DSetMemXferPropList p;
    H5Pset_edc_check(p.getId(), H5Z_DISABLE_EDC);
    return p;
  }();
  return x;
}

// Rows [first, first + count) of a [rows][...] dataset.
H5::DataSpace row_selection(const H5::DataSet& ds, hsize_t first, hsize_t count, H5::DataSpace* mem = nullptr) {
  H5::DataSpace file_space = ds.getSpace();
  std::vector<hsize_t> offset(static_cast<size_t>(file_space.getSimpleExtentNdims()), 0),
      n(offset.size());
  file_space.getSimpleExtentDims(n.data());
  offset[0] = first;
  n[0] = count;
  file_space.selectHyperslab(H5S_SELECT_SET, n.data(), offset.data());
  if (mem) *mem = H5::DataSpace(static_cast<int>(n.size()), n.data());
  return file_space;
}

void append_rows(H5::DataSet& ds, const void* data, hsize_t rows, const H5::DataType& mem_type) {
  std::vector<hsize_t> dims = dims_of(ds);
  const hsize_t start = dims[0];
  dims[0] += rows;
  ds.extend(dims.data());
  if (rows == 0) return;
  H5::DataSpace mem_space;
  const H5::DataSpace file_space = row_selection(ds, start, rows, &mem_space);
  ds.write(data, mem_type, mem_space, file_space, unchecked());
}

// Keeps the first `rows` rows. The chunk holding the last kept rows is first
// rewritten with a fresh checksum (HDF5 reads, with the check, a chunk that
// a shrink cuts through, and a killed run may have left that one unsealed).
void truncate_rows(H5::DataSet ds, hsize_t rows) {
  std::vector<hsize_t> dims = dims_of(ds);
  dims[0] = std::min(dims[0], rows);
  std::vector<hsize_t> chunk(dims.size());
  ds.getCreatePlist().getChunk(static_cast<int>(chunk.size()), chunk.data());
  const hsize_t first = dims[0] - dims[0] % chunk[0], kept = dims[0] - first;
  if (kept > 0) {
    const H5::DataType type = ds.getDataType();
    hsize_t row_bytes = type.getSize();
    for (size_t k = 1; k < dims.size(); ++k) row_bytes *= dims[k];
    std::vector<unsigned char> buffer(kept * row_bytes);
    H5::DataSpace mem_space;
    const H5::DataSpace file_space = row_selection(ds, first, kept, &mem_space);
    ds.read(buffer.data(), type, mem_space, file_space, unchecked());
    ds.write(buffer.data(), type, mem_space, file_space, unchecked());
  }
  ds.extend(dims.data());
}

// Chunks of about the first content's rows (16 to 1024): a small dataset in
// a 1024-row chunk would take up to 1024 times its size on disk.
hsize_t chunk_rows_for(hsize_t rows) { return std::clamp<hsize_t>(rows, 16, 1024); }

// Replaces the whole content of a resizable [rows][cols] dataset. Its old
// chunks are dropped first (extent 0), so that none is read back.
void write_resizable(H5::Group& g, const std::string& name, const void* data, hsize_t rows, hsize_t cols,
                     const H5::DataType& file_type, const H5::DataType& mem_type, bool compress = false) {
  H5::DataSet ds = g.nameExists(name) ? g.openDataSet(name)
                                      : make_growing(g, name, file_type, {cols}, chunk_rows_for(rows), compress);
  std::vector<hsize_t> dims{0, cols};
  ds.extend(dims.data());
  dims[0] = rows;
  ds.extend(dims.data());
  if (rows > 0) ds.write(data, mem_type, H5::DataSpace::ALL, H5::DataSpace::ALL, unchecked());
}

template <class T>
std::vector<T> read_all(const H5::DataSet& ds, const H5::DataType& mem_type) {
  hsize_t total = 1;
  for (auto d : dims_of(ds)) total *= d;
  std::vector<T> out(total);
  if (total > 0) ds.read(out.data(), mem_type);
  return out;
}

std::vector<Vec3> to_vec3(const std::vector<double>& flat) {
  std::vector<Vec3> v(flat.size() / 3);
  for (size_t i = 0; i < v.size(); ++i) v[i] = Vec3(flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]);
  return v;
}

template <class T>
void set_attr(H5::H5Object& obj, const std::string& name, const T& value, const H5::DataType& type) {
  H5::Attribute a = obj.attrExists(name) ? obj.openAttribute(name)
                                         : obj.createAttribute(name, type, H5::DataSpace(H5S_SCALAR));
  a.write(type, &value);
}

void set_str_attr(H5::H5Object& obj, const std::string& name, const std::string& value) {
  const H5::StrType type(PredType::C_S1, H5T_VARIABLE);
  if (obj.attrExists(name)) obj.removeAttr(name);
  obj.createAttribute(name, type, H5::DataSpace(H5S_SCALAR)).write(type, value);
}

template <class T>
T get_attr(const H5::H5Object& obj, const std::string& name, const H5::DataType& type) {
  T v{};
  obj.openAttribute(name).read(type, &v);
  return v;
}

// Creates a H5MD time series group with step, time and value[frames][inner...].
void make_series(H5::H5File& f, const std::string& path, const H5::DataType& type, std::vector<hsize_t> inner) {
  H5::Group g = ensure_group(f, path);
  make_growing(g, layout::kStep, PredType::STD_I64LE, {}, 256);
  make_growing(g, layout::kTime, PredType::IEEE_F64LE, {}, 256);
  make_growing(g, layout::kValue, type, inner, inner.empty() ? 256 : 1);
}

void append_series(H5::H5File& f, const std::string& path, long step, double time, const void* value,
                   const H5::DataType& mem_type) {
  H5::Group g = f.openGroup(path);
  H5::DataSet s = g.openDataSet(layout::kStep), t = g.openDataSet(layout::kTime), v = g.openDataSet(layout::kValue);
  const int64_t st = step;
  append_rows(s, &st, 1, PredType::NATIVE_INT64);
  append_rows(t, &time, 1, PredType::NATIVE_DOUBLE);
  append_rows(v, value, 1, mem_type);
}

void truncate_series(H5::H5File& f, const std::string& path, hsize_t rows) {
  H5::Group g = f.openGroup(path);
  for (const char* name : {layout::kStep, layout::kTime, layout::kValue}) truncate_rows(g.openDataSet(name), rows);
}

std::vector<float> to_float(const std::vector<Vec3>& v) {
  std::vector<float> out(3 * v.size());
  for (size_t i = 0; i < v.size(); ++i)
    for (int k = 0; k < 3; ++k) out[3 * i + k] = static_cast<float>(v[i][k]);
  return out;
}

std::string slot_name(long seq) { return std::string(layout::kCheckpoint) + "/slot" + std::to_string(seq % 2); }

template <class F>
auto with_hdf5_errors(const std::string& path, F&& f) {
  try {
    H5::Exception::dontPrint();
    return f();
  } catch (const H5::Exception& e) {
    throw std::runtime_error(path + ": HDF5 error in " + e.getFuncName() + ": " + e.getDetailMsg());
  }
}


void put_doubles(H5::Group& g, const std::string& name, const std::vector<double>& v, hsize_t cols = 1) {
  write_resizable(g, name, v.data(), cols > 0 ? v.size() / cols : 0, cols, PredType::IEEE_F64LE, PredType::NATIVE_DOUBLE);
}
std::vector<double> get_doubles(const H5::Group& g, const std::string& name) {
  return read_all<double>(g.openDataSet(name), PredType::NATIVE_DOUBLE);
}
std::vector<double> flatten(const std::vector<std::vector<double>>& rows) {
  std::vector<double> out;
  for (const auto& r : rows) out.insert(out.end(), r.begin(), r.end());
  return out;
}

// Checkpoint dataset names of one flow-rate accumulator: flow_<estimator>_*.
std::string flow_key(const FlowRateAccumulator& a, const char* what) {
  std::string name = estimator_name(a.frame());
  std::replace(name.begin(), name.end(), '-', '_');
  return "flow_" + name + "_" + what;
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
  put_doubles(g, "drive_blocks", flat, width);
  put_doubles(g, "drive_open", drive_row(d.open_block()), width);
}

// A checkpoint written before the drive was accumulated leaves it empty: its
// blocks then start at the resume (analysis reads their times).
void read_drive_state(const H5::Group& g, WallDriveAccumulator& d) {
  if (!g.nameExists("drive_open")) return;
  auto open = drive_blocks_of(get_doubles(g, "drive_open"), d.phase_bins());
  if (open.size() != 1) throw std::runtime_error("checkpoint: drive_open does not match the phase bins");
  d.restore(drive_blocks_of(get_doubles(g, "drive_blocks"), d.phase_bins()), std::move(open.front()));
}

void write_drive_results(H5::H5File& f, const WallDriveAccumulator& d) {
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
}

void write_flow_state(H5::Group& g, const FlowRateAccumulator& a) {
  const auto f = a.save();
  const hsize_t bins = static_cast<hsize_t>(a.grid().bins);
  put_doubles(g, flow_key(a, "sum"), f.sum);
  put_doubles(g, flow_key(a, "block_sum"), f.block_sum);
  put_doubles(g, flow_key(a, "blocks"), flatten(f.blocks), bins);
  put_doubles(g, flow_key(a, "scalars"), {static_cast<double>(f.samples), static_cast<double>(f.block_samples),
                                          f.first_time, f.last_time, f.block_start});
}

void read_flow_state(const H5::Group& g, FlowRateAccumulator& a) {
  const auto sc = get_doubles(g, flow_key(a, "scalars"));
  if (sc.size() != 5) throw std::runtime_error("checkpoint: bad " + flow_key(a, "scalars"));
  FlowRateAccumulator::State f;
  f.samples = static_cast<long>(sc[0]);
  f.block_samples = static_cast<long>(sc[1]);
  f.first_time = sc[2];
  f.last_time = sc[3];
  f.block_start = sc[4];
  f.sum = get_doubles(g, flow_key(a, "sum"));
  f.block_sum = get_doubles(g, flow_key(a, "block_sum"));
  const auto flat = get_doubles(g, flow_key(a, "blocks"));
  const size_t bins = static_cast<size_t>(a.grid().bins);
  for (size_t k = 0; k + bins <= flat.size(); k += bins) f.blocks.emplace_back(flat.begin() + k, flat.begin() + k + bins);
  a.restore(f);
}

// The full state of the averages, inside a checkpoint slot.
void write_averages(H5::Group& g, const Averages& a) {
  write_flow_state(g, a.flow_lab);
  write_flow_state(g, a.flow_drum);
  put_doubles(g, "map_samples", {static_cast<double>(a.map.samples())});
  put_doubles(g, "map_fn", a.map.sum_fn());
  put_doubles(g, "map_ftau", a.map.sum_ftau());
  put_doubles(g, "map_count", a.map.count());
  put_doubles(g, "map_phase_samples", a.map.phase_samples());
  write_drive_state(g, a.drive);
}

void read_averages(const H5::Group& g, Averages& a, const std::string& path) {
  if (!g.nameExists(flow_key(a.flow_lab, "scalars")))
    throw std::runtime_error(path + ": the checkpoint was written by an older drumseg (format 1, one mixed-frame "
                                    "flow-rate accumulator) and cannot be resumed by this version; start the run again");
  read_flow_state(g, a.flow_lab);
  read_flow_state(g, a.flow_drum);
  const auto samples = get_doubles(g, "map_samples");
  if (samples.size() != 1) throw std::runtime_error("checkpoint: bad map_samples");
  a.map.restore(static_cast<long>(samples[0]), get_doubles(g, "map_fn"), get_doubles(g, "map_ftau"),
                get_doubles(g, "map_count"), get_doubles(g, "map_phase_samples"));
  read_drive_state(g, a.drive);
}

void write_flow_results(H5::H5File& f, const char* group, const FlowRateAccumulator& a) {
  H5::Group flow = ensure_group(f, group);
  const hsize_t bins = static_cast<hsize_t>(a.grid().bins);
  set_str_attr(flow, "estimator", estimator_name(a.frame()));
  put_doubles(flow, "mean", a.mean());
  put_doubles(flow, "block_means", flatten(a.block_means()), bins);
  set_attr(flow, "samples", a.samples(), PredType::NATIVE_LONG);
  set_attr(flow, "first_time", a.first_time(), PredType::NATIVE_DOUBLE);
  set_attr(flow, "last_time", a.last_time(), PredType::NATIVE_DOUBLE);
  set_attr(flow, "lx", a.grid().lx, PredType::NATIVE_DOUBLE);
  set_attr(flow, "lz", a.grid().lz, PredType::NATIVE_DOUBLE);
  set_attr(flow, "block_time", a.block_time(), PredType::NATIVE_DOUBLE);
}

// The results of the averages, where readers look for them.
void write_results(H5::H5File& f, const Averages& a) {
  write_flow_results(f, layout::kFlowRateLab, a.flow_lab);
  write_flow_results(f, layout::kFlowRateDrum, a.flow_drum);
  H5::Group map = ensure_group(f, layout::kWallMap);
  const hsize_t np = static_cast<hsize_t>(a.map.phase_bins());
  put_doubles(map, "sum_fn", a.map.sum_fn(), np);
  put_doubles(map, "sum_ftau", a.map.sum_ftau(), np);
  put_doubles(map, "count", a.map.count(), np);
  put_doubles(map, "phase_samples", a.map.phase_samples());
  set_attr(map, "samples", a.map.samples(), PredType::NATIVE_LONG);
  write_drive_results(f, a.drive);
}

}  // namespace

TrajectoryWriter::TrajectoryWriter(std::string path, H5::H5File file, int n)
    : path_(std::move(path)), file_(std::move(file)), n_(n) {}

TrajectoryWriter::TrajectoryWriter(const std::string& path, const SimConfig& c, const std::vector<int>& species,
                                   const std::vector<double>& radius, const std::vector<double>& mass,
                                   bool overwrite, const std::map<std::string, std::string>& extra)
    : path_(path), n_(static_cast<int>(species.size())) {
  if (radius.size() != species.size() || mass.size() != species.size())
    throw std::invalid_argument("TrajectoryWriter: species, radius and mass differ in length");
  if (!overwrite && std::filesystem::exists(path))
    throw std::invalid_argument("output " + path + " exists; pass --force to overwrite it or --resume to continue it");
  with_hdf5_errors(path, [&] {
    file_ = H5::H5File(path, H5F_ACC_TRUNC);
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
    H5::Group creator = ensure_group(file_, "/h5md/creator");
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

    H5::Group grains = file_.openGroup(layout::kGrains);
    make_fixed(grains, "species", PredType::STD_I32LE, n).write(species.data(), PredType::NATIVE_INT);
    make_fixed(grains, "radius", PredType::IEEE_F64LE, n).write(radius.data(), PredType::NATIVE_DOUBLE);
    make_fixed(grains, "mass", PredType::IEEE_F64LE, n).write(mass.data(), PredType::NATIVE_DOUBLE);

    H5::Group walls = ensure_group(file_, layout::kWallContacts);
    for (const char* col : layout::kWallColumns)
      make_growing(walls, col, std::string(col) == "grain" ? PredType::STD_I32LE : PredType::IEEE_F64LE, {}, 4096);

    H5::Group params = ensure_group(file_, layout::kParameters);
    for (const auto& [k, v] : to_key_values(c)) set_str_attr(params, k, v);
    for (const auto& [k, v] : extra) set_str_attr(params, k, v);
    ensure_group(file_, layout::kCheckpoint);
    flush();
  });
}

namespace {
// The sequence number of the newest slot whose seq attribute is valid (>= 0).
long newest_checkpoint(const H5::H5File& f, const std::string& path) {
  long best = -1;
  for (int s = 0; s < 2; ++s) {
    const std::string name = std::string(layout::kCheckpoint) + "/slot" + std::to_string(s);
    if (!f.nameExists(name)) continue;
    H5::Group g = f.openGroup(name);
    if (!g.attrExists("seq")) continue;
    best = std::max(best, get_attr<long>(g, "seq", PredType::NATIVE_LONG));
  }
  if (best < 0) throw std::runtime_error(path + ": no valid checkpoint to resume from");
  return best;
}
}  // namespace

double checkpoint_time(const std::string& path) {
  return with_hdf5_errors(path, [&] {
    H5::H5File f(path, H5F_ACC_RDONLY);
    return get_attr<double>(f.openGroup(slot_name(newest_checkpoint(f, path))), "time", PredType::NATIVE_DOUBLE);
  });
}

namespace {
DynamicState read_slot_state(const H5::Group& g) {
  DynamicState s;
  s.step = get_attr<long>(g, "step", PredType::NATIVE_LONG);
  s.time = get_attr<double>(g, "time", PredType::NATIVE_DOUBLE);
  s.vibrating = get_attr<int>(g, "vibrating", PredType::NATIVE_INT) != 0;
  s.species = read_all<int>(g.openDataSet("species"), PredType::NATIVE_INT);
  auto vec = [&](const char* name) { return to_vec3(read_all<double>(g.openDataSet(name), PredType::NATIVE_DOUBLE)); };
  s.x = vec("x");
  s.v = vec("v");
  s.w = vec("w");
  s.f = vec("f");
  s.torque = vec("torque");
  s.wall_spring = vec("wall_spring");
  s.neighbors.offset = read_all<int>(g.openDataSet("nl_offset"), PredType::NATIVE_INT);
  s.neighbors.partner = read_all<int>(g.openDataSet("nl_partner"), PredType::NATIVE_INT);
  s.neighbors.spring = vec("nl_spring");
  s.neighbors.x_ref = vec("nl_xref");
  return s;
}
}  // namespace

DynamicState read_checkpoint_state(const std::string& path) {
  return with_hdf5_errors(path, [&] {
    H5::H5File f(path, H5F_ACC_RDONLY);
    return read_slot_state(f.openGroup(slot_name(newest_checkpoint(f, path))));
  });
}

void write_state_file(const std::string& path, const Simulation& sim, bool overwrite,
                      const std::map<std::string, std::string>& extra) {
  TrajectoryWriter w(path, sim, overwrite, extra);
  w.write_checkpoint(sim, Averages(sim.config()));
  w.mark_complete();
}

TrajectoryWriter TrajectoryWriter::resume(const std::string& path, Simulation& sim, Averages& averages) {
  return with_hdf5_errors(path, [&] {
    H5::H5File f(path, H5F_ACC_RDWR);
    const long best = newest_checkpoint(f, path);
    H5::Group g = f.openGroup(slot_name(best));
    sim.restore(read_slot_state(g));
    read_averages(g, averages, path);

    const long frames = get_attr<long>(g, "frames", PredType::NATIVE_LONG);
    const long wall_rows = get_attr<long>(g, "wall_rows", PredType::NATIVE_LONG);
    for (const char* p : {layout::kPosition, layout::kVelocity, layout::kAngularVelocity, layout::kDrumPosition,
                          layout::kDrumPhase})
      truncate_series(f, p, frames);
    H5::Group walls = f.openGroup(layout::kWallContacts);
    for (const char* col : layout::kWallColumns) truncate_rows(walls.openDataSet(col), wall_rows);
    H5::Group root = f.openGroup("/");
    set_attr(root, layout::kCompleteAttr, 0, PredType::NATIVE_INT);

    TrajectoryWriter w(path, f, sim.size());
    w.wall_rows_ = wall_rows;
    w.checkpoint_seq_ = best + 1;
    w.frame_times_ = read_all<double>(f.openGroup(layout::kPosition).openDataSet(layout::kTime), PredType::NATIVE_DOUBLE);
    w.flush();
    return w;
  });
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
  });
  wall_rows_ += static_cast<long>(k);
}

void TrajectoryWriter::write_checkpoint(const Simulation& sim, const Averages& averages) {
  with_hdf5_errors(path_, [&] {
    write_results(file_, averages);
    const DynamicState s = sim.save();
    H5::Group g = ensure_group(file_, slot_name(checkpoint_seq_));
    set_attr(g, "seq", -1L, PredType::NATIVE_LONG);  // invalid while being written
    flush();
    const H5::DataType& f64 = PredType::IEEE_F64LE;
    auto put_vec = [&](const char* name, const std::vector<Vec3>& v) {
      write_resizable(g, name, v.data(), v.size(), 3, f64, PredType::NATIVE_DOUBLE, true);
    };
    put_vec("x", s.x);
    put_vec("v", s.v);
    put_vec("w", s.w);
    put_vec("f", s.f);
    put_vec("torque", s.torque);
    put_vec("wall_spring", s.wall_spring);
    put_vec("nl_spring", s.neighbors.spring);
    put_vec("nl_xref", s.neighbors.x_ref);
    write_resizable(g, "species", s.species.data(), s.species.size(), 1, PredType::STD_I32LE, PredType::NATIVE_INT,
                    true);
    write_resizable(g, "nl_offset", s.neighbors.offset.data(), s.neighbors.offset.size(), 1, PredType::STD_I32LE,
                    PredType::NATIVE_INT, true);
    write_resizable(g, "nl_partner", s.neighbors.partner.data(), s.neighbors.partner.size(), 1, PredType::STD_I32LE,
                    PredType::NATIVE_INT, true);
    write_averages(g, averages);
    set_attr(g, "step", s.step, PredType::NATIVE_LONG);
    set_attr(g, "time", s.time, PredType::NATIVE_DOUBLE);
    set_attr(g, "vibrating", s.vibrating ? 1 : 0, PredType::NATIVE_INT);
    set_attr(g, "frames", frames(), PredType::NATIVE_LONG);
    set_attr(g, "wall_rows", wall_rows_, PredType::NATIVE_LONG);
    flush();
    set_attr(g, "seq", checkpoint_seq_, PredType::NATIVE_LONG);
    flush();
  });
  ++checkpoint_seq_;
}

void TrajectoryWriter::set_attribute(const std::string& key, const std::string& value) {
  with_hdf5_errors(path_, [&] {
    H5::Group params = file_.openGroup(layout::kParameters);
    set_str_attr(params, key, value);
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
  const std::string h5 = std::filesystem::path(path_).filename().string();
  std::ofstream out(xdmf_path);
  if (!out) throw std::runtime_error("cannot write " + xdmf_path);
  out << "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
      << "<Xdmf Version=\"3.0\" xmlns:xi=\"http://www.w3.org/2001/XInclude\">\n<Domain>\n"
      << "<Grid Name=\"grains\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  auto slab = [&](const char* dataset, long frame, int width) {
    std::ostringstream s;
    s << "<DataItem ItemType=\"HyperSlab\" Dimensions=\"" << n_ << " " << width << "\" Type=\"HyperSlab\">\n"
      << "  <DataItem Dimensions=\"3 3\" Format=\"XML\">" << frame << " 0 0  1 1 1  1 " << n_ << " " << width
      << "</DataItem>\n"
      << "  <DataItem Dimensions=\"" << frames() << " " << n_ << " " << width
      << "\" NumberType=\"Float\" Precision=\"4\" Format=\"HDF\">" << h5 << ":" << dataset << "</DataItem>\n"
      << "</DataItem>\n";
    return s.str();
  };
  const std::string pos = std::string(layout::kPosition) + "/" + layout::kValue;
  const std::string vel = std::string(layout::kVelocity) + "/" + layout::kValue;
  for (long k = 0; k < frames(); ++k) {
    out << "<Grid Name=\"frame" << k << "\" GridType=\"Uniform\">\n"
        << "<Time Value=\"" << frame_times_[k] << "\"/>\n"
        << "<Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n_ << "\"/>\n"
        << "<Geometry GeometryType=\"XYZ\">\n" << slab(pos.c_str(), k, 3) << "</Geometry>\n"
        << "<Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Node\">\n" << slab(vel.c_str(), k, 3)
        << "</Attribute>\n"
        << "<Attribute Name=\"species\" AttributeType=\"Scalar\" Center=\"Node\">\n"
        << "<DataItem Dimensions=\"" << n_ << "\" NumberType=\"Int\" Precision=\"4\" Format=\"HDF\">" << h5 << ":"
        << layout::kSpecies << "</DataItem>\n</Attribute>\n"
        << "<Attribute Name=\"radius\" AttributeType=\"Scalar\" Center=\"Node\">\n"
        << "<DataItem Dimensions=\"" << n_ << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << h5 << ":"
        << layout::kRadius << "</DataItem>\n</Attribute>\n"
        << "</Grid>\n";
  }
  out << "</Grid>\n</Domain>\n</Xdmf>\n";
}

std::map<std::string, std::string> read_parameters(const std::string& path) {
  return with_hdf5_errors(path, [&] {
    H5::H5File f(path, H5F_ACC_RDONLY);
    H5::Group g = f.openGroup(layout::kParameters);
    std::map<std::string, std::string> kv;
    const H5::StrType type(PredType::C_S1, H5T_VARIABLE);
    for (int i = 0; i < g.getNumAttrs(); ++i) {
      H5::Attribute a = g.openAttribute(static_cast<unsigned>(i));
      std::string v;
      a.read(type, v);
      kv[a.getName()] = v;
    }
    return kv;
  });
}

SimConfig read_config(const std::string& path) { return from_key_values(read_parameters(path)); }

}  // namespace drumseg::sim
