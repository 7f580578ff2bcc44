// The paper's Fig. 8b: the period-averaged tangential wall drive
// Fbar_tau/(m g) of Eq. 4 against the filling angle phi (degrees, 0..180; the
// top axis gives Phi = phi/pi), one curve per friction coefficient mu at one
// Gamma. As in the paper, open symbols mark the Eq. 4a branch (phi <= pi/2)
// and filled symbols the Eq. 4b branch (phi > pi/2), with squares for the
// first mu, circles for the second, then triangles, diamonds, pentagons. The
// zero line, the branch boundary and every zero crossing (theory::
// zero_crossing_angles, labelled with phi* and Phi*) are drawn.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace drumseg::plots {

// The most curves (values of mu) one Fig. 8b draws.
inline constexpr std::size_t kFig8bMaxCurves = 6;

// Renders Fig. 8b to `path` (.png, .pdf or .svg, see terminal.h). mus: 1 to
// kFig8bMaxCurves values, each >= 0; gamma > 0. Throws std::invalid_argument on bad input and
// std::runtime_error if gnuplot fails to write the file.
void plot_fig8b(const std::string& path, const std::vector<double>& mus, double gamma);

}  // namespace drumseg::plots
