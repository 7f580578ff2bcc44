// A file a test binary writes for itself, under the temporary directory and
// named by the process (CTest runs tests side by side): removed when the
// process exits, so that runs of the suite do not pile files up in /tmp.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace testing_scratch {

inline std::vector<std::string>& written() {
  struct Files {
    std::vector<std::string> paths;
    ~Files() {
      std::error_code ec;
      for (const auto& p : paths) std::filesystem::remove(p, ec);
    }
  };
  static Files files;
  return files.paths;
}

inline std::string scratch_file(const std::string& name) {
  const std::string path = (std::filesystem::temp_directory_path() / (std::to_string(getpid()) + "-" + name)).string();
  written().push_back(path);
  return path;
}

// A fresh directory under the temporary directory, named by `tag` and the
// process; removed with what it holds when `remove` is set.
inline std::filesystem::path scratch_dir(const std::string& tag) {
  const auto p = std::filesystem::temp_directory_path() / ("drumseg-" + tag + "-" + std::to_string(getpid()));
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p;
}

// The whole content of a file ("" when it cannot be read).
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace testing_scratch
