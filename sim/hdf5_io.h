// The HDF5 helpers the trajectory writer, the checkpoint and the readers of
// /parameters share: groups made on demand, checksummed (Fletcher-32)
// datasets that grow by rows, attributes, H5MD time series, and one error
// translation (an HDF5 exception becomes a std::runtime_error naming the
// file).
#pragma once

#include <H5Cpp.h>

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace drumseg::sim::hdf5 {

// The group at `path`, creating it and its parents when missing.
H5::Group ensure_group(H5::H5File& f, const std::string& path);

// A chunked dataset whose first dimension grows: shape [rows][inner...];
// `compress`: shuffled and deflated (the checkpoints' grain arrays: written
// rarely, a third of their size, so that a state file stays small).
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
// Keeps the first `rows` rows. The chunk holding the last kept rows is first
// rewritten with a fresh checksum (HDF5 reads, with the check, a chunk that
// a shrink cuts through, and a killed run may have left that one unsealed).
void truncate_rows(H5::DataSet ds, hsize_t rows);
// Replaces the whole content of a resizable [rows][cols] dataset (created
// when missing). Its old chunks are dropped first, so that none is read back.
void write_resizable(H5::Group& g, const std::string& name, const void* data, hsize_t rows, hsize_t cols,
                     const H5::DataType& file_type, const H5::DataType& mem_type, bool compress = false);
// float64 [rows][cols] from v (v.size() / cols rows).
void put_doubles(H5::Group& g, const std::string& name, const std::vector<double>& v, hsize_t cols = 1);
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
void set_str_attr(H5::H5Object& obj, const std::string& name, const std::string& value);
template <class T>
T get_attr(const H5::H5Object& obj, const std::string& name, const H5::DataType& type) {
  T v{};
  obj.openAttribute(name).read(type, &v);
  return v;
}
// Every variable-length string attribute of `g`, by name.
std::map<std::string, std::string> string_attributes(const H5::Group& g);

// An H5MD time series group at `path`: step, time and value[frames][inner...].
void make_series(H5::H5File& f, const std::string& path, const H5::DataType& type, std::vector<hsize_t> inner);
void append_series(H5::H5File& f, const std::string& path, long step, double time, const void* value,
                   const H5::DataType& mem_type);
void truncate_series(H5::H5File& f, const std::string& path, hsize_t rows);

// f() with HDF5's own printing off; an H5::Exception becomes a
// std::runtime_error "PATH: HDF5 error in FUNCTION: DETAIL".
template <class F>
auto with_hdf5_errors(const std::string& path, F&& f) {
  try {
    H5::Exception::dontPrint();
    return f();
  } catch (const H5::Exception& e) {
    throw std::runtime_error(path + ": HDF5 error in " + e.getFuncName() + ": " + e.getDetailMsg());
  }
}

}  // namespace drumseg::sim::hdf5
