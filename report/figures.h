// The report's figures, drawn into out_dir/figures/ as PNG + SVG (the
// animation as GIF): fig3b (last frame of each run, the first 8), fig5 (mass
// centres and grain tracks, the first 6), fig6 (wall-force maps), fig8b
// (Eq. 4 at the runs' mu and Gamma), fig9 (Q_z,j of three subregions),
// fig10 (Q̄ vs measured Phi per mu with the theory's zero crossings),
// animation.gif (the first run with frames). A figure gnuplot fails to draw
// is kept with its error, named in `warn`, and the others are still drawn.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "run_data.h"

namespace drumseg::report {

struct Figure {
  std::string stem, caption;
  std::vector<std::string> files;  // relative to out_dir
  std::string error;               // why (some of) it was not drawn
};

// The stems draw_figures may write (older copies are removed first).
const std::vector<std::string>& figure_stems();

std::vector<Figure> draw_figures(const std::filesystem::path& out_dir, const std::vector<RunData>& data,
                                 const std::vector<RunSummary>& summaries, const ReportOptions& options,
                                 const std::function<void(const std::string&)>& warn);

}  // namespace drumseg::report
