// How the module's errors reach Python: the library's exceptions become
// ValueError (bad input: std::invalid_argument, std::domain_error,
// std::out_of_range, Boost.Program_options errors) or OSError (a file that
// cannot be read: std::runtime_error, std::ios_base::failure, filesystem
// errors), with the library's one-line message, the text the command line
// prints after "error: ". Python errors raised inside (a warning turned into
// an error) pass through unchanged.
#pragma once

#include <pybind11/pybind11.h>

#include <string>

#include "io/hdf5_reader.h"

namespace drumseg::python {

void register_error_translators();

// FileNotFoundError / IsADirectoryError / PermissionError for a path that
// is not a readable file, with the command line's wording ("PATH: no such file").
void check_readable(const std::string& path);

// Reader warnings as Python RuntimeWarnings (takes the GIL).
io::WarningSink python_warnings();

}  // namespace drumseg::python
