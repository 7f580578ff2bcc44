#include "hdf5_io.h"

#include <algorithm>
#include <sstream>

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

void put_doubles(H5::Group& g, const std::string& name, const std::vector<double>& v, hsize_t cols) {
  write_resizable(g, name, v.data(), cols > 0 ? v.size() / cols : 0, cols, PredType::IEEE_F64LE, PredType::NATIVE_DOUBLE);
}

std::vector<double> get_doubles(const H5::Group& g, const std::string& name) {
  return read_all<double>(g.openDataSet(name), PredType::NATIVE_DOUBLE);
}

void set_str_attr(H5::H5Object& obj, const std::string& name, const std::string& value) {
  const H5::StrType type(PredType::C_S1, H5T_VARIABLE);
  if (obj.attrExists(name)) obj.removeAttr(name);
  obj.createAttribute(name, type, H5::DataSpace(H5S_SCALAR)).write(type, value);
}

std::map<std::string, std::string> string_attributes(const H5::Group& g) {
  std::map<std::string, std::string> kv;
  const H5::StrType type(PredType::C_S1, H5T_VARIABLE);
  for (int i = 0; i < g.getNumAttrs(); ++i) {
    H5::Attribute a = g.openAttribute(static_cast<unsigned>(i));
    std::string v;
    a.read(type, v);
    kv[a.getName()] = v;
  }
  return kv;
}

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

}  // namespace drumseg::sim::hdf5
