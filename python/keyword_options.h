// Python keyword arguments -> the command line's options, parsed by the same
// Boost.Program_options descriptions (schema/analysis_options.h), so that the module
// accepts exactly the options of `drumseg analyze` / `classify`, with their
// defaults, checks and messages, and follows them when they change.
// Spelling: the option's name with '-' written '_' (steady_window=5 is
// --steady-window 5); a trailing '_' is dropped (from_=2 is --from 2, as
// `from` is a Python keyword). Values: numbers and strings as written
// (str()); lists and tuples as comma lists (heavy_types=[2, 3] is
// --heavy-types 2,3); True for a switch, False or None leaves the option out.
#pragma once

#include <pybind11/pybind11.h>

#include <boost/program_options.hpp>

namespace drumseg::python {

// Throws std::invalid_argument naming an unknown keyword and the allowed ones;
// Boost.Program_options errors (a value that is not a number) propagate.
boost::program_options::variables_map parse_keywords(const pybind11::kwargs& kwargs,
                                                     const boost::program_options::options_description& options);

}  // namespace drumseg::python
