#include "atomic_file.h"

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <system_error>

namespace drumseg::io {

namespace {

[[noreturn]] void fail(const std::filesystem::path& path, int error) {
  throw std::runtime_error("cannot write " + path.string() + (error ? ": " + std::string(std::strerror(error)) : ""));
}

}  // namespace

AtomicFile::AtomicFile(std::filesystem::path path) : path_(std::move(path)), partial_(path_) {
  partial_ += ".partial";
  errno = 0;
  out_.open(partial_, std::ios::binary | std::ios::trunc);
  if (!out_) fail(path_, errno);
}

AtomicFile::AtomicFile(AtomicFile&& o) noexcept
    : path_(std::move(o.path_)), partial_(std::move(o.partial_)), out_(std::move(o.out_)), done_(o.done_) {
  o.done_ = true;
}

AtomicFile::~AtomicFile() {
  if (done_) return;
  out_.close();
  std::error_code ec;
  std::filesystem::remove(partial_, ec);
}

void AtomicFile::commit() {
  errno = 0;
  out_.flush();
  const int flush_error = errno;
  out_.close();
  if (!out_) fail(path_, flush_error ? flush_error : errno);
  std::error_code ec;
  std::filesystem::rename(partial_, path_, ec);
  if (ec) fail(path_, ec.value());
  done_ = true;
}

void write_whole_file(const std::filesystem::path& path, const std::string& text) {
  AtomicFile f(path);
  f.stream() << text;
  f.commit();
}

}  // namespace drumseg::io
