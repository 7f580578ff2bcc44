// The drum as the paper's camera sees it: through the front plate (y = 0,
// DESIGN.md), so only the grains at the plate. A projection of the whole
// 20 mm gap draws the last grain in the list over the others and hides the
// light grains behind heavy ones (a Brazil-nut bed looked heavy from wall
// to surface); the grains whose surface lies within one diameter of the
// plate (y - r <= 2 r_max) are the layer a photograph shows.
#pragma once

#include <string>
#include <vector>

#include "plots/fig3b.h"

namespace drumseg::report {

// The snapshot of the grains within one (largest) diameter of the front
// plate; x, y, z drum-frame centres [m], one entry per grain in every array.
plots::Snapshot front_plate_view(const std::string& title, const std::vector<double>& x, const std::vector<double>& y,
                                 const std::vector<double>& z, const std::vector<bool>& heavy,
                                 const std::vector<double>& radius);

}  // namespace drumseg::report
