#include "keyword_options.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

namespace drumseg::python {

namespace py = pybind11;
namespace po = boost::program_options;

namespace {

std::string option_name(std::string keyword) {
  if (keyword.size() > 1 && keyword.back() == '_') keyword.pop_back();
  std::replace(keyword.begin(), keyword.end(), '_', '-');
  return keyword;
}

std::string keyword_name(std::string option) {
  std::replace(option.begin(), option.end(), '-', '_');
  return option == "from" ? "from_" : option;
}

std::string allowed_keywords(const po::options_description& options) {
  std::string list;
  for (const auto& o : options.options()) list += (list.empty() ? "" : ", ") + keyword_name(o->long_name());
  return list;
}

std::string text_of(const py::handle& value) {
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    std::string joined;
    for (const auto& item : value) {
      if (!joined.empty()) joined += ',';
      joined += std::string(py::str(item));
    }
    return joined;
  }
  return py::str(value);
}

}  // namespace

po::variables_map parse_keywords(const py::kwargs& kwargs, const po::options_description& options) {
  std::vector<std::string> args;
  for (const auto& [key, value] : kwargs) {
    const std::string keyword = py::str(key);
    const std::string name = option_name(keyword);
    const auto* option = options.find_nothrow(name, false);
    if (!option)
      throw std::invalid_argument("unknown option '" + keyword + "'; allowed: " + allowed_keywords(options));
    if (value.is_none() || (py::isinstance<py::bool_>(value) && !value.cast<bool>())) continue;
    // --name=value: a value starting with '-' (phase0=-0.5) is not taken for an option.
    const bool is_switch = option->semantic()->max_tokens() == 0;
    if (py::isinstance<py::bool_>(value) && is_switch) {
      args.push_back("--" + name);
    } else {
      args.push_back("--" + name + "=" + text_of(value));
    }
  }
  po::variables_map vm;
  po::store(po::command_line_parser(args).options(options).run(), vm);
  po::notify(vm);
  return vm;
}

}  // namespace drumseg::python
