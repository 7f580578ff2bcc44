// Shared by the fuzz harnesses: the readers take file paths, so each input
// is written to one scratch file per process (overwritten every run).
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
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

}  // namespace drumseg::fuzz
