#include "stored_end_of_file.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <limits>

namespace drumseg::sim {

namespace {

uint64_t little_endian_u64(const unsigned char* p) {
  uint64_t v = 0;
  for (int k = 7; k >= 0; --k) v = (v << 8) | p[k];
  return v;
}

}  // namespace

bool extend_to_stored_end_of_file(const std::string& path) {
  static constexpr unsigned char kSignature[8] = {0x89, 'H', 'D', 'F', '\r', '\n', 0x1a, '\n'};
  const int fd = ::open(path.c_str(), O_RDWR | O_CLOEXEC);
  if (fd < 0) return false;
  // HDF5 holds an flock on a file it has open (exclusive for a writer): a
  // run being written is never touched. The check and the extension happen
  // under this lock, so the file cannot grow between them.
  const auto done = [fd](bool extended) {
    ::close(fd);  // releases the lock
    return extended;
  };
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) return done(false);
  unsigned char sb[64] = {};
  if (::pread(fd, sb, sizeof sb, 0) != static_cast<ssize_t>(sizeof sb)) return done(false);
  if (std::memcmp(sb, kSignature, sizeof kSignature) != 0) return done(false);
  // Superblock layout (HDF5 file format spec, "Superblock"): where the base
  // address and the end-of-file address are, and where the size of offsets is.
  int offsets_at = 0, base_at = 0, eof_at = 0;
  switch (sb[8]) {
    case 0: offsets_at = 13, base_at = 24, eof_at = 40; break;
    case 1: offsets_at = 13, base_at = 28, eof_at = 44; break;
    case 2:
    case 3: offsets_at = 9, base_at = 12, eof_at = 28; break;
    default: return done(false);
  }
  if (sb[offsets_at] != 8) return done(false);
  const uint64_t end = little_endian_u64(sb + base_at) + little_endian_u64(sb + eof_at);
  struct stat st {};
  if (::fstat(fd, &st) != 0 || static_cast<uint64_t>(st.st_size) >= end ||
      end > static_cast<uint64_t>(std::numeric_limits<off_t>::max()))
    return done(false);
  return done(::ftruncate(fd, static_cast<off_t>(end)) == 0);
}

}  // namespace drumseg::sim
