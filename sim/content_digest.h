// A 64-bit digest of stored content: FNV-1a 64 taken over 8-byte words
// (bytes in groups of eight, the last group zero-padded), each word first
// mixed by splitmix64's finaliser. Each step is a bijection of the state, so
// one changed word always changes the digest; the mixing keeps changes in
// two words (two flipped sign bits) from cancelling. Unlike Fletcher-32, the
// digest of zeros is not zero, and it is taken over what the reader gets
// (after HDF5's filters and chunk index), so a zeroed chunk or a chunk
// pointer redirected to other valid data is refused.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string_view>

namespace drumseg::sim {

class ContentDigest {
 public:
  void word(uint64_t w) { h_ = (h_ ^ mix(w)) * 1099511628211ull; }
  void real(double d) {
    uint64_t w;
    std::memcpy(&w, &d, sizeof w);
    word(w);
  }
  void bytes(const void* data, size_t size) {
    const auto* p = static_cast<const unsigned char*>(data);
    size_t i = 0;
    for (; i + 8 <= size; i += 8) {
      uint64_t w;
      std::memcpy(&w, p + i, sizeof w);
      word(w);
    }
    if (i < size) {
      uint64_t w = 0;
      std::memcpy(&w, p + i, size - i);
      word(w);
    }
  }
  // Its length first, so that "ab" + "c" and "a" + "bc" differ.
  void text(std::string_view s) {
    word(s.size());
    bytes(s.data(), s.size());
  }
  uint64_t value() const { return h_; }

 private:
  static uint64_t mix(uint64_t z) {
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  uint64_t h_ = 14695981039346656037ull;
};

}  // namespace drumseg::sim
