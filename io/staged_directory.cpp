#include "staged_directory.h"

#include <unistd.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <system_error>

namespace drumseg::io {

namespace fs = std::filesystem;

namespace {

fs::path without_trailing_slash(fs::path p) {
  p = p.lexically_normal();
  if (p.filename().empty() && p.has_parent_path()) p = p.parent_path();
  return p;
}

[[noreturn]] void fail(const std::string& what, const fs::path& path, const std::error_code& ec) {
  throw std::runtime_error("cannot " + what + " " + path.string() + ": " + ec.message());
}

}  // namespace

StagedDirectory::StagedDirectory(fs::path target) : target_(without_trailing_slash(std::move(target))) {
  if (target_.empty() || target_ == ".")
    target_ = fs::current_path();
  stage_ = target_.parent_path() / ("." + target_.filename().string() + ".partial-" + std::to_string(::getpid()));
  std::error_code ec;
  fs::remove_all(stage_, ec);  // left by an earlier process of the same pid
  fs::create_directories(stage_, ec);
  if (ec) fail("create", stage_, ec);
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
