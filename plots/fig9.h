// The paper's Fig. 9: the local flow rate Q_z,j = Σ_i v_z,i / L_z [1/s] in
// the bottom, middle and top subregions of the drum's vertical centre line
// against time, one panel per case, with the summed time-averaged flow rates
// Q̄⁺ (dashed) and Q̄⁻ (dash-dot) as horizontal lines and the drum position
// z_vib (solid, mm) on the second y axis, drawn in the top part of the panel.
// Each panel's title quotes Q̄ = Q̄⁺ + Q̄⁻ (> 0: clockwise convection).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace drumseg::plots {

// One case: t [s]; q_bottom, q_middle, q_top [1/s]; drum_z = z_vib [m]; one
// entry each per time. qbar_plus >= 0 and qbar_minus <= 0 [1/s]. The title
// (e.g. "Φ = 0.95") is drawn as given.
struct FlowRateSeries {
  std::string title;
  std::vector<double> t, q_bottom, q_middle, q_top, drum_z;
  double qbar_plus = 0, qbar_minus = 0;
};

// Renders Fig. 9 to `path` (.png, .pdf or .svg, see terminal.h), panels two
// per row. series: 1 to 8 cases, each with >= 2 finite, strictly increasing
// times and finite values of the same length. Throws std::invalid_argument on
// bad input (before any file is written) and std::runtime_error if gnuplot
// fails.
inline constexpr std::size_t kFig9MaxSeries = 8;
void plot_flow_rates(const std::string& path, const std::vector<FlowRateSeries>& series);

}  // namespace drumseg::plots
