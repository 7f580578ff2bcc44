// The paper's Fig. 3(b1)-(b4): front views (x-z plane, drum frame) of the
// steady segregation patterns, one panel per case side by side. Each grain is
// drawn as a circle of its true radius at its (x, z) centre, pale blue for
// light (glass) and dark grey for heavy (steel) grains, inside the drum circle
// of centre (0, R) and radius R (DESIGN.md); the axes are in mm with equal
// aspect ratio, so the drum is round.
#pragma once

#include <ostream>
#include <cstddef>
#include <string>
#include <vector>

namespace drumseg::plots {

// One front view. x, z: grain centres in the drum frame [m]; heavy: the
// grain is heavy (steel), else light (glass); radius [m]. All four arrays
// have one entry per grain. The title is drawn as given (no gnuplot markup).
// The figures know no species ids (the caller maps them, sim/species.h).
struct Snapshot {
  std::string title;
  std::vector<double> x, z;
  std::vector<bool> heavy;
  std::vector<double> radius;
};

// Renders the panels side by side to `path` (.png, .pdf or .svg, see
// terminal.h), labelled (a), (b), ... before each title. panels: 1 to 8, each
// valid for check_snapshot; drum_radius > 0 [m]. Throws std::invalid_argument
// on bad input (before any file is written) and std::runtime_error if gnuplot
// fails.
inline constexpr std::size_t kFig3bMaxPanels = 8;
void plot_snapshots(const std::string& path, const std::vector<Snapshot>& panels, double drum_radius);

// Building blocks shared with animation.h.
// Throws std::invalid_argument naming `what` unless the snapshot has at least
// one grain, equal array sizes, finite positions and finite
// radii > 0.
void check_snapshot(const Snapshot& snapshot, const std::string& what);
// Writes the datablock and the `plot` command of one front view (drum and
// grains, no key) under the title `title`, into an open gnuplot script (one
// multiplot panel; the caller sets its margins).
void write_snapshot_plot(std::ostream& gp, const Snapshot& snapshot, double drum_radius, const std::string& title);
// The species key (light glass, heavy steel) across the canvas, from screen
// height `bottom` to the top; last on a multiplot page.
void write_snapshot_key(std::ostream& gp, double bottom);

}  // namespace drumseg::plots
