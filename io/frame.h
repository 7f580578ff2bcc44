// The common hand-off between readers and measures: a Frame (one instant of
// the bed, in the drum frame of DESIGN.md, plus the lab vertical velocity),
// the GrainTable (what does not change: id, species, radius, mass), and the
// streaming interfaces FrameSource (next(Frame&) until false; memory does not
// grow with the number of frames) and WallContactSource (blocks of wall
// contact rows, /observables/wall_contacts of drumseg files).
//
// Arrays are structure-of-arrays, index i = the i-th grain of the GrainTable
// (readers sort dump atoms by id). Positions [m], velocities [m/s], time [s],
// phase psi = 2 pi f t (+ psi0) mod 2 pi [rad], drum position z_vib [m] and
// drum velocity z_vib' [m/s].
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "drum_description.h"
#include "sim/species.h"

namespace drumseg::io {

// The species ids of drumseg files, which dumps are mapped to (dump_reader.h).
using sim::kHeavy;
using sim::kLight;

struct GrainTable {
  std::vector<long> id;         // file ids (drumseg files: 0..N-1)
  std::vector<int> species;     // kLight or kHeavy
  std::vector<double> radius;   // [m]
  std::vector<double> mass;     // [kg]; NaN when the file carries none
  size_t size() const { return species.size(); }
  size_t count(int s) const {
    size_t n = 0;
    for (const int v : species) n += v == s ? 1 : 0;
    return n;
  }
  // Per grain: heavy or not (the figures' form, which knows no ids).
  std::vector<bool> heavy() const {
    std::vector<bool> h(species.size());
    for (size_t k = 0; k < species.size(); ++k) h[k] = species[k] == kHeavy;
    return h;
  }
};

struct Frame {
  long step = 0;
  double time = 0.0;
  double drum_position = 0.0;
  double drum_velocity = 0.0;
  double phase = 0.0;
  std::vector<double> x, y, z;     // drum frame [m]
  std::vector<double> vx, vy, vz;  // drum frame [m/s]
  std::vector<double> vz_lab;      // lab frame vertical velocity [m/s]
  size_t size() const { return x.size(); }
  void resize(size_t n) {
    for (auto* v : {&x, &y, &z, &vx, &vy, &vz, &vz_lab}) v->resize(n);
  }
};

// First and last frame time and the number of frames.
struct TimeRange {
  double first = 0.0;
  double last = 0.0;
  long frames = 0;
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  // Fills `frame` with the next frame; false at the end. Errors (corrupt or
  // inconsistent data) throw std::runtime_error naming the file and frame.
  virtual bool next(Frame& frame) = 0;
  virtual const GrainTable& grains() const = 0;
  virtual const DrumDescription& drum() const = 0;
  virtual const std::string& path() const = 0;
  // Times of the whole file, without disturbing next() (a dump is scanned).
  virtual TimeRange time_range() = 0;
};

struct WallContactBlock {
  std::vector<double> time, phase, theta, fn, ftau;  // [s], [rad], [rad], [N], [N]
  std::vector<int> grain;                            // index into the GrainTable
  size_t size() const { return time.size(); }
};

class WallContactSource {
 public:
  virtual ~WallContactSource() = default;
  // The next block of rows (at most a fixed block size); false at the end.
  virtual bool next(WallContactBlock& block) = 0;
};

}  // namespace drumseg::io
