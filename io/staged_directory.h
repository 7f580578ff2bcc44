// A directory of outputs written whole or not at all. The files go to a
// hidden stage inside it, NAME/.drumseg-partial-PID-XXXXXX (inside, so that
// the moves stay on one filesystem and need no rights on NAME's parent);
// commit() checks that every file can take its place, then moves each into
// NAME (files in subdirectories first, the top-level ones last, so an index
// file never names a figure that is not there yet) and removes the stage.
// Files of NAME that the stage does not hold stay. An error before commit()
// (a full disk, a failed figure) leaves NAME's files as they were and no
// stage behind (NAME itself is created if it was missing); stages of
// processes that are gone (a kill) are removed by the next one. Not
// guaranteed: a kill, or a rename failing, within the moves (milliseconds)
// can leave part old and part new.
#pragma once

#include <filesystem>
#include <vector>

namespace drumseg::io {

class StagedDirectory {
 public:
  // Creates NAME if missing and the stage in it; throws std::runtime_error
  // naming what it could not create.
  explicit StagedDirectory(std::filesystem::path target);
  ~StagedDirectory();
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;

  // Where to write.
  const std::filesystem::path& path() const { return stage_; }
  const std::filesystem::path& target() const { return target_; }
  // Moves the files into the target; returns their paths relative to it.
  // Throws std::runtime_error naming the file, before any move when a
  // file's place is taken by something that is not a file (a directory).
  std::vector<std::filesystem::path> commit();

 private:
  std::filesystem::path target_, stage_;
  bool done_ = false;
};

}  // namespace drumseg::io
