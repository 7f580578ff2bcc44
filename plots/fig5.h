// The paper's Fig. 5: the mass centres z̄_p = (1/N_p) Σ z_i and x̄_p (p = h
// heavy, l light; drum frame, z from the drum bottom) against time, and a few
// grain trajectories in the x-z plane, one row per case: (1) z̄_h, z̄_l vs t,
// (2) x̄_h, x̄_l vs t, (3) the trajectories inside the drum circle (equal
// aspect). As in the paper, solid symbols mark the heavy and open symbols the
// light grains; positions are drawn in mm, time in s.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace drumseg::plots {

// One case's mass centres: t [s] and the four centres [m], one entry per time.
// The title (e.g. "Φ = 0.48") is drawn as given.
struct MassCentreSeries {
  std::string title;
  std::vector<double> t, z_heavy, z_light, x_heavy, x_light;
};

// One grain's path in the drum frame [m], of a heavy grain or not. The label
// goes into the panel's key as given; its start is marked with a filled
// (heavy) or open (light) circle.
struct GrainTrack {
  std::string label;
  std::vector<double> x, z;
  bool heavy = false;
};

// Renders Fig. 5 to `path` (.png, .pdf or .svg, see terminal.h). series: 1 to
// 6 cases, each with >= 2 finite times, strictly increasing, and finite
// centres of the same length; tracks_per_case: one list per case (it may be
// empty), at most 6 tracks per case, each with >= 1 finite point and x, z of
// equal length; drum_radius > 0 [m]. Throws std::invalid_argument on bad
// input (before any file is written) and std::runtime_error if gnuplot fails.
inline constexpr std::size_t kFig5MaxCases = 6;
inline constexpr std::size_t kFig5MaxTracks = 6;  // per case
void plot_mass_centres(const std::string& path, const std::vector<MassCentreSeries>& series,
                       const std::vector<std::vector<GrainTrack>>& tracks_per_case, double drum_radius);

}  // namespace drumseg::plots
