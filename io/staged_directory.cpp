#include "staged_directory.h"

#include <signal.h>
#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <stdexcept>
#include <string>
#include <system_error>

namespace drumseg::io {

namespace fs = std::filesystem;

namespace {

constexpr const char* kStagePrefix = ".drumseg-partial-";

[[noreturn]] void fail(const std::string& what, const fs::path& path, const std::error_code& ec) {
  throw std::runtime_error("cannot " + what + " " + path.string() + (ec ? ": " + ec.message() : ""));
}

// The stages in dir of processes that no longer run.
void remove_dead_stages(const fs::path& dir) {
  std::error_code ec;
  const std::string prefix = kStagePrefix;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const long pid = std::strtol(name.c_str() + prefix.size(), nullptr, 10);
    if (pid > 0 && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) fs::remove_all(e.path(), ec);
  }
}

}  // namespace

StagedDirectory::StagedDirectory(fs::path target) : target_(fs::weakly_canonical(fs::absolute(target))) {
  std::error_code ec;
  fs::create_directories(target_, ec);
  if (ec || !fs::is_directory(target_)) fail("create the directory", target_, ec);
  remove_dead_stages(target_);
  std::string pattern = (target_ / (kStagePrefix + std::to_string(::getpid()) + "-XXXXXX")).string();
  if (::mkdtemp(pattern.data()) == nullptr) fail("create", pattern, std::error_code(errno, std::generic_category()));
  stage_ = pattern;
}

StagedDirectory::~StagedDirectory() {
  std::error_code ec;
  fs::remove_all(stage_, ec);
}

std::vector<fs::path> StagedDirectory::commit() {
  if (done_) throw std::logic_error("StagedDirectory::commit called twice");
  std::vector<fs::path> files;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(stage_, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec))
    if (it->is_regular_file()) files.push_back(fs::relative(it->path(), stage_));
  if (ec) fail("read", stage_, ec);
  // Deepest first, then by name, so the order is the same on every run.
  std::stable_sort(files.begin(), files.end(), [](const fs::path& a, const fs::path& b) {
    const auto da = std::distance(a.begin(), a.end()), db = std::distance(b.begin(), b.end());
    return da != db ? da > db : a < b;
  });
  for (const auto& f : files) {
    const fs::path to = target_ / f;
    if (fs::is_directory(fs::symlink_status(to))) fail("write", to, std::make_error_code(std::errc::is_a_directory));
  }
  for (const auto& f : files) {
    const fs::path to = target_ / f;
    fs::create_directories(to.parent_path(), ec);
    if (ec) fail("create", to.parent_path(), ec);
    fs::rename(stage_ / f, to, ec);
    if (ec) fail("write", to, ec);
  }
  done_ = true;
  fs::remove_all(stage_, ec);
  return files;
}

}  // namespace drumseg::io
