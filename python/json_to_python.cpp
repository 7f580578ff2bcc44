#include "json_to_python.h"

#include <pybind11/numpy.h>

#include <cmath>
#include <string>
#include <vector>

namespace drumseg::python {
namespace {

namespace py = pybind11;
using Json = nlohmann::ordered_json;

enum class Kind { floats, integers, bools, other };

// What numpy array an array of scalars fits; `other` for anything else.
Kind kind_of(const Json& array) {
  if (array.empty()) return Kind::floats;
  bool all_int = true, all_bool = true, all_number = true, any_number = false;
  for (const auto& v : array) {
    all_bool = all_bool && v.is_boolean();
    all_int = all_int && v.is_number_integer();
    all_number = all_number && (v.is_number() || v.is_null());
    any_number = any_number || v.is_number();
  }
  if (all_bool) return Kind::bools;
  if (all_int) return Kind::integers;
  return all_number && any_number ? Kind::floats : Kind::other;
}

double number(const Json& v) { return v.is_null() ? std::nan("") : v.get<double>(); }

py::object numeric_array(const Json& array, Kind kind) {
  const auto n = static_cast<py::ssize_t>(array.size());
  if (kind == Kind::bools) {
    py::array_t<bool> a(n);
    auto w = a.mutable_unchecked<1>();
    for (py::ssize_t i = 0; i < n; ++i) w(i) = array[static_cast<size_t>(i)].get<bool>();
    return a;
  }
  if (kind == Kind::integers) {
    py::array_t<long long> a(n);
    auto w = a.mutable_unchecked<1>();
    for (py::ssize_t i = 0; i < n; ++i) w(i) = array[static_cast<size_t>(i)].get<long long>();
    return a;
  }
  py::array_t<double> a(n);
  auto w = a.mutable_unchecked<1>();
  for (py::ssize_t i = 0; i < n; ++i) w(i) = number(array[static_cast<size_t>(i)]);
  return a;
}

// A non-empty array of equally long numeric arrays as a 2-D float64 array.
bool is_matrix(const Json& array) {
  if (array.empty() || !array.front().is_array() || array.front().empty()) return false;
  const size_t cols = array.front().size();
  for (const auto& row : array)
    if (!row.is_array() || row.size() != cols || kind_of(row) == Kind::other || kind_of(row) == Kind::bools)
      return false;
  return true;
}

py::object matrix(const Json& array) {
  const auto rows = static_cast<py::ssize_t>(array.size());
  const auto cols = static_cast<py::ssize_t>(array.front().size());
  py::array_t<double> a({rows, cols});
  auto w = a.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < rows; ++i)
    for (py::ssize_t k = 0; k < cols; ++k) w(i, k) = number(array[static_cast<size_t>(i)][static_cast<size_t>(k)]);
  return a;
}

}  // namespace

py::object to_python(const Json& j) {
  switch (j.type()) {
    case Json::value_t::null:
      return py::none();
    case Json::value_t::boolean:
      return py::bool_(j.get<bool>());
    case Json::value_t::number_integer:
      return py::int_(j.get<long long>());
    case Json::value_t::number_unsigned:
      return py::int_(j.get<unsigned long long>());
    case Json::value_t::number_float:
      return py::float_(j.get<double>());
    case Json::value_t::string:
      return py::str(j.get<std::string>());
    case Json::value_t::object: {
      py::dict d;
      for (const auto& [key, value] : j.items()) d[py::str(key)] = to_python(value);
      return d;
    }
    case Json::value_t::array: {
      const Kind kind = kind_of(j);
      if (kind != Kind::other) return numeric_array(j, kind);
      if (is_matrix(j)) return matrix(j);
      py::list l;
      for (const auto& v : j) l.append(to_python(v));
      return l;
    }
    default:
      return py::none();  // binary values: the module's JSON has none
  }
}

py::dict to_columns(const Json& records) {
  py::dict columns;
  if (records.empty()) return columns;
  const py::module_ numpy = py::module_::import("numpy");
  for (const auto& [key, first] : records.front().items()) {
    Json column = Json::array();
    for (const auto& r : records) column.push_back(r.at(key));
    py::object values = to_python(column);
    if (py::isinstance<py::list>(values)) values = numpy.attr("array")(values);
    columns[py::str(key)] = values;
  }
  return columns;
}

}  // namespace drumseg::python
