// The digest of one stored frame (layout::kFrameDigest): FNV-1a 64 taken
// over 8-byte words (the last one zero-padded), each first mixed by
// splitmix64's finaliser, of its step, time, drum position and phase and
// then its float32 position and velocity rows, as stored. HDF5 1.8's chunk
// index carries no checksum: a pointer redirected to another valid chunk
// gives another frame's rows under a valid Fletcher-32, which this digest
// refuses. Each step is a bijection of the state, so one changed word
// always changes the digest; the mixing keeps changes in two words (two
// flipped sign bits) from cancelling.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace drumseg::sim {

class FrameDigest {
 public:
  FrameDigest(int64_t step, double time, double drum_position, double phase) {
    word(static_cast<uint64_t>(step));
    for (const double d : {time, drum_position, phase}) {
      uint64_t w;
      std::memcpy(&w, &d, sizeof w);
      word(w);
    }
  }
  // count floats, in the order they are stored.
  void add(const float* values, size_t count) {
    size_t i = 0;
    for (; i + 2 <= count; i += 2) {
      uint64_t w;
      std::memcpy(&w, values + i, sizeof w);
      word(w);
    }
    if (i < count) {
      uint32_t tail;
      std::memcpy(&tail, values + i, sizeof tail);
      word(tail);
    }
  }
  uint64_t value() const { return h_; }

 private:
  static uint64_t mix(uint64_t z) {
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  void word(uint64_t w) { h_ = (h_ ^ mix(w)) * 1099511628211ull; }
  uint64_t h_ = 14695981039346656037ull;
};

}  // namespace drumseg::sim
