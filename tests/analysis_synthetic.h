// Synthetic drum states and trajectories with a known pattern, for the
// analysis tests: grains at random points of a flat-topped bed (filling
// fraction Phi), species arranged as one of the six labels, convection rolls
// (grains on circular orbits around two eyes left and right of the axis,
// clockwise = up the centre line, or counterclockwise), a bed bounce and the
// drum vibration superposed, and noise. Writers for drumseg HDF5 (through
// sim::TrajectoryWriter) and LAMMPS dumps (text or gzip, atoms shuffled).
#pragma once

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/frame.h"
#include "sim/trajectory_writer.h"

namespace drumseg::analysis::synthetic {

using namespace drumseg::io;

enum class Pattern { bne, rbne, ccw_two_eye, dumpling, cw_two_eye, mixed };

inline const char* label_of(Pattern p) {
  switch (p) {
    case Pattern::bne: return "bne";
    case Pattern::rbne: return "rbne";
    case Pattern::ccw_two_eye: return "ccw-two-eye";
    case Pattern::dumpling: return "dumpling";
    case Pattern::cw_two_eye: return "cw-two-eye";
    case Pattern::mixed: return "mixed";
  }
  return "?";
}

struct Spec {
  Pattern pattern = Pattern::mixed;
  int grains = 400;
  double Phi = 0.75;
  // A window (the last half by default) holds 8 roll periods: an error bar
  // from the blocking scan needs many more than one (analysis/blocking.h).
  double duration = 8.0;            // [s]
  double frame_interval = 0.0125;   // [s] = 1/4 period at 20 Hz
  double roll_period = 0.5;         // [s]
  double eye_x = 0.022;             // [m] eyes at (+-eye_x, bed centroid z)
  double roll_radius = 0.018;       // [m] grains nearer than this to an eye orbit it
  double axis_light = 0.012;        // [m] two-eye patterns: grains with |x| below this start light
  double bounce = 3e-4;             // [m] bed bounce in the drum frame
  double position_noise = 3e-5;     // [m]
  double velocity_noise = 0.01;     // [m/s]
  double R = 0.05, T = 0.02, f = 20.0, gamma = 2.4, g = 9.8;
  double radius = 0.002;
  unsigned seed = 7;
};

struct State {
  double time = 0, phase = 0, drum_position = 0, drum_velocity = 0;
  std::vector<double> x, y, z, vx, vy, vz;  // drum frame
};

class Trajectory {
 public:
  explicit Trajectory(const Spec& s) : s_(s), rng_(s.seed) {
    const double R = s.R, r = s.radius;
    const double H = R * (1 - std::cos(std::numbers::pi * s.Phi));
    std::uniform_real_distribution<double> ux(-R, R), uz(r, H - r), uy(r, s.T - r);
    while (static_cast<int>(x0_.size()) < s.grains) {
      const double x = ux(rng_), z = uz(rng_);
      if (x * x + (z - R) * (z - R) > (R - 1.05 * r) * (R - 1.05 * r)) continue;
      x0_.push_back(x);
      z0_.push_back(z);
      y0_.push_back(uy(rng_));
    }
    double zc = 0;
    for (const double z : z0_) zc += z;
    zc /= s.grains;
    eye_z_ = zc;
    const int n = s.grains;
    std::vector<double> key(n);
    for (int i = 0; i < n; ++i) {
      switch (s.pattern) {
        case Pattern::bne: key[i] = z0_[i]; break;
        case Pattern::rbne: key[i] = -z0_[i]; break;
        case Pattern::dumpling: key[i] = std::hypot(x0_[i], z0_[i] - zc); break;
        case Pattern::cw_two_eye:
        case Pattern::ccw_two_eye:  // heavy eyes, light up the centre line
          key[i] = eye_distance(i) + (std::abs(x0_[i]) < s.axis_light ? 1.0 : 0.0);
          break;
        case Pattern::mixed: key[i] = std::uniform_real_distribution<double>(0, 1)(rng_); break;
      }
    }
    std::vector<int> order(n);
    for (int i = 0; i < n; ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](int a, int b) { return key[a] < key[b]; });
    species_.assign(n, 0);
    for (int k = 0; k < n / 2; ++k) species_[order[k]] = 1;  // heavy: the smaller keys
    radius_.assign(n, r);
    mass_.resize(n);
    for (int i = 0; i < n; ++i)
      mass_[i] = (species_[i] ? 7900.0 : 2500.0) * 4.0 / 3.0 * std::numbers::pi * r * r * r;
    // Orbit of grain i: eye index, radius, start angle.
    const bool rolls = s.pattern == Pattern::cw_two_eye || s.pattern == Pattern::ccw_two_eye;
    orbit_r_.assign(n, 0.0);
    orbit_a_.assign(n, 0.0);
    orbit_sign_.assign(n, 0.0);
    for (int i = 0; i < n; ++i) {
      const double ex = x0_[i] >= 0 ? s.eye_x : -s.eye_x;
      const double d = std::hypot(x0_[i] - ex, z0_[i] - eye_z_);
      if (!rolls || d >= s.roll_radius) continue;
      orbit_r_[i] = d;
      orbit_a_[i] = std::atan2(z0_[i] - eye_z_, x0_[i] - ex);
      // Clockwise convection (up the centre): right roll turns clockwise (-1).
      const double right = ex > 0 ? 1.0 : -1.0;
      orbit_sign_[i] = (s.pattern == Pattern::cw_two_eye ? -1.0 : 1.0) * right;
    }
  }

  const Spec& spec() const { return s_; }
  int frames() const { return static_cast<int>(std::floor(s_.duration / s_.frame_interval + 1e-9)) + 1; }
  const std::vector<int>& species() const { return species_; }
  const std::vector<double>& radius() const { return radius_; }
  const std::vector<double>& mass() const { return mass_; }
  double amplitude() const { return s_.gamma * s_.g / std::pow(2 * std::numbers::pi * s_.f, 2); }

  // Frame k (noise drawn in call order: call for k = 0, 1, ... once each).
  State frame(int k) {
    State st;
    const double w = 2 * std::numbers::pi * s_.f;
    st.time = k * s_.frame_interval;
    st.phase = std::fmod(w * st.time, 2 * std::numbers::pi);
    st.drum_position = amplitude() * std::sin(w * st.time);
    st.drum_velocity = amplitude() * w * std::cos(w * st.time);
    const int n = s_.grains;
    for (auto* v : {&st.x, &st.y, &st.z, &st.vx, &st.vy, &st.vz}) v->resize(n);
    std::normal_distribution<double> px(0, s_.position_noise), pv(0, s_.velocity_noise);
    const double bz = s_.bounce * std::sin(w * st.time + 0.3), bv = s_.bounce * w * std::cos(w * st.time + 0.3);
    const double om = 2 * std::numbers::pi / s_.roll_period;
    for (int i = 0; i < n; ++i) {
      double x = x0_[i], z = z0_[i], vx = 0, vz = 0;
      if (orbit_r_[i] > 0) {
        const double ex = x0_[i] >= 0 ? s_.eye_x : -s_.eye_x;
        const double a = orbit_a_[i] + orbit_sign_[i] * om * st.time;
        x = ex + orbit_r_[i] * std::cos(a);
        z = eye_z_ + orbit_r_[i] * std::sin(a);
        vx = -orbit_sign_[i] * om * orbit_r_[i] * std::sin(a);
        vz = orbit_sign_[i] * om * orbit_r_[i] * std::cos(a);
      }
      st.x[i] = x + px(rng_);
      st.y[i] = y0_[i] + px(rng_);
      st.z[i] = z + bz + px(rng_);
      st.vx[i] = vx + pv(rng_);
      st.vy[i] = pv(rng_);
      st.vz[i] = vz + bv + pv(rng_);
    }
    return st;
  }

 private:
  double eye_distance(int i) const {
    const double ex = x0_[i] >= 0 ? s_.eye_x : -s_.eye_x;
    return std::hypot(x0_[i] - ex, z0_[i] - eye_z_);
  }

  Spec s_;
  std::mt19937 rng_;
  std::vector<double> x0_, y0_, z0_;
  double eye_z_ = 0;
  std::vector<int> species_;
  std::vector<double> radius_, mass_;
  std::vector<double> orbit_r_, orbit_a_, orbit_sign_;
};

inline sim::SimConfig config_of(const Spec& s, int heavy, int light) {
  sim::SimConfig c;
  c.drum_radius = s.R;
  c.drum_thickness = s.T;
  c.frequency = s.f;
  c.gamma = s.gamma;
  c.g = s.g;
  c.heavy.count = heavy;
  c.light.count = light;
  c.heavy.diameter = c.light.diameter = 2 * s.radius;
  c.frame_interval = s.frame_interval;
  c.duration = s.duration;
  return c;
}

// Frames from memory (DrumDescription defaults: R = 50 mm, T_c = 20 mm, 20 Hz).
class VectorSource : public FrameSource {
 public:
  VectorSource(std::vector<Frame> frames, GrainTable grains) : frames_(std::move(frames)), grains_(std::move(grains)) {}
  bool next(Frame& f) override {
    if (k_ >= frames_.size()) return false;
    f = frames_[k_++];
    return true;
  }
  const GrainTable& grains() const override { return grains_; }
  const DrumDescription& drum() const override { return drum_; }
  const std::string& path() const override { return path_; }
  TimeRange time_range() override { return {frames_.front().time, frames_.back().time, static_cast<long>(frames_.size())}; }

 private:
  std::vector<Frame> frames_;
  GrainTable grains_;
  DrumDescription drum_;
  std::string path_ = "memory";
  size_t k_ = 0;
};

// Writes the trajectory as a drumseg HDF5 file; before_complete (if any) may
// add to it (e.g. a checkpoint with in-situ averages).
inline void write_hdf5(Trajectory& t, const std::string& path,
                       const std::function<void(sim::TrajectoryWriter&)>& before_complete = {}) {
  const Spec& s = t.spec();
  int heavy = 0;
  for (const int v : t.species()) heavy += v;
  sim::TrajectoryWriter w(path, config_of(s, heavy, s.grains - heavy), t.species(), t.radius(), t.mass(), true);
  std::vector<sim::Vec3> x(s.grains), v(s.grains), om(s.grains, sim::Vec3::Zero());
  for (int k = 0; k < t.frames(); ++k) {
    const State st = t.frame(k);
    for (int i = 0; i < s.grains; ++i) {
      x[i] = sim::Vec3(st.x[i], st.y[i], st.z[i]);
      v[i] = sim::Vec3(st.vx[i], st.vy[i], st.vz[i]);
    }
    w.append_frame({k * 1250L, st.time, st.drum_position, st.phase, x, v, om});
  }
  if (before_complete) before_complete(w);
  w.mark_complete();
}

// A drumseg file of `t` with a case name and nominal Phi, and, with
// `walls`, one wall-contact row per grain within one diameter of the
// cylinder at every frame: F_n = m g (1 + sin psi) inward and F_tau =
// +0.2 m g (counterclockwise) on the right half, -0.2 m g on the left.
inline void write_case(Trajectory& t, const std::string& path, const std::string& name, double nominal,
                       bool walls) {
  const Spec& s = t.spec();
  int heavy = 0;
  for (const int v : t.species()) heavy += v;
  sim::SimConfig c = config_of(s, heavy, s.grains - heavy);
  c.name = name;
  c.nominal_Phi = nominal;
  sim::TrajectoryWriter w(path, c, t.species(), t.radius(), t.mass(), true,
                         {{"fill.measured_Phi", "0.5"}, {"run.wall_seconds", "12.5"}});
  std::vector<sim::Vec3> x(s.grains), v(s.grains), om(s.grains, sim::Vec3::Zero());
  for (int k = 0; k < t.frames(); ++k) {
    const State st = t.frame(k);
    std::vector<sim::WallContact> contacts;
    for (int i = 0; i < s.grains; ++i) {
      x[i] = sim::Vec3(st.x[i], st.y[i], st.z[i]);
      v[i] = sim::Vec3(st.vx[i], st.vy[i], st.vz[i]);
      const double rho = std::hypot(st.x[i], st.z[i] - s.R);
      if (walls && s.R - rho < 2 * s.radius) {
        const double mg = t.mass()[i] * s.g;
        const double theta = std::atan2(st.x[i], s.R - st.z[i]);
        contacts.push_back({i, theta, mg * (1 + std::sin(st.phase)), (theta >= 0 ? 0.2 : -0.2) * mg});
      }
    }
    w.append_frame({k * 1250L, st.time, st.drum_position, st.phase, x, v, om});
    if (walls) w.append_wall_contacts(st.time, st.phase, contacts);
  }
  w.mark_complete();
}

struct DumpStyle {
  bool gzip = false;
  bool with_time = true;      // ITEM: TIME
  bool mass_column = true;
  bool radius_column = true;
  long id_offset = 1;         // ids = index + offset
  double dt = 1e-5;           // TIMESTEP = time / dt
};

// Writes a LAMMPS `dump custom` of the trajectory in lab coordinates (drum
// bottom at z = 0 at rest, front plate at y = 0), atoms in shuffled order;
// type 1 light, 2 heavy.
inline void write_dump(Trajectory& t, const std::string& path, const DumpStyle& style = {}) {
  const Spec& s = t.spec();
  gzFile gz = nullptr;
  std::FILE* plain = nullptr;
  if (style.gzip) {
    gz = gzopen(path.c_str(), "wb1");
  } else {
    plain = std::fopen(path.c_str(), "w");
  }
  if (!gz && !plain) throw std::runtime_error("cannot write " + path);
  std::string buf;
  auto flush = [&] {
    if (gz) gzwrite(gz, buf.data(), static_cast<unsigned>(buf.size()));
    else std::fwrite(buf.data(), 1, buf.size(), plain);
    buf.clear();
  };
  std::mt19937 rng(s.seed + 99);
  std::vector<int> order(s.grains);
  for (int i = 0; i < s.grains; ++i) order[i] = i;
  char line[256];
  for (int k = 0; k < t.frames(); ++k) {
    const State st = t.frame(k);
    std::shuffle(order.begin(), order.end(), rng);
    std::snprintf(line, sizeof line, "ITEM: TIMESTEP\n%ld\n", std::lround(st.time / style.dt));
    buf += line;
    if (style.with_time) {
      std::snprintf(line, sizeof line, "ITEM: TIME\n%.10g\n", st.time);
      buf += line;
    }
    std::snprintf(line, sizeof line, "ITEM: NUMBER OF ATOMS\n%d\nITEM: BOX BOUNDS ff ff ff\n", s.grains);
    buf += line;
    buf += "-0.052 0.052\n-0.002 0.022\n-0.004 0.104\nITEM: ATOMS id type x y z vx vy vz";
    if (style.radius_column) buf += " radius";
    if (style.mass_column) buf += " mass";
    buf += "\n";
    for (const int i : order) {
      int len = std::snprintf(line, sizeof line, "%ld %d %.9g %.9g %.9g %.8g %.8g %.8g", i + style.id_offset,
                              t.species()[i] + 1, st.x[i], st.y[i], st.z[i] + st.drum_position, st.vx[i], st.vy[i],
                              st.vz[i] + st.drum_velocity);
      buf.append(line, static_cast<size_t>(len));
      if (style.radius_column) {
        len = std::snprintf(line, sizeof line, " %.6g", t.radius()[i]);
        buf.append(line, static_cast<size_t>(len));
      }
      if (style.mass_column) {
        len = std::snprintf(line, sizeof line, " %.8g", t.mass()[i]);
        buf.append(line, static_cast<size_t>(len));
      }
      buf += "\n";
    }
    if (buf.size() > (1 << 20)) flush();
  }
  flush();
  if (gz) gzclose(gz);
  if (plain) std::fclose(plain);
}

}  // namespace drumseg::analysis::synthetic
