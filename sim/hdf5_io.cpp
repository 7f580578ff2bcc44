#include "hdf5_io.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <mutex>
#include <thread>
#include <cstdint>
#include <cstdio>

#include <algorithm>
#include <sstream>

#include "content_digest.h"
#include "trajectory_layout.h"

namespace drumseg::sim::hdf5 {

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

H5::DataSet make_growing(H5::Group& g, const std::string& name, const H5::DataType& type, std::vector<hsize_t> inner,
                         hsize_t chunk_rows, bool compress) {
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

H5::DataSet make_fixed(H5::Group& g, const std::string& name, const H5::DataType& type, hsize_t n) {
  H5::DSetCreatPropList props;
  const hsize_t chunk = std::max<hsize_t>(n, 1);
  props.setChunk(1, &chunk);
  props.setDeflate(4);  // written once, whole: a zeroed chunk does not inflate
  props.setFletcher32();
  return g.createDataSet(name, type, H5::DataSpace(1, &n), props);
}

std::vector<hsize_t> dims_of(const H5::DataSet& ds) {
  const H5::DataSpace s = ds.getSpace();
  std::vector<hsize_t> d(s.getSimpleExtentNdims());
  s.getSimpleExtentDims(d.data());
  return d;
}

const H5::DSetMemXferPropList& unchecked() {
  static const H5::DSetMemXferPropList x = [] {
    H5::DSetMemXferPropList p;
    H5Pset_edc_check(p.getId(), H5Z_DISABLE_EDC);
    return p;
  }();
  return x;
}

namespace {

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

// Chunks of about the first content's rows (16 to 1024): a small dataset in
// a 1024-row chunk would take up to 1024 times its size on disk.
hsize_t chunk_rows_for(hsize_t rows) { return std::clamp<hsize_t>(rows, 16, 1024); }

}  // namespace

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

void write_resizable(H5::Group& g, const std::string& name, const void* data, hsize_t rows, hsize_t cols,
                     const H5::DataType& file_type, const H5::DataType& mem_type, bool compress) {
  H5::DataSet ds = g.nameExists(name) ? g.openDataSet(name)
                                      : make_growing(g, name, file_type, {cols}, chunk_rows_for(rows), compress);
  std::vector<hsize_t> dims{0, cols};
  ds.extend(dims.data());
  dims[0] = rows;
  ds.extend(dims.data());
  if (rows > 0) ds.write(data, mem_type, H5::DataSpace::ALL, H5::DataSpace::ALL, unchecked());
}

void copy_rows(const H5::DataSet& from, H5::DataSet& to, hsize_t rows) {
  const H5::DataType type = from.getDataType();
  const std::vector<hsize_t> dims = dims_of(from), to_dims = dims_of(to);
  const std::string name = from.getObjName();
  const auto shape = [](const std::vector<hsize_t>& d) {
    std::string t;
    for (size_t k = 1; k < d.size(); ++k) t += "[" + std::to_string(d[k]) + "]";
    return t.empty() ? std::string("[]") : t;
  };
  // A damaged header can give a dataset another shape or element size: its
  // bytes would then be copied as the run's rows.
  if (dims.size() != to_dims.size() || !std::equal(dims.begin() + 1, dims.end(), to_dims.begin() + 1) ||
      type.getSize() != to.getDataType().getSize())
    throw std::runtime_error(name + " has rows of shape " + shape(dims) + " and " + std::to_string(type.getSize()) +
                             "-byte elements where the run's are " + shape(to_dims) + " and " +
                             std::to_string(to.getDataType().getSize()) + ": the file is damaged and cannot be resumed");
  if (rows > dims[0]) throw std::runtime_error(name + ": the checkpoint keeps " + std::to_string(rows) +
                                               " rows but it has " + std::to_string(dims[0]) +
                                               ": the file is damaged and cannot be resumed");
  hsize_t row_bytes = type.getSize();
  for (size_t k = 1; k < dims.size(); ++k) row_bytes *= dims[k];
  // Only the chunk that holds the last kept row can have been cut by a kill
  // (rows appended to it after the checkpoint); every chunk before it was
  // full before the checkpoint and is read with its checksum checked.
  hsize_t checked_rows = rows;
  const H5::DSetCreatPropList create = from.getCreatePlist();
  if (rows > 0 && create.getLayout() == H5D_CHUNKED) {
    std::vector<hsize_t> chunk(dims.size());
    create.getChunk(static_cast<int>(chunk.size()), chunk.data());
    checked_rows = (rows - 1) / chunk[0] * chunk[0];
  }
  const hsize_t block = std::max<hsize_t>(1, (8u << 20) / std::max<hsize_t>(row_bytes, 1));
  std::vector<unsigned char> buffer;
  for (hsize_t first = 0; first < rows;) {
    const bool checked = first < checked_rows;
    const hsize_t n = std::min(block, (checked ? checked_rows : rows) - first);
    buffer.resize(n * row_bytes);
    H5::DataSpace mem_space;
    const H5::DataSpace file_space = row_selection(from, first, n, &mem_space);
    if (checked) {
      try {
        from.read(buffer.data(), type, mem_space, file_space);
      } catch (const H5::Exception& e) {
        throw std::runtime_error(name + ": rows " + std::to_string(first) + "-" + std::to_string(first + n - 1) +
                                 " do not read back (" + error_text(e) +
                                 "): the file is damaged before its last checkpoint and cannot be resumed");
      }
    } else {
      from.read(buffer.data(), type, mem_space, file_space, unchecked());  // see the header
    }
    append_rows(to, buffer.data(), n, type);
    first += n;
  }
}

void put_doubles(H5::Group& g, const std::string& name, const std::vector<double>& v, hsize_t cols, bool compress) {
  write_resizable(g, name, v.data(), cols > 0 ? v.size() / cols : 0, cols, PredType::IEEE_F64LE, PredType::NATIVE_DOUBLE,
                  compress);
}

std::vector<double> get_doubles(const H5::Group& g, const std::string& name) {
  return read_all<double>(g.openDataSet(name), PredType::NATIVE_DOUBLE);
}

struct ReadTimeBound::Watch {
  std::mutex mutex;
  std::condition_variable done;
  bool finished = false;
  std::thread thread;
};

namespace {

double read_time_bound() {
  const char* text = std::getenv("DRUMSEG_READ_TIME_BOUND");
  if (!text) return 60.0;
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  return end != text && *end == '\0' && v > 0.0 ? std::min(v, 1e6) : 60.0;  // a bound the clock can hold
}

}  // namespace

ReadTimeBound::ReadTimeBound(std::string what) : watch_(std::make_unique<Watch>()) {
  const double bound = read_time_bound();
  watch_->thread = std::thread([w = watch_.get(), what = std::move(what), bound] {
    std::unique_lock<std::mutex> lock(w->mutex);
    if (w->done.wait_for(lock, std::chrono::duration<double>(bound), [w] { return w->finished; })) return;
    std::fprintf(stderr, "drumseg: %s did not end within %g s: the file's HDF5 metadata is damaged (an HDF5 loop; "
                 "the global heap of its strings, most likely)\n", what.c_str(), bound);
    std::fflush(stderr);
    std::_Exit(1);
  });
}

ReadTimeBound::~ReadTimeBound() {
  {
    std::lock_guard<std::mutex> lock(watch_->mutex);
    watch_->finished = true;
  }
  watch_->done.notify_one();
  watch_->thread.join();
}

std::string string_value(const H5::Attribute& a) {
  if (a.getTypeClass() != H5T_STRING)
    throw std::runtime_error("attribute " + a.getName() + " is not a string: the file is damaged");
  const H5::StrType file_type = a.getStrType();
  if (!file_type.isVariableStr()) {
    std::string v;
    a.read(file_type, v);
    return v;
  }
  // HDF5's C++ read of a variable-length string takes strlen of what the
  // global heap gave, which is NULL when the heap is cut or damaged.
  if (a.getSpace().getSimpleExtentNpoints() != 1)
    throw std::runtime_error("attribute " + a.getName() + " holds more than one string: the file is damaged");
  const H5::StrType mem_type(PredType::C_S1, H5T_VARIABLE);
  char* text = nullptr;
  if (H5Aread(a.getId(), mem_type.getId(), &text) < 0)
    throw H5::AttributeIException("string_value", "H5Aread failed");
  if (!text) throw std::runtime_error("attribute " + a.getName() + " holds no string: the file is damaged");
  std::string v(text);
  H5free_memory(text);
  return v;
}

void set_str_attr(H5::H5Object& obj, const std::string& name, const std::string& value) {
  // Fixed length, NUL-terminated: the text lies in the attribute itself,
  // under the object header's checksum. A variable-length string lies in the
  // global heap, which has none, and a damaged heap crashes HDF5's read.
  H5::StrType type(PredType::C_S1, value.size() + 1);
  type.setStrpad(H5T_STR_NULLTERM);
  if (obj.attrExists(name)) {
    H5::Attribute a = obj.openAttribute(name);
    const bool same = a.getTypeClass() == H5T_STRING && !a.getStrType().isVariableStr() && string_value(a) == value;
    if (same) return;
    a.close();
    obj.removeAttr(name);
  }
  obj.createAttribute(name, type, H5::DataSpace(H5S_SCALAR)).write(type, value.c_str());
}

void put_string_map(H5::Group& g, const std::string& name, const std::map<std::string, std::string>& kv) {
  std::vector<unsigned char> bytes;
  for (const auto& [k, v] : kv)
    for (const std::string* s : {&k, &v}) {
      bytes.insert(bytes.end(), s->begin(), s->end());
      bytes.push_back(0);
    }
  write_resizable(g, name, bytes.data(), bytes.size(), 1, PredType::STD_U8LE, PredType::NATIVE_UCHAR);
}

std::map<std::string, std::string> get_string_map(const H5::Group& g, const std::string& name) {
  const auto bytes = read_all<unsigned char>(g.openDataSet(name), PredType::NATIVE_UCHAR);
  std::map<std::string, std::string> kv;
  std::vector<std::string> words(1);
  for (unsigned char c : bytes) {
    if (c != 0) {
      words.back().push_back(static_cast<char>(c));
      continue;
    }
    words.emplace_back();
  }
  words.pop_back();  // after the last NUL
  if (words.size() % 2 != 0) throw std::runtime_error(name + ": not key/value pairs");
  for (size_t k = 0; k + 1 < words.size(); k += 2) kv[words[k]] = words[k + 1];
  return kv;
}

std::map<std::string, std::string> string_attributes(const H5::Group& g) {
  const ReadTimeBound bound(g.getFileName() + ": reading the attributes of " + g.getObjName());
  std::map<std::string, std::string> kv;
  for (int i = 0; i < g.getNumAttrs(); ++i) {
    const H5::Attribute a = g.openAttribute(static_cast<unsigned>(i));
    kv[a.getName()] = string_value(a);
  }
  return kv;
}

std::string text_digest(const std::map<std::string, std::string>& kv) {
  std::uint64_t h = 14695981039346656037ull;
  const auto add = [&](const std::string& t) {
    for (const unsigned char c : t) h = (h ^ c) * 1099511628211ull;
    h = (h ^ 0xffu) * 1099511628211ull;  // a separator no UTF-8 text holds: "ab","c" is not "a","bc"
  };
  for (const auto& [k, v] : kv) {
    add(k);
    add(v);
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

void seal_parameters(H5::Group& g) {
  std::map<std::string, std::string> kv = string_attributes(g);
  kv.erase(kDigestAttr);
  set_str_attr(g, kDigestAttr, text_digest(kv));
}

std::map<std::string, std::string> checked_parameters(const H5::Group& g, const std::string& file) {
  std::map<std::string, std::string> kv = string_attributes(g);
  const auto it = kv.find(kDigestAttr);
  if (it == kv.end()) return kv;
  const std::string stored = it->second;
  kv.erase(it);
  if (text_digest(kv) != stored)
    throw std::runtime_error(file + ": /parameters does not match its digest: the file is damaged (a changed byte in a "
                             "parameter's text); refusing to use its parameters");
  return kv;
}

namespace {

// Bytes of `count` elements of `type`; a size no in-situ record reaches is damage.
size_t record_bytes(const H5::DataType& type, hsize_t count, const std::string& what) {
  constexpr hsize_t kMaxBytes = hsize_t{1} << 30;
  const H5T_class_t c = type.getClass();
  const bool plain = c == H5T_INTEGER || c == H5T_FLOAT || (c == H5T_STRING && !H5Tis_variable_str(type.getId()));
  if (!plain) throw std::runtime_error(what + " is of an unexpected type");
  const hsize_t size = type.getSize();
  if (size == 0 || count > kMaxBytes / size) throw std::runtime_error(what + " is larger than any in-situ record");
  return static_cast<size_t>(size * count);
}

}  // namespace

std::uint64_t group_digest(const H5::Group& g) {
  ContentDigest d;
  const std::string group = g.getObjName();
  std::vector<std::string> names;
  for (hsize_t i = 0; i < g.getNumObjs(); ++i) names.push_back(g.getObjnameByIdx(i));
  std::sort(names.begin(), names.end());
  std::vector<unsigned char> buffer;
  for (const std::string& name : names) {
    if (g.childObjType(name) != H5O_TYPE_DATASET) continue;
    const H5::DataSet ds = g.openDataSet(name);
    const H5::DataType type = ds.getDataType();
    const std::vector<hsize_t> dims = dims_of(ds);
    hsize_t count = 1;
    for (const hsize_t k : dims) count = k == 0 ? 0 : (count > (hsize_t{1} << 40) / k ? (hsize_t{1} << 40) : count * k);
    buffer.resize(record_bytes(type, count, group + "/" + name));
    try {
      if (!buffer.empty()) ds.read(buffer.data(), type);
    } catch (const H5::Exception& e) {  // named: "HDF5 error in reading /observables/wall_drive/friction: ..."
      throw H5::DataSetIException("reading " + group + "/" + name, e.getDetailMsg());
    }
    d.text(name);
    d.word(type.getSize());
    d.word(dims.size());
    for (const hsize_t k : dims) d.word(k);
    d.bytes(buffer.data(), buffer.size());
  }
  std::vector<std::string> attrs;
  for (int i = 0; i < g.getNumAttrs(); ++i) attrs.push_back(g.openAttribute(static_cast<unsigned>(i)).getName());
  std::sort(attrs.begin(), attrs.end());
  for (const std::string& name : attrs) {
    if (name == layout::kGroupDigestAttr) continue;
    const H5::Attribute a = g.openAttribute(name);
    const H5::DataType type = a.getDataType();
    buffer.resize(record_bytes(type, static_cast<hsize_t>(a.getSpace().getSimpleExtentNpoints()),
                               group + " attribute " + name));
    if (!buffer.empty()) a.read(type, buffer.data());
    d.text(name);
    d.text(std::string_view(reinterpret_cast<const char*>(buffer.data()), buffer.size()));
  }
  return d.value();
}

void seal_group(H5::Group& g) {
  set_attr(g, layout::kGroupDigestAttr, group_digest(g), PredType::NATIVE_UINT64);
}

void check_group_seal(const H5::Group& g, const std::string& file, bool required) {
  if (!g.attrExists(layout::kGroupDigestAttr)) {
    if (!required) return;
    throw std::runtime_error(file + ": " + g.getObjName() + " has no digest (its format has one): the file is damaged");
  }
  if (get_attr<std::uint64_t>(g, layout::kGroupDigestAttr, PredType::NATIVE_UINT64) != group_digest(g))
    throw std::runtime_error(file + ": " + g.getObjName() +
                             " does not match its digest: the file is damaged (or the run was killed while it "
                             "was rewritten at a checkpoint: --resume writes it again)");
}

bool file_complete(const H5::H5File& f) {
  const H5::Group root = f.openGroup("/");
  return root.attrExists(layout::kCompleteAttr) && get_attr<int>(root, layout::kCompleteAttr, PredType::NATIVE_INT) == 1;
}

int file_format(const H5::H5File& f) {
  const H5::Group root = f.openGroup("/");
  return root.attrExists(layout::kFormatAttr) ? get_attr<int>(root, layout::kFormatAttr, PredType::NATIVE_INT) : 0;
}

void make_series(H5::H5File& f, const std::string& path, const H5::DataType& type, std::vector<hsize_t> inner) {
  H5::Group g = ensure_group(f, path);
  make_growing(g, layout::kStep, PredType::STD_I64LE, {}, 256);
  make_growing(g, layout::kTime, PredType::IEEE_F64LE, {}, 256);
  // Frames deflated: Fletcher-32 passes a zeroed chunk (the sum of zeros is
  // zero), zlib does not (no stream starts with zeros; its Adler-32 checks
  // the frame's bytes). A frame's chunk is written once, never rewritten.
  make_growing(g, layout::kValue, type, inner, inner.empty() ? 256 : 1, !inner.empty());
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

void copy_series(const H5::H5File& from, H5::H5File& to, const std::string& path, hsize_t rows) {
  const H5::Group src = from.openGroup(path);
  H5::Group dst = to.openGroup(path);
  for (const char* name : {layout::kStep, layout::kTime, layout::kValue}) {
    H5::DataSet out = dst.openDataSet(name);
    copy_rows(src.openDataSet(name), out, rows);
  }
}

std::string checkpoint_slot_name(long seq) {
  return std::string(layout::kCheckpoint) + "/" + layout::checkpoint::kSlotPrefix + std::to_string(seq % 2);
}

namespace {

// The digest of a slot's scalar attributes, its seq taken as `seq`.
std::uint64_t slot_digest(const H5::Group& g, long seq) {
  namespace cp = layout::checkpoint;
  std::map<std::string, std::string> kv{{cp::kSeq, std::to_string(seq)}};
  for (const char* name : {cp::kStep, cp::kFrames, cp::kWallRows, cp::kSortedStep})
    if (g.attrExists(name)) kv[name] = std::to_string(get_attr<long>(g, name, PredType::NATIVE_LONG));
  if (g.attrExists(cp::kVibrating))
    kv[cp::kVibrating] = std::to_string(get_attr<int>(g, cp::kVibrating, PredType::NATIVE_INT));
  if (g.attrExists(cp::kTime)) {
    char hex[40];
    std::snprintf(hex, sizeof hex, "%a", get_attr<double>(g, cp::kTime, PredType::NATIVE_DOUBLE));
    kv[cp::kTime] = hex;
  }
  return std::stoull(text_digest(kv), nullptr, 16);
}

}  // namespace

void seal_checkpoint_slot(H5::Group& g, long seq) {
  set_attr(g, layout::checkpoint::kDigest, slot_digest(g, seq), PredType::NATIVE_UINT64);
  set_attr(g, layout::checkpoint::kSeq, seq, PredType::NATIVE_LONG);
}

std::pair<std::string, long> newest_checkpoint_slot(const H5::H5File& f) {
  std::pair<std::string, long> best{"", -1};
  for (int s = 0; s < 2; ++s) {
    const std::string name = checkpoint_slot_name(s);
    try {
      if (!f.nameExists(name)) continue;
      const H5::Group g = f.openGroup(name);
      if (!g.attrExists(layout::checkpoint::kSeq)) continue;
      const long seq = get_attr<long>(g, layout::checkpoint::kSeq, PredType::NATIVE_LONG);
      if (seq < 0) continue;
      if (g.attrExists(layout::checkpoint::kDigest) &&
          get_attr<std::uint64_t>(g, layout::checkpoint::kDigest, PredType::NATIVE_UINT64) != slot_digest(g, seq))
        continue;  // a changed attribute: the slot says no longer what was sealed
      if (seq > best.second) best = {name, seq};
    } catch (const H5::Exception&) {
      // A slot whose header fails its checksum (a torn write): the other one stands.
    }
  }
  return best;
}

namespace {

thread_local std::string last_error;

herr_t record_error(hid_t stack, void*) {
  last_error.clear();
  H5Ewalk2(
      stack, H5E_WALK_UPWARD,
      [](unsigned n, const H5E_error2_t* e, void*) -> herr_t {
        if (n == 0 && e->desc) last_error = e->desc;
        return 0;
      },
      nullptr);
  return 0;
}

}  // namespace

void record_errors() {
  last_error.clear();
  H5Eset_auto2(H5E_DEFAULT, record_error, nullptr);
}

std::string locked_text() {
  return "the file is open for writing in another process (HDF5's file lock): a run still being written? "
         "Wait for it to end, or read a copy of the file";
}

bool locked_elsewhere(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  // Shared: it conflicts with a writer's exclusive lock only, not with readers'.
  const bool locked = ::flock(fd, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  ::close(fd);
  return locked;
}

std::string error_text(const H5::Exception& e) {
  // HDF5's words for another process's lock on the file ("unable to lock
  // file, errno = 11"): say what it means here.
  if (last_error.find("unable to lock file") != std::string::npos) return locked_text();
  return "HDF5 error in " + e.getFuncName() + ": " + e.getDetailMsg() + (last_error.empty() ? "" : " (" + last_error + ")");
}

}  // namespace drumseg::sim::hdf5
