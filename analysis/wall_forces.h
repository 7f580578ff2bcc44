// Phase-averaged wall-force maps (paper, Fig. 6) and the measured tangential
// wall drive, from the wall-contact rows of a drumseg file (one row per grain
// touching the cylinder at each sampled step; DESIGN.md signs: F_n inward,
// F_tau counterclockwise; theta = atan2(x, R - z), 0 at the bottom, > 0 on
// the right; psi the drum phase).
//
// Map: theta in [-pi, pi) and psi in [0, 2 pi) cut into equal bins; per bin
// the sum and count of F_n and F_tau over the rows with t_from <= t <= t_to;
// mean = sum / count (NaN for an empty bin). periods() = (t_last - t_first) f
// over the rows used; samples = the number of distinct sample times.
//
// Measured drive on the right half, per theta bin k with 0 <= theta < pi:
//   total_over_mg[k]       = (sum over rows in bin k of F_tau) / samples / (m̄_k g),
//     the time-averaged tangential force on all wall grains in the bin, in
//     units of one mean grain weight (m̄_k = mean mass over the rows in k);
//   per_contact_over_mg[k] = mean over rows in bin k of F_tau / (m_i g),
//     the mean drive per touching grain.
// right_half_total_over_mg sums total_over_mg over the right half (the
// whole drive on the right wall per mean grain weight); compare its sign and
// its phi dependence with Eq. 4 (theory/wall_drive.h), which is the drive
// per grain at the wall averaged over a period.
#pragma once

#include <vector>

#include "io/frame.h"

namespace drumseg::analysis {

struct WallForceMap {
  int theta_bins = 0, phase_bins = 0;
  double frequency = 0.0;
  double g = 9.8;  // [m/s^2] of the weights, set by accumulate_wall_contacts
  std::vector<double> sum_fn, sum_ftau;  // [theta_bin * phase_bins + phase_bin]
  std::vector<long> count;
  // Per theta bin, for the drive: sum of F_tau, of F_tau/(m g), of m.
  std::vector<double> theta_ftau, theta_ftau_over_mg, theta_mass;
  std::vector<long> theta_count;
  double t_first = 0.0, t_last = 0.0;
  long samples = 0;
  long rows = 0;

  double periods() const { return rows > 0 ? (t_last - t_first) * frequency : 0.0; }
  double mean_fn(int theta_bin, int phase_bin) const;
  double mean_ftau(int theta_bin, int phase_bin) const;
  double theta_centre(int theta_bin) const;
  double phase_centre(int phase_bin) const;
};

// Throws std::invalid_argument unless both bin counts are in [1, 10000] and f > 0.
WallForceMap make_wall_force_map(int theta_bins, int phase_bins, double frequency);

// Adds the rows with t_from <= t <= t_to. mass[grain] [kg] and g [m/s^2]
// give the weights (a NaN mass leaves the row out of the drive, not the map).
// Rows must come in time order (as written); a grain index outside mass
// throws std::runtime_error.
void accumulate_wall_contacts(WallForceMap& map, const io::WallContactBlock& block, double t_from, double t_to,
                              const std::vector<double>& mass, double g);

struct WallDriveProfile {
  std::vector<double> theta;                // bin centres in [0, pi)
  std::vector<double> total_over_mg;        // see above
  std::vector<double> per_contact_over_mg;  // see above (NaN: empty bin)
  std::vector<long> rows;
  double right_half_total_over_mg = 0.0;
};

WallDriveProfile wall_drive_profile(const WallForceMap& map);

}  // namespace drumseg::analysis
