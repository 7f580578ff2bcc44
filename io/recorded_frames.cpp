#include "recorded_frames.h"

#include <utility>

namespace drumseg::io {

namespace {

size_t array_bytes(const Frame& f) {
  size_t n = 0;
  for (const auto* v : {&f.x, &f.y, &f.z, &f.vx, &f.vy, &f.vz, &f.vz_lab}) n += v->size() * sizeof(double);
  return n;
}

}  // namespace

RecordedFrames::RecordedFrames(const FrameSource& source, size_t budget_bytes)
    : grains_(source.grains()), drum_(source.drum()), path_(source.path()), budget_bytes_(budget_bytes) {}

bool RecordedFrames::keep(Frame&& frame) {
  if (over_budget_) return false;
  bytes_ += array_bytes(frame);
  if (bytes_ > budget_bytes_) {
    over_budget_ = true;
    std::vector<Frame>().swap(frames_);
    return false;
  }
  frames_.push_back(std::move(frame));
  return true;
}

bool RecordedFrames::next(Frame& frame) {
  if (next_ >= frames_.size()) return false;
  frame = std::move(frames_[next_++]);
  return true;
}

TimeRange RecordedFrames::time_range() {
  TimeRange r;
  if (frames_.empty()) return r;
  r.first = frames_.front().time;
  r.last = frames_.back().time;
  r.frames = static_cast<long>(frames_.size());
  return r;
}

}  // namespace drumseg::io
