// The HDF5 helpers the trajectory writer, the checkpoint and the readers of
// /parameters share: groups made on demand, checksummed (Fletcher-32)
// datasets that grow by rows, attributes, H5MD time series, and one error
// translation (an HDF5 exception becomes a std::runtime_error naming the
// file).
#pragma once

#include <H5Cpp.h>

#include <cstdint>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace drumseg::sim::hdf5 {

// The group at `path`, creating it and its parents when missing.
H5::Group ensure_group(H5::H5File& f, const std::string& path);

// A chunked dataset whose first dimension grows: shape [rows][inner...];
// `compress`: shuffled and deflated (the checkpoints' grain arrays, a third
// of their size; the frames, whose zeroed chunks zlib refuses).
H5::DataSet make_growing(H5::Group& g, const std::string& name, const H5::DataType& type, std::vector<hsize_t> inner,
                         hsize_t chunk_rows, bool compress = false);
// A fixed [n] dataset in one checksummed chunk.
H5::DataSet make_fixed(H5::Group& g, const std::string& name, const H5::DataType& type, hsize_t n);

std::vector<hsize_t> dims_of(const H5::DataSet& ds);

// The transfer property the writer uses for its own partial chunks: no
// checksum check (a kill during a chunk's write can leave a checksum that no
// longer matches although every row the run keeps is intact, and HDF5 reads
// a chunk before writing part of it).
const H5::DSetMemXferPropList& unchecked();

void append_rows(H5::DataSet& ds, const void* data, hsize_t rows, const H5::DataType& mem_type);
// Replaces the whole content of a resizable [rows][cols] dataset (created
// when missing). Its old chunks are dropped first, so that none is read back.
void write_resizable(H5::Group& g, const std::string& name, const void* data, hsize_t rows, hsize_t cols,
                     const H5::DataType& file_type, const H5::DataType& mem_type, bool compress = false);
// Appends the first `rows` rows of `from` to `to`, in blocks, without
// decoding them into numbers. Refuses (std::runtime_error naming the
// dataset) a `from` whose rows differ from `to`'s in shape or element size,
// that has fewer rows, or whose chunks before the one holding the last kept
// row fail their checksum. That last chunk is read without the check: a kill
// can cut its write, leaving its checksum stale while the kept rows are intact.
void copy_rows(const H5::DataSet& from, H5::DataSet& to, hsize_t rows);
// float64 [rows][cols] from v (v.size() / cols rows), written whole;
// deflated (as make_growing's `compress`) so that a zeroed chunk, which
// passes Fletcher-32, is a read error and not zeros (a wall drive of 0 ± 0).
void put_doubles(H5::Group& g, const std::string& name, const std::vector<double>& v, hsize_t cols = 1,
                 bool compress = true);
std::vector<double> get_doubles(const H5::Group& g, const std::string& name);

template <class T>
std::vector<T> read_all(const H5::DataSet& ds, const H5::DataType& mem_type) {
  hsize_t total = 1;
  for (auto d : dims_of(ds)) total *= d;
  std::vector<T> out(total);
  if (total > 0) ds.read(out.data(), mem_type);
  return out;
}

template <class T>
void set_attr(H5::H5Object& obj, const std::string& name, const T& value, const H5::DataType& type) {
  H5::Attribute a = obj.attrExists(name) ? obj.openAttribute(name)
                                         : obj.createAttribute(name, type, H5::DataSpace(H5S_SCALAR));
  a.write(type, &value);
}
// While one is alive, a watchdog ends the process (exit 1, one line on
// stderr naming `what`) if it lives longer than the read time bound: HDF5
// loops for ever on some damaged metadata (a zeroed global heap, where its
// variable-length strings live), and a loop inside it cannot be interrupted.
// The bound is DRUMSEG_READ_TIME_BOUND seconds (default 60).
class ReadTimeBound {
 public:
  explicit ReadTimeBound(std::string what);
  ~ReadTimeBound();
  ReadTimeBound(const ReadTimeBound&) = delete;
  ReadTimeBound& operator=(const ReadTimeBound&) = delete;

 private:
  struct Watch;
  std::unique_ptr<Watch> watch_;
};
// A string attribute's text; std::runtime_error naming it when it is not a
// string or its variable-length text is missing (a cut or damaged heap).
std::string string_value(const H5::Attribute& a);
// Leaves an attribute that already holds `value` alone: a string attribute
// rewritten moves through HDF5's global heap, which other attributes share.
void set_str_attr(H5::H5Object& obj, const std::string& name, const std::string& value);
// A key -> value map as one uint8 dataset ("key\0value\0" ...): raw data of
// its own, written in place of a checkpoint slot's attributes' strings.
void put_string_map(H5::Group& g, const std::string& name, const std::map<std::string, std::string>& kv);
std::map<std::string, std::string> get_string_map(const H5::Group& g, const std::string& name);
template <class T>
T get_attr(const H5::H5Object& obj, const std::string& name, const H5::DataType& type) {
  T v{};
  obj.openAttribute(name).read(type, &v);
  return v;
}
// Every variable-length string attribute of `g`, by name.
std::map<std::string, std::string> string_attributes(const H5::Group& g);

// /parameters carries a digest of its text (FNV-1a 64 of every key and
// value in order, as 16 hex digits) in the attribute kDigestAttr, so that a
// changed byte in a value (HDF5 checksums no attribute of these files) is
// refused instead of run with, say, mu = 0.78.
inline constexpr const char* kDigestAttr = "drumseg.digest";
std::string text_digest(const std::map<std::string, std::string>& kv);
// (Re)writes g's digest over its other string attributes.
void seal_parameters(H5::Group& g);
// g's string attributes without the digest; throws std::runtime_error
// naming `file` when the digest does not match them. A group without one (files written
// before it) is read as it is.
std::map<std::string, std::string> checked_parameters(const H5::Group& g, const std::string& file);

// The in-situ groups (layout::kGroupDigestAttr): a digest of their
// datasets (name, element size, shape, bytes as stored, in name order) and of
// their other attributes (name and bytes); numbers and fixed-length text
// only (anything else is refused as damage). seal_group (re)writes it;
// check_group_seal throws std::runtime_error naming `file` and the group when
// it does not match, or when it is missing and `required`.
std::uint64_t group_digest(const H5::Group& g);
void seal_group(H5::Group& g);
void check_group_seal(const H5::Group& g, const std::string& file, bool required);
// The root's layout::kFormatAttr (0 when there is none).
int file_format(const H5::H5File& f);
// The root's layout::kCompleteAttr is 1 (the run finished).
bool file_complete(const H5::H5File& f);

// An H5MD time series group at `path`: step, time and value[frames][inner...].
void make_series(H5::H5File& f, const std::string& path, const H5::DataType& type, std::vector<hsize_t> inner);
void append_series(H5::H5File& f, const std::string& path, long step, double time, const void* value,
                   const H5::DataType& mem_type);
// Appends the first `rows` frames of the series at `path` of `from` to the
// same (existing) series of `to`.
void copy_series(const H5::H5File& from, H5::H5File& to, const std::string& path, hsize_t rows);

// Seals a written slot: its digest (layout::checkpoint::kDigest), then seq.
void seal_checkpoint_slot(H5::Group& g, long seq);
// The group of the checkpoint slot with the highest valid seq (>= 0; a slot
// whose attributes do not match its digest is not valid) and that seq; an
// empty name and -1 when there is none.
std::pair<std::string, long> newest_checkpoint_slot(const H5::H5File& f);
// The group of the slot that checkpoint `seq` goes to.
std::string checkpoint_slot_name(long seq);

// Silences HDF5's printing of errors, keeping the innermost description of
// the last failed call (where it was detected, e.g. "unable to load object
// header"). HDF5 clears its error stack at the next API call (a destructor
// while the C++ exception unwinds), so the automatic error handler records it.
void record_errors();
// What drumseg says of a file another process holds open through HDF5.
std::string locked_text();
// True when another process holds the file open through HDF5 (the flock
// HDF5 takes; none when that process set HDF5_USE_FILE_LOCKING=FALSE).
bool locked_elsewhere(const std::string& path);
// "HDF5 error in FUNCTION: DETAIL (INNERMOST)" for an exception thrown after
// record_errors(); locked_text() for another process's lock.
std::string error_text(const H5::Exception& e);

// f() with HDF5's own printing off; an H5::Exception becomes a
// std::runtime_error "PATH: HDF5 error in FUNCTION: DETAIL (INNERMOST)".
template <class F>
auto with_hdf5_errors(const std::string& path, F&& f) {
  try {
    record_errors();
    return f();
  } catch (const H5::Exception& e) {
    const std::string text = error_text(e);
    // Errors left on HDF5's stack when a worker thread ends make the
    // library print "infinite loop closing library" at exit.
    H5Eclear2(H5E_DEFAULT);
    throw std::runtime_error(path + ": " + text);
  }
}

}  // namespace drumseg::sim::hdf5
