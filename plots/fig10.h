// The paper's Fig. 10: the central flow rate Q̄ = Q̄⁺ + Q̄⁻ [1/s] (> 0:
// clockwise convection) against the filling fraction Φ, with error bars, one
// curve per friction coefficient μ: squares for the smallest μ (the paper's
// 0.1), circles for the next (0.28), then triangles, diamonds, pentagons,
// whatever the order of the curves. Drawn as well: the zero line, a vertical
// dashed line at each of a curve's theory zero crossings (Eq. 4, e.g.
// theory::zero_crossing_angles / π) labelled "Φ* = 0.3767", and letters at
// chosen cases (the paper's A-D). Optionally two panels side by side.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace drumseg::plots {

// One simulated point: Φ in [0, 1], Q̄ and its standard error (>= 0) [1/s].
struct QbarPoint {
  double Phi, qbar, qbar_err;
};

// One friction coefficient: its points and the Φ where the theory's drive
// changes sign (each in [0, 1]; may be empty).
struct QbarCurve {
  double mu;
  std::vector<QbarPoint> points;
  std::vector<double> theory_zero_crossings_Phi;
};

// Renders Fig. 10 to `path` (.png, .pdf or .svg, see terminal.h). curves: 1 to
// 6, distinct finite mu >= 0, each with >= 1 point of finite values. Each
// labelled point (label, Φ) is written just above the error bar of the
// simulated point nearest to Φ within 0.03 (among those, on the curve with
// the largest μ: the paper's cases are at μ = 0.28), or on the zero line if
// no point is that near; labels must be non-empty, Φ in [0, 1]. Throws
// std::invalid_argument on bad input (before any file is written) and
// std::runtime_error if gnuplot fails.
void plot_qbar_vs_phi(const std::string& path, const std::vector<QbarCurve>& curves,
                      const std::vector<std::pair<std::string, double>>& labelled_points);

// One panel of Fig. 10: a title (e.g. the estimator of Q̄) and its curves.
struct QbarPanel {
  std::string title;
  std::vector<QbarCurve> curves;
};

// 1 or 2 panels side by side (e.g. the transport and the paper's Eq. 6) on
// one Q̄ scale, each drawn as plot_qbar_vs_phi draws its curves (an empty
// title: the default one); markers and colours follow μ across the panels.
// The same checks per panel, and throws std::invalid_argument for no or more
// than 2 panels.
inline constexpr std::size_t kFig10MaxFrictions = 6;  // values of mu over all panels
void plot_qbar_panels(const std::string& path, const std::vector<QbarPanel>& panels,
                      const std::vector<std::pair<std::string, double>>& labelled_points);

}  // namespace drumseg::plots
