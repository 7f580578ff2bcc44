// nlohmann::json -> Python objects, so that the module hands out exactly the
// JSON the command line writes: objects become dicts (key order kept), arrays
// of numbers (null = NaN) become float64 numpy arrays (int64 when all are
// integers), rectangular arrays of such arrays 2-D ones, arrays of bools bool
// arrays; other arrays lists; null None.
#pragma once

#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>

namespace drumseg::python {

pybind11::object to_python(const nlohmann::ordered_json& j);

// An array of objects with the same keys (a table of records) as a dict of
// columns: numeric columns as numpy arrays, string columns as numpy str arrays.
pybind11::dict to_columns(const nlohmann::ordered_json& records);

}  // namespace drumseg::python
