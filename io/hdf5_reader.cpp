#include "hdf5_reader.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iostream>
#include <limits>
#include <stdexcept>
#include <utility>

#include "frame_check.h"
#include "sim/hdf5_io.h"
#include "sim/frame_digest.h"
#include "sim/trajectory_layout.h"
#include "sim/trajectory_reader.h"

namespace drumseg::io {

namespace layout = drumseg::sim::layout;
using H5::PredType;

namespace {

constexpr long kScalarBlock = 4096;

std::vector<hsize_t> dims_of(const H5::DataSet& ds) {
  const H5::DataSpace s = ds.getSpace();
  std::vector<hsize_t> d(s.getSimpleExtentNdims());
  s.getSimpleExtentDims(d.data());
  return d;
}

template <class T>
std::vector<T> read_1d(const H5::DataSet& ds, const H5::DataType& mem, hsize_t first, hsize_t count) {
  std::vector<T> out(count);
  if (count == 0) return out;
  H5::DataSpace file_space = ds.getSpace();
  file_space.selectHyperslab(H5S_SELECT_SET, &count, &first);
  H5::DataSpace mem_space(1, &count);
  ds.read(out.data(), mem, mem_space, file_space);
  return out;
}

template <class F>
auto with_hdf5_errors(const std::string& path, const std::string& where, F&& f) {
  try {
    sim::hdf5::record_errors();
    return f();
  } catch (const H5::Exception& e) {
    throw std::runtime_error(path + ": " + where + ": " + sim::hdf5::error_text(e));
  }
}

// Reads `what` (a dataset path) for frame `frame`; an HDF5 error names both.
template <class F>
void reading(const std::string& path, long frame, const std::string& what, F&& f) {
  try {
    sim::hdf5::record_errors();
    f();
  } catch (const H5::Exception& e) {
    throw std::runtime_error(path + ": frame " + std::to_string(frame) + ": reading " + what + ": " +
                             sim::hdf5::error_text(e));
  }
}

}  // namespace

WarningSink stderr_warnings() {
  return [](const std::string& message) { std::cerr << "warning: " << message << "\n"; };
}

bool is_hdf5_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char sig[8] = {};
  in.read(sig, 8);
  return in.gcount() == 8 && std::memcmp(sig, "\x89HDF\r\n\x1a\n", 8) == 0;
}

Hdf5FrameSource::Hdf5FrameSource(const std::string& path, WarningSink warn) : path_(path) {
  with_hdf5_errors(path, "opening", [&] {
    file_ = H5::H5File(path, H5F_ACC_RDONLY);
    H5::Group root = file_.openGroup("/");
    if (!root.attrExists(layout::kFormatAttr))
      throw std::runtime_error(path + ": not a drumseg trajectory (no '" + std::string(layout::kFormatAttr) +
                               "' attribute)");
    int complete = 0;
    if (root.attrExists(layout::kCompleteAttr))
      root.openAttribute(layout::kCompleteAttr).read(PredType::NATIVE_INT, &complete);
    complete_ = complete != 0;

    for (const char* name : {layout::kSpecies, layout::kRadius, layout::kMass, layout::kPosition, layout::kVelocity,
                             layout::kDrumPosition, layout::kDrumPhase})
      if (!file_.nameExists(name)) throw std::runtime_error(path + ": missing " + std::string(name));

    const H5::DataSet species = file_.openDataSet(layout::kSpecies);
    const hsize_t n = dims_of(species).at(0);
    grains_.species = read_1d<int>(species, PredType::NATIVE_INT, 0, n);
    const H5::DataSet radius = file_.openDataSet(layout::kRadius), mass = file_.openDataSet(layout::kMass);
    if (dims_of(radius).at(0) != n || dims_of(mass).at(0) != n)
      throw std::runtime_error(path + ": species, radius and mass differ in length");
    grains_.radius = read_1d<double>(radius, PredType::NATIVE_DOUBLE, 0, n);
    grains_.mass = read_1d<double>(mass, PredType::NATIVE_DOUBLE, 0, n);
    grains_.id.resize(n);
    for (hsize_t i = 0; i < n; ++i) {
      grains_.id[i] = static_cast<long>(i);
      if (grains_.species[i] != kLight && grains_.species[i] != kHeavy)
        throw std::runtime_error(path + ": species of grain " + std::to_string(i) + " is " +
                                 std::to_string(grains_.species[i]) + " (allowed: 0 light, 1 heavy)");
    }

    const std::string pos(layout::kPosition), vel(layout::kVelocity);
    position_ = file_.openDataSet(pos + "/" + layout::kValue);
    velocity_ = file_.openDataSet(vel + "/" + layout::kValue);
    time_ = file_.openDataSet(pos + "/" + layout::kTime);
    step_ = file_.openDataSet(pos + "/" + layout::kStep);
    drum_position_ = file_.openDataSet(std::string(layout::kDrumPosition) + "/" + layout::kValue);
    phase_ = file_.openDataSet(std::string(layout::kDrumPhase) + "/" + layout::kValue);
    int format = 0;
    root.openAttribute(layout::kFormatAttr).read(PredType::NATIVE_INT, &format);
    if (file_.nameExists(layout::kFrameDigest))
      digest_ = file_.openDataSet(std::string(layout::kFrameDigest) + "/" + layout::kValue);
    else if (format >= layout::kFirstFormatWithFrameDigests)
      throw std::runtime_error(path + ": missing " + std::string(layout::kFrameDigest) + " (format " +
                               std::to_string(format) + " has one per frame)");

    for (const H5::DataSet* ds : {&position_, &velocity_}) {
      const auto d = dims_of(*ds);
      if (d.size() != 3 || d[1] != n || d[2] != 3)
        throw std::runtime_error(path + ": " + (ds == &position_ ? pos : vel) +
                                 "/value has the wrong shape (expected [frames][" + std::to_string(n) + "][3])");
    }
    long lo = std::numeric_limits<long>::max(), hi = 0;
    std::vector<const H5::DataSet*> series = {&position_, &velocity_, &time_, &step_, &drum_position_, &phase_};
    if (digest_) series.push_back(&*digest_);
    for (const H5::DataSet* ds : series) {
      const long f = static_cast<long>(dims_of(*ds).at(0));
      lo = std::min(lo, f);
      hi = std::max(hi, f);
    }
    if (hi - lo > 1)
      throw std::runtime_error(path + ": inconsistent frame counts (" + std::to_string(lo) + " to " +
                               std::to_string(hi) + ") across position, velocity, time, drum and digest series");
    if (hi != lo && warn)
      warn(path + ": frame " + std::to_string(lo) + " is only partly written (run killed?); skipped");
    frames_ = lo;
  });

  const sim::SimConfig config = sim::read_config(path);
  drum_.centre_x = 0.0;
  drum_.centre_y = 0.5 * config.drum_thickness;
  drum_.centre_z = config.drum_radius;
  drum_.radius = config.drum_radius;
  drum_.thickness = config.drum_thickness;
  drum_.lab_frame = false;
  drum_.frequency = config.frequency;
  drum_.gamma = config.gamma;
  drum_.g = config.g;
  drum_.grain_diameter = 2.0 * (grains_.radius.empty() ? 0.002 : grains_.radius.front());
  validate(drum_);
}

void Hdf5FrameSource::load_block(long first) {
  const hsize_t count = static_cast<hsize_t>(std::min(kScalarBlock, frames_ - first));
  const hsize_t f = static_cast<hsize_t>(first);
  block_first_ = -1;  // until every series of the block is read
  const std::string pos(layout::kPosition), drum(layout::kDrumPosition), phase(layout::kDrumPhase);
  reading(path_, first, pos + "/" + layout::kTime,
          [&] { block_time_ = read_1d<double>(time_, PredType::NATIVE_DOUBLE, f, count); });
  reading(path_, first, pos + "/" + layout::kStep,
          [&] { block_step_ = read_1d<long>(step_, PredType::NATIVE_LONG, f, count); });
  reading(path_, first, drum + "/" + layout::kValue,
          [&] { block_drum_position_ = read_1d<double>(drum_position_, PredType::NATIVE_DOUBLE, f, count); });
  reading(path_, first, phase + "/" + layout::kValue,
          [&] { block_phase_ = read_1d<double>(phase_, PredType::NATIVE_DOUBLE, f, count); });
  if (digest_)
    reading(path_, first, std::string(layout::kFrameDigest) + "/" + layout::kValue,
            [&] { block_digest_ = read_1d<uint64_t>(*digest_, PredType::NATIVE_UINT64, f, count); });
  block_first_ = first;
}

bool Hdf5FrameSource::next(Frame& fr) {
  if (cursor_ >= frames_) return false;
  const long k = cursor_++;  // a frame that fails to read is passed: the next call reads the one after it
  with_hdf5_errors(path_, "frame " + std::to_string(k), [&] {
    if (block_first_ < 0 || k < block_first_ || k >= block_first_ + static_cast<long>(block_time_.size()))
      load_block(k);
    const size_t j = static_cast<size_t>(k - block_first_);
    fr.time = block_time_[j];
    fr.step = block_step_[j];
    fr.drum_position = block_drum_position_[j];
    fr.phase = block_phase_[j];
    fr.drum_velocity = drum_.amplitude() * drum_.omega() * std::cos(fr.phase);
    if (!std::isfinite(fr.time) || !std::isfinite(fr.phase) || !std::isfinite(fr.drum_position))
      throw std::runtime_error(path_ + ": frame " + std::to_string(k) + ": time, phase or drum position is not finite");

    const size_t n = grains_.size();
    fr.resize(n);
    buffer_.resize(3 * n);
    hsize_t offset[3] = {static_cast<hsize_t>(k), 0, 0};
    hsize_t count[3] = {1, static_cast<hsize_t>(n), 3};
    H5::DataSpace mem_space(3, count);
    sim::FrameDigest digest(fr.step, fr.time, fr.drum_position, fr.phase);
    const auto read_vec = [&](const H5::DataSet& ds, const std::string& name, std::vector<double>& a,
                              std::vector<double>& b, std::vector<double>& c) {
      reading(path_, k, name, [&] {
        H5::DataSpace file_space = ds.getSpace();
        file_space.selectHyperslab(H5S_SELECT_SET, count, offset);
        ds.read(buffer_.data(), PredType::NATIVE_FLOAT, mem_space, file_space);
      });
      digest.add(buffer_.data(), buffer_.size());
      const float* p = buffer_.data();
      for (size_t i = 0; i < n; ++i) {
        a[i] = p[3 * i];
        b[i] = p[3 * i + 1];
        c[i] = p[3 * i + 2];
      }
    };
    read_vec(position_, std::string(layout::kPosition) + "/" + layout::kValue, fr.x, fr.y, fr.z);
    read_vec(velocity_, std::string(layout::kVelocity) + "/" + layout::kValue, fr.vx, fr.vy, fr.vz);
    if (digest_ && digest.value() != block_digest_[j])
      throw std::runtime_error(path_ + ": frame " + std::to_string(k) +
                               ": its rows do not match the frame's digest (damaged, or a chunk index pointing "
                               "at another frame's data)");
    const double vvib = fr.drum_velocity;
    for (size_t i = 0; i < n; ++i) fr.vz_lab[i] = fr.vz[i] + vvib;
    if (const std::string bad = implausible_grain(fr, grains_, drum_); !bad.empty())
      throw std::runtime_error(path_ + ": frame " + std::to_string(k) + ": " + bad);
  });
  return true;
}

TimeRange Hdf5FrameSource::time_range() {
  TimeRange r;
  r.frames = frames_;
  if (frames_ == 0) return r;
  with_hdf5_errors(path_, "reading times", [&] {
    r.first = read_1d<double>(time_, PredType::NATIVE_DOUBLE, 0, 1).at(0);
    r.last = read_1d<double>(time_, PredType::NATIVE_DOUBLE, static_cast<hsize_t>(frames_ - 1), 1).at(0);
  });
  return r;
}

Hdf5WallContactSource::Hdf5WallContactSource(const std::string& path, long block_rows)
    : path_(path), block_rows_(std::max(1L, block_rows)) {
  with_hdf5_errors(path, "opening wall contacts", [&] {
    file_ = H5::H5File(path, H5F_ACC_RDONLY);
    if (!file_.nameExists(layout::kWallContacts)) return;
    H5::Group g = file_.openGroup(layout::kWallContacts);
    long lo = std::numeric_limits<long>::max();
    for (const char* col : layout::kWallColumns) {
      if (!g.nameExists(col))
        throw std::runtime_error(path + ": missing " + std::string(layout::kWallContacts) + "/" + col);
      columns_.push_back(g.openDataSet(col));
      lo = std::min(lo, static_cast<long>(dims_of(columns_.back()).at(0)));
    }
    rows_ = stored_rows_ = lo;
    const bool required = sim::hdf5::file_format(file_) >= layout::kFirstFormatWithSeriesDigests;
    if (!g.nameExists(layout::kWallBlockEnd) || !g.nameExists(layout::kWallBlockDigest)) {
      if (required)
        throw std::runtime_error(path + ": missing " + std::string(layout::kWallContacts) + "/" +
                                 layout::kWallBlockDigest + " (its format has one per sample)");
      return;
    }
    ends_ = g.openDataSet(layout::kWallBlockEnd);
    digests_ = g.openDataSet(layout::kWallBlockDigest);
    samples_ = static_cast<long>(std::min(dims_of(*ends_).at(0), dims_of(*digests_).at(0)));
    // Each sample has a row at least.
    if (samples_ > stored_rows_)
      throw std::runtime_error(path + ": " + std::to_string(samples_) + " wall contact samples but " +
                               std::to_string(stored_rows_) + " rows: the file is damaged");
    rows_ = samples_ > 0 ? sample_end(samples_ - 1) : 0;
    if (rows_ < 0 || rows_ > stored_rows_)
      throw std::runtime_error(path + ": the last wall contact sample ends at row " + std::to_string(rows_) +
                               " of " + std::to_string(stored_rows_) + ": the file is damaged");
  });
}

void Hdf5WallContactSource::load_samples(long k) {
  constexpr long kSampleBlock = 4096;
  const hsize_t first = static_cast<hsize_t>(k), count = static_cast<hsize_t>(std::min(kSampleBlock, samples_ - k));
  with_hdf5_errors(path_, "wall contact samples from " + std::to_string(k), [&] {
    end_buffer_ = read_1d<int64_t>(*ends_, PredType::NATIVE_INT64, first, count);
    digest_buffer_ = read_1d<uint64_t>(*digests_, PredType::NATIVE_UINT64, first, count);
  });
  buffer_first_ = k;
}

int64_t Hdf5WallContactSource::sample_end(long k) {
  if (k < buffer_first_ || k >= buffer_first_ + static_cast<long>(end_buffer_.size())) load_samples(k);
  return end_buffer_[static_cast<size_t>(k - buffer_first_)];
}

uint64_t Hdf5WallContactSource::sample_digest(long k) {
  if (k < buffer_first_ || k >= buffer_first_ + static_cast<long>(digest_buffer_.size())) load_samples(k);
  return digest_buffer_[static_cast<size_t>(k - buffer_first_)];
}

bool Hdf5WallContactSource::next(WallContactBlock& b) {
  if (cursor_ >= rows_) return false;
  const hsize_t first = static_cast<hsize_t>(cursor_);
  hsize_t count = static_cast<hsize_t>(std::min(block_rows_, rows_ - cursor_));
  // Samples [next_sample_, last) make the block: as many as fit in
  // block_rows, at least one, none longer than a run's grains could make.
  constexpr int64_t kMaxSampleRows = 1 << 20;
  std::vector<int64_t> ends;
  if (sampled()) {
    for (long k = next_sample_; k < samples_; ++k) {
      const int64_t end = sample_end(k), start = ends.empty() ? cursor_ : ends.back();
      if (end <= start || end > rows_ || end - start > kMaxSampleRows)
        throw std::runtime_error(path_ + ": wall contact sample " + std::to_string(k) + " ends at row " +
                                 std::to_string(end) + " after row " + std::to_string(start) + " (of " +
                                 std::to_string(rows_) + "): the file is damaged");
      if (!ends.empty() && end - cursor_ > block_rows_) break;
      ends.push_back(end);
    }
    count = static_cast<hsize_t>(ends.back() - cursor_);
  }
  with_hdf5_errors(path_, "wall contact rows from " + std::to_string(cursor_), [&] {
    b.time = read_1d<double>(columns_[0], PredType::NATIVE_DOUBLE, first, count);
    b.phase = read_1d<double>(columns_[1], PredType::NATIVE_DOUBLE, first, count);
    b.theta = read_1d<double>(columns_[2], PredType::NATIVE_DOUBLE, first, count);
    b.fn = read_1d<double>(columns_[3], PredType::NATIVE_DOUBLE, first, count);
    b.ftau = read_1d<double>(columns_[4], PredType::NATIVE_DOUBLE, first, count);
    b.grain = read_1d<int>(columns_[5], PredType::NATIVE_INT, first, count);
  });
  for (size_t j = 0; j < ends.size(); ++j) {
    const long k = next_sample_ + static_cast<long>(j);
    const auto from = static_cast<size_t>((j == 0 ? cursor_ : ends[j - 1]) - cursor_);
    const auto to = static_cast<size_t>(ends[j] - cursor_);
    const auto part = [&](const auto& v) { return std::span(v).subspan(from, to - from); };
    if (sim::wall_block_digest(part(b.time), part(b.phase), part(b.theta), part(b.fn), part(b.ftau), part(b.grain)) !=
        sample_digest(k))
      throw std::runtime_error(path_ + ": wall contact sample " + std::to_string(k) + " (rows " +
                               std::to_string(cursor_ + static_cast<long>(from)) + "-" +
                               std::to_string(cursor_ + static_cast<long>(to) - 1) +
                               ") does not match its digest: the file is damaged");
  }
  next_sample_ += static_cast<long>(ends.size());
  // A row the map and the drive cannot bin (a damaged or hostile file).
  const std::pair<const char*, const std::vector<double>*> columns[] = {
      {"time", &b.time}, {"phase", &b.phase}, {"theta", &b.theta}, {"fn", &b.fn}, {"ftau", &b.ftau}};
  for (const auto& [name, values] : columns)
    for (size_t r = 0; r < values->size(); ++r)
      if (!std::isfinite((*values)[r]))
        throw std::runtime_error(path_ + ": wall contact row " + std::to_string(cursor_ + static_cast<long>(r)) +
                                 ": " + name + " is not finite");
  cursor_ += static_cast<long>(count);
  return true;
}

}  // namespace drumseg::io
