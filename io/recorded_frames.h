// The frames of a source kept in memory, up to a byte budget, and replayed
// as a FrameSource: a file read once for the steady-state detector is then
// analysed without being read (for a gzip dump: inflated) a second time.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "frame.h"

namespace drumseg::io {

class RecordedFrames final : public FrameSource {
 public:
  // Takes the grains, drum and path of `source`; keeps frames up to
  // budget_bytes of their per-grain arrays.
  RecordedFrames(const FrameSource& source, size_t budget_bytes);

  // Keeps the frame (moved from). Past the budget every kept frame is
  // dropped and false returned, now and for every later frame.
  bool keep(Frame&& frame);
  // Every frame given to keep() is kept.
  bool complete() const { return !over_budget_; }

  bool next(Frame& frame) override;  // replays the kept frames once, in order, moving them out
  const GrainTable& grains() const override { return grains_; }
  const DrumDescription& drum() const override { return drum_; }
  const std::string& path() const override { return path_; }
  TimeRange time_range() override;

 private:
  GrainTable grains_;
  DrumDescription drum_;
  std::string path_;
  size_t budget_bytes_;
  size_t bytes_ = 0;
  bool over_budget_ = false;
  std::vector<Frame> frames_;
  size_t next_ = 0;
};

}  // namespace drumseg::io
