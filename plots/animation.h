// An animated GIF of front views (fig3b.h's Snapshot, one frame each: drum
// circle, grains at their true radius, pale blue light / dark grey heavy),
// written by gnuplot's own `gif animate` terminal (libgd), looping forever.
// For a movie of a trajectory, as the paper's supplementary movies.
#pragma once

#include <string>
#include <vector>

#include "plots/fig3b.h"

namespace drumseg::plots {

// Renders `frames` to `gif_path` (extension .gif, any case), each frame
// shown for delay_s seconds (GIF resolution: 0.01 s; 0.01 <= delay_s <= 600)
// with its title drawn as given. frames: >= 1, each valid for check_snapshot;
// drum_radius > 0 [m]. Throws std::invalid_argument on bad input (before any
// file is written) and std::runtime_error if the installed gnuplot has no gif
// terminal or fails.
void animate_snapshots(const std::string& gif_path, const std::vector<Snapshot>& frames, double drum_radius,
                       double delay_s);

}  // namespace drumseg::plots
