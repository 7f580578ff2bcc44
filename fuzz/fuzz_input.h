// Shared by the fuzz harnesses: the readers take file paths, so each input
// is written to one scratch file per process (overwritten every run); and
// what counts as a clean refusal of bad input.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <new>
#include <stdexcept>
#include <string>

namespace drumseg::fuzz {

inline std::string scratch_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("drumseg-fuzz-" + std::to_string(getpid()) + "-" + name)).string();
}

inline std::string write_scratch(const std::string& name, const uint8_t* data, size_t size) {
  const std::string path = scratch_path(name);
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data),
                                                                 static_cast<std::streamsize>(size));
  return path;
}

// Runs f: a result or an exception naming the bad input are fine. Running out
// of memory or a container's length_error means a size was taken from the
// file rather than from what it holds (a 200-byte dump asking for 12 GB):
// that is a bug, as is any crash.
template <class F>
void expect_result_or_error(F&& f) {
  try {
    f();
  } catch (const std::bad_alloc&) {
    __builtin_trap();
  } catch (const std::length_error&) {
    __builtin_trap();
  } catch (const std::exception&) {
  }
}

}  // namespace drumseg::fuzz
