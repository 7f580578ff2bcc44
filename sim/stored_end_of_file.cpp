#include "stored_end_of_file.h"

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>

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
  unsigned char sb[64] = {};
  {
    std::ifstream in(path, std::ios::binary);
    if (!in.read(reinterpret_cast<char*>(sb), sizeof sb)) return false;
  }
  if (std::memcmp(sb, kSignature, sizeof kSignature) != 0) return false;
  // Superblock layout (HDF5 file format spec, "Superblock"): where the base
  // address and the end-of-file address are, and where the size of offsets is.
  int offsets_at = 0, base_at = 0, eof_at = 0;
  switch (sb[8]) {
    case 0: offsets_at = 13, base_at = 24, eof_at = 40; break;
    case 1: offsets_at = 13, base_at = 28, eof_at = 44; break;
    case 2:
    case 3: offsets_at = 9, base_at = 12, eof_at = 28; break;
    default: return false;
  }
  if (sb[offsets_at] != 8) return false;
  const uint64_t end = little_endian_u64(sb + base_at) + little_endian_u64(sb + eof_at);
  std::error_code ec;
  const uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec || size >= end) return false;
  std::filesystem::resize_file(path, end);
  return true;
}

}  // namespace drumseg::sim
