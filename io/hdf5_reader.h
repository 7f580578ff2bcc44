// Readers of drumseg HDF5 trajectories (H5MD layout, names from
// sim/trajectory_layout.h). Hdf5FrameSource streams one frame at a time (a
// hyperslab of position and velocity per frame, the scalar series in blocks),
// so its memory does not depend on the number of frames. Positions and
// velocities in the file are in the drum frame; the lab vertical velocity is
// v_z + z_vib' with z_vib' = A 2 pi f cos(psi), A = Gamma g / (2 pi f)^2 from
// /parameters (vibration.gamma, vibration.frequency, vibration.g) and psi the
// stored drum phase. A run killed while writing a frame may leave one series
// a frame longer than the others: that partial frame is skipped with a
// warning; larger mismatches, wrong shapes, unreadable data or grains far
// outside the drum (frame_check.h) throw std::runtime_error naming the file
// (and the frame). The datasets carry Fletcher-32 checksums: a corrupted
// chunk is an error naming the dataset and the frame, and next() goes on
// with the following frame when called again (one chunk per frame for
// positions and velocities, 256 frames for the time and drum series).
#pragma once

#include <H5Cpp.h>

#include <functional>
#include <memory>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "frame.h"

namespace drumseg::io {

using WarningSink = std::function<void(const std::string&)>;
// Writes "warning: MESSAGE" to std::cerr.
WarningSink stderr_warnings();

// True when the file starts with the HDF5 signature.
bool is_hdf5_file(const std::string& path);

class Hdf5FrameSource : public FrameSource {
 public:
  explicit Hdf5FrameSource(const std::string& path, WarningSink warn = stderr_warnings());
  bool next(Frame& frame) override;
  const GrainTable& grains() const override { return grains_; }
  const DrumDescription& drum() const override { return drum_; }
  const std::string& path() const override { return path_; }
  TimeRange time_range() override;
  long frames() const { return frames_; }
  bool complete() const { return complete_; }

 private:
  void load_block(long first);

  std::string path_;
  H5::H5File file_;
  H5::DataSet position_, velocity_, time_, step_, drum_position_, phase_;
  std::optional<H5::DataSet> digest_;  // files of format 4 on (sim/frame_digest.h)
  GrainTable grains_;
  DrumDescription drum_;
  long frames_ = 0;
  long cursor_ = 0;
  bool complete_ = false;
  long block_first_ = -1;
  std::vector<double> block_time_, block_drum_position_, block_phase_;
  std::vector<long> block_step_;
  std::vector<uint64_t> block_digest_;
  std::vector<float> buffer_;
};

// Rows of /observables/wall_contacts in blocks of about `block_rows`. In
// files of format 5 on, a block is whole samples (at least one), each
// checked against its digest, and rows past the last sample with a digest
// (a sample cut short by a kill) are not read.
class Hdf5WallContactSource : public WallContactSource {
 public:
  explicit Hdf5WallContactSource(const std::string& path, long block_rows = 1 << 16);
  bool next(WallContactBlock& block) override;
  long rows() const { return rows_; }                // rows read, in whole samples from format 5
  long stored_rows() const { return stored_rows_; }  // rows in every column
  bool sampled() const { return ends_.has_value(); }

 private:
  // Sample k's end row and digest, read in blocks as the rows are.
  int64_t sample_end(long k);
  uint64_t sample_digest(long k);
  void load_samples(long k);

  std::string path_;
  H5::H5File file_;
  std::vector<H5::DataSet> columns_;  // in layout::kWallColumns order
  long rows_ = 0, stored_rows_ = 0;
  long cursor_ = 0;
  long block_rows_;
  std::optional<H5::DataSet> ends_, digests_;  // the samples' (format 5 on)
  long samples_ = 0;                           // with both an end and a digest
  long next_sample_ = 0;
  long buffer_first_ = 0;
  std::vector<int64_t> end_buffer_;
  std::vector<uint64_t> digest_buffer_;
};

}  // namespace drumseg::io
