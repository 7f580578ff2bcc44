// The flow field of the drum's front view: the grains' drift velocity over
// stroboscopic pairs of frames (stroboscopic.h, the transport's pairs), on
// an x-z grid of square cells, for all grains and per species, over the
// mean share of heavy grains per cell; and the rolls it holds.
//
// Grid: cells of side `cell` covering x in [-R, R), z in [0, 2R) of the
// drum frame (DESIGN.md: x across, z up from the drum bottom, the circle's
// centre at (0, R)). A pair (a, b) adds each grain's drift
// ((x_b - x_a), (z_b - z_a)) / (t_b - t_a) to the cell of its midpoint;
// a cell's velocity is the sum over the pairs over its count (NaN for an
// empty cell), its heavy share the heavy count over the count.
//
// Rolls. Each half of the bed (x < 0, x >= 0) is given, per pair, the
// rotation rate of the rigid rotation that best fits its drift about its
// grains' centroid (r_i = (x_i - x̄, z_i - z̄) at the midpoints, u_i the drift):
//   omega = sum_i (r_i x u_i) / sum_i |r_i|^2   [rad/s, + counterclockwise]
// (exact for a rigid rotation; for another field it weighs the shear in x
// and in z by the grains' spread in z and in x about the centroid),
// averaged over the pairs, its error from the blocking scan (blocking.h).
// The paper names a roll by the right half: upward flow at the centre,
// down at the wall, is clockwise (omega < 0 on the right, its mirror image
// omega > 0 on the left) and goes with Q̄ > 0. A half holds a roll when
// |omega| >= k se (significance.h's rule, window not too short).
//   two rolls, mirrored: both halves turn, in mirror senses (omega_left
//     omega_right < 0); symmetric when omega_left + omega_right (zero for
//     mirror images) is within k of its error (the two errors combined as
//     if independent) or within kRollSymmetry of the mean rate (the errors
//     are of the time average only: two halves of one random bed turning at
//     the same rate fit rates a few per cent apart, 3.6 % in the synthetic
//     two-eye beds of the tests, at 0.25 % errors); the sense is the right
//     half's;
//   one roll: one half turns (its sense as the paper's naming gives it:
//     the left half's mirrored, so that cw is up the centre on either
//     side), or both turn the same way (the whole bed turns as one: sense
//     that of the bed as seen);
//   undecided: no half turns and a half's window is too short for a claim;
//   none.
#pragma once

#include <deque>
#include <limits>
#include <string>
#include <vector>

#include "io/frame.h"
#include "significance.h"
#include "stroboscopic.h"

namespace drumseg::analysis {

// The cell side analyze uses: a grain diameter and a quarter (24 x 24 cells
// on the paper's drum).
inline constexpr double kFlowFieldCell = 5e-3;  // [m]

inline constexpr double kRollSymmetry = 0.2;

struct HalfRotation {
  double omega = std::numeric_limits<double>::quiet_NaN();  // [rad/s], + counterclockwise
  double std_error = std::numeric_limits<double>::infinity();
  SignificanceClaim claim = SignificanceClaim::window_too_short;  // of omega (significance.h)
  bool turns() const { return claim == SignificanceClaim::significant; }
};

struct FlowFieldRolls {
  int count = 0;            // 0, 1 or 2
  bool mirrored = false;    // two rolls in mirror senses
  bool symmetric = false;   // ... of equal rates within the errors
  std::string sense;        // "cw", "ccw" (the paper's: up the centre is cw), "none" or "undecided"
  HalfRotation left, right;
};

struct FlowField {
  int nx = 0, nz = 0;
  double cell = 0.0;            // [m]
  double x0 = 0.0, z0 = 0.0;    // the grid's lower left corner [m]
  long pairs = 0;
  // Per cell [iz * nx + ix]: drift velocities [m/s] (NaN where empty), the
  // mean number of grains per pair, and the heavy share (NaN where empty).
  std::vector<double> ux, uz, ux_heavy, uz_heavy, ux_light, uz_light;
  std::vector<double> grains, heavy_share;
  FlowFieldRolls rolls;
};

class FlowFieldAverage {
 public:
  // heavy: per grain (GrainTable::heavy); drum_radius R [m]; cell [m].
  // Throws std::invalid_argument for R <= 0, a cell <= 0 or > R, or bad
  // stroboscopic options (stroboscopic.h).
  FlowFieldAverage(std::vector<bool> heavy, double drum_radius, double frequency, double cell = kFlowFieldCell,
                   const StroboscopicOptions& options = {});
  // Uses the frame's time, phase and drum-frame x, z. Throws
  // std::invalid_argument for a frame of another grain count.
  void add(const io::Frame& frame);
  // k: the significance threshold in standard errors; min_blocks: the
  // blocking scan's.
  FlowField result(double k, int min_blocks) const;

 private:
  struct Kept {
    double time, phase;
    std::vector<double> x, z;
  };
  std::vector<bool> heavy_;
  double radius_, frequency_, cell_;
  int n_ = 0;
  StroboscopicOptions options_;
  std::deque<Kept> kept_;
  // Per cell and species (0 light, 1 heavy): drift sums and counts.
  std::vector<double> sum_ux_[2], sum_uz_[2], count_[2];
  std::vector<double> omega_[2];  // per pair: left, right
  std::vector<double> times_;
};

// The rolls of two halves' rotations (their claims made) at threshold k (the rule above).
FlowFieldRolls rolls_of(const HalfRotation& left, const HalfRotation& right, double k);

}  // namespace drumseg::analysis
