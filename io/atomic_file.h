// A text file written whole or not at all: the text goes to PATH.partial,
// which commit() renames to PATH once it has been written and closed
// without error; a file never committed (an error, a full disk) leaves
// PATH as it was and no .partial behind. A failed write names the file and
// the system's reason ("No space left on device").
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

namespace drumseg::io {

class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path path);
  ~AtomicFile();
  AtomicFile(AtomicFile&&) noexcept;
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  AtomicFile& operator=(AtomicFile&&) = delete;

  std::ofstream& stream() { return out_; }
  // Flushes, closes and renames; throws std::runtime_error naming the file.
  void commit();

 private:
  std::filesystem::path path_, partial_;
  std::ofstream out_;
  bool done_ = false;
};

// `text` as the whole content of `path`, through an AtomicFile.
void write_whole_file(const std::filesystem::path& path, const std::string& text);

}  // namespace drumseg::io
