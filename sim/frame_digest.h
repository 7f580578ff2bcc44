// The digests of one stored frame (sim/content_digest.h): of its step, time,
// drum position and phase and then its float32 position and velocity rows,
// as stored (layout::kFrameDigest); and of its step, time and float32
// angular-velocity rows (layout::kSpinDigest). And of one sample of wall
// contacts (layout::kWallBlockDigest). HDF5 1.8's chunk index carries no
// checksum: a pointer redirected to another valid chunk gives another
// frame's rows under a valid Fletcher-32, which these refuse.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <span>

#include "content_digest.h"

namespace drumseg::sim {

class FrameDigest {
 public:
  FrameDigest(int64_t step, double time, double drum_position, double phase) {
    d_.word(static_cast<uint64_t>(step));
    for (const double v : {time, drum_position, phase}) d_.real(v);
  }
  // A spin digest's start.
  FrameDigest(int64_t step, double time) {
    d_.word(static_cast<uint64_t>(step));
    d_.real(time);
  }
  // count floats, in the order they are stored.
  void add(const float* values, size_t count) { d_.bytes(values, count * sizeof(float)); }
  uint64_t value() const { return d_.value(); }

 private:
  ContentDigest d_;
};

// The rows of one sample of wall contacts, column by column in the order of
// layout::kWallColumns (float64 time, phase, theta, fn, ftau; int32 grain).
// Columns as spans, so that a reader digests each sample in place.
inline uint64_t wall_block_digest(std::span<const double> time, std::span<const double> phase,
                                  std::span<const double> theta, std::span<const double> fn,
                                  std::span<const double> ftau, std::span<const int> grain) {
  ContentDigest d;
  d.word(time.size());
  for (const auto column : {time, phase, theta, fn, ftau}) d.bytes(column.data(), column.size_bytes());
  d.bytes(grain.data(), grain.size_bytes());
  return d.value();
}

}  // namespace drumseg::sim
