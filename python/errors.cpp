#include "errors.h"

#include <boost/program_options/errors.hpp>
#include <filesystem>
#include <fstream>
#include <ios>
#include <stdexcept>

#include "options/option_table.h"

namespace drumseg::python {

namespace py = pybind11;

void register_error_translators() {
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const py::builtin_exception&) {
      throw;  // pybind11's own (StopIteration, ...), derived from std::runtime_error
    } catch (const boost::program_options::error& e) {
      PyErr_SetString(PyExc_ValueError, options::error_text(e).c_str());
    } catch (const std::invalid_argument& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const std::domain_error& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const std::out_of_range& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const std::filesystem::filesystem_error& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    } catch (const std::ios_base::failure& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    } catch (const std::runtime_error& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    }
    // Anything else goes on to pybind11's own translators.
  });
}

namespace {

[[noreturn]] void raise(PyObject* type, const std::string& path, const char* what) {
  PyErr_Format(type, "%s%s", path.c_str(), what);
  throw py::error_already_set();
}

}  // namespace

void check_readable(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const auto status = fs::status(path, ec);
  if (!fs::exists(status)) raise(PyExc_FileNotFoundError, path, ": no such file");
  if (fs::is_directory(status)) raise(PyExc_IsADirectoryError, path, ": is a directory, not a trajectory file");
  if (!std::ifstream(path)) raise(PyExc_PermissionError, path, ": cannot be opened for reading");
}

io::WarningSink python_warnings() {
  return [](const std::string& message) {
    py::gil_scoped_acquire gil;
    if (PyErr_WarnEx(PyExc_RuntimeWarning, message.c_str(), 1) < 0) throw py::error_already_set();
  };
}

}  // namespace drumseg::python
