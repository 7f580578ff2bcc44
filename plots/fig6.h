// The paper's Fig. 6: phase-averaged forces of the cylindrical wall on the
// grains touching it, as heat maps of wall angle θ (degrees, θ = atan2(x,
// R - z): 0 at the bottom, > 0 on the right, ±180 at the top) against time in
// units of the period T, for t/T from 1/2 to 2 (the phase map repeated
// periodically). For each case: (1) the normal force F_n (> 0 inward) and
// (2) the tangential force F_τ (> 0 counterclockwise) on a diverging palette
// centred at zero. As in the paper: lines M and N at θ = 90° and -90°, lines
// A-E at t = 3/4 T, T, 5/4 T, 3/2 T, 7/4 T, and the drum position z_vib/A =
// sin(2π t/T) dotted (line L) on the second y axis. Bins without data are grey.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace drumseg::plots {

// One case's maps. Bin (i, k), stored at fn[i * phase_bins + k], covers
// θ in [-180 + 360 i/theta_bins, -180 + 360 (i+1)/theta_bins) degrees and the
// phase ψ = 2π f t mod 2π in [2π k/phase_bins, 2π (k+1)/phase_bins). Values:
// the mean force per bin [N]; NaN = no data. The title (e.g. "Φ = 0.48") is
// drawn as given; periods_averaged is quoted in each panel's title.
struct WallForceMap {
  std::string title;
  int theta_bins = 0, phase_bins = 0;
  std::vector<double> fn, ftau;  // row-major [theta][phase]
  double periods_averaged = 0;
};

// Renders Fig. 6 to `path` (.png, .pdf or .svg, see terminal.h), one row of
// two maps per case. maps: 1 to 6 cases, each with theta_bins, phase_bins in
// 2..3600, fn and ftau of theta_bins * phase_bins values that are finite or
// NaN, and finite periods_averaged >= 0. Throws std::invalid_argument on bad
// input (before any file is written) and std::runtime_error if gnuplot fails.
inline constexpr std::size_t kFig6MaxMaps = 6;
void plot_wall_force_maps(const std::string& path, const std::vector<WallForceMap>& maps);

}  // namespace drumseg::plots
