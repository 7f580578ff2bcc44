// The flow field as a picture: per run, the grains' drift over stroboscopic
// pairs (analysis/flow_field.h) as arrows on the x-z grid of the drum's
// front view, over the mean share of heavy grains per cell (pale glass to
// dark steel), inside the drum circle; the title says the rolls found.
// Cells whose centre lies inside the drum are drawn; arrows where a cell
// holds at least kFlowFieldMinGrains grains per pair on average (sparser
// cells are a few grains in flight), scaled so that the 90th percentile of
// their speeds is 0.9 cells long and cut at 1.5 cells (the surface's few
// fast cells would shrink the roll to dots); the scale is printed under the
// panel.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace drumseg::plots {

struct FlowFieldMap {
  std::string title;
  int nx = 0, nz = 0;
  double cell = 0.0, x0 = 0.0, z0 = 0.0;  // [m]
  // Per cell [iz * nx + ix]: drift [m/s] (NaN: empty), grains per pair, heavy share (NaN: empty).
  std::vector<double> ux, uz, grains, heavy_share;
};

inline constexpr double kFlowFieldMinGrains = 0.5;
inline constexpr std::size_t kFlowFieldMaxPanels = 4;

// Renders 1 to kFlowFieldMaxPanels maps side by side to `path` (.png, .pdf,
// .svg). Throws std::invalid_argument for a map whose arrays do not hold
// nx * nz cells, a cell <= 0 or a drum_radius <= 0 (before any file is
// written) and std::runtime_error if gnuplot fails.
void plot_flow_fields(const std::string& path, const std::vector<FlowFieldMap>& maps, double drum_radius);

}  // namespace drumseg::plots
