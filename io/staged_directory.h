// A directory of outputs written whole or not at all. The files go to a
// hidden sibling, .NAME.partial-PID; commit() moves each into NAME (files
// in subdirectories first, the top-level ones last, so an index file never
// names a figure that is not there yet) and removes the sibling. Files of
// NAME that the stage does not hold stay. An error before commit() (a full
// disk, a failed figure) leaves NAME as it was and no sibling behind; a
// kill leaves NAME as it was, or — only within the renames, which take
// milliseconds — part old and part new.
#pragma once

#include <filesystem>
#include <vector>

namespace drumseg::io {

class StagedDirectory {
 public:
  // Creates the sibling; throws std::runtime_error naming it.
  explicit StagedDirectory(std::filesystem::path target);
  ~StagedDirectory();
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;

  // Where to write.
  const std::filesystem::path& path() const { return stage_; }
  const std::filesystem::path& target() const { return target_; }
  // Moves the files into the target (created if missing); returns their
  // paths relative to it. Throws std::runtime_error naming the file.
  std::vector<std::filesystem::path> commit();

 private:
  std::filesystem::path target_, stage_;
  bool done_ = false;
};

}  // namespace drumseg::io
