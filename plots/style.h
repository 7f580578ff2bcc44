// The shared look of drumseg's figures (fig3b, fig5, fig6, fig9, fig10,
// animation): one set of colours for the two species and for data series, one
// border/tic/grid style, panel letters as the paper's "(a1)", a manual
// multiplot grid in screen coordinates (so colour boxes and second axes get
// room), and the small helpers every figure needs to write numbers and text
// into a gnuplot script. Positions are drawn in millimetres (SI metres in,
// times kMillimetre); the drum circle has its centre at (0, R) (DESIGN.md).
#pragma once

#include <array>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "plots/terminal.h"

namespace drumseg::plots::style {

// Grain fills in front views: pale glass, dark steel, each with a darker edge.
inline constexpr const char* kGlassFill = "#a9d6f2";
inline constexpr const char* kGlassEdge = "#4f8fb8";
inline constexpr const char* kSteelFill = "#3b3f4a";
inline constexpr const char* kSteelEdge = "#15171c";
// Curves of the two species (mass centres): heavy dark, light blue.
inline constexpr const char* kHeavyLine = "#2b2d33";
inline constexpr const char* kLightLine = "#1f78b4";
// Point types: heavy filled circles, light open circles (as the paper).
inline constexpr int kHeavyPoint = 7;
inline constexpr int kLightPoint = 6;
// Distinct series (subregions, tracks, friction coefficients).
inline constexpr std::array<const char*, 6> kSeries{"#1f5fa8", "#c0392b", "#2e8b57", "#8e44ad", "#d35400", "#555555"};
// Drum outline and drum-position curves.
inline constexpr const char* kDrumLine = "#000000";
inline constexpr const char* kDrumFill = "#f5f5f2";
inline constexpr const char* kDrumMotion = "#6f6f6f";

inline constexpr double kMillimetre = 1e3;  // metres -> millimetres

// Fixed notation with `digits` decimals: fixed(0.62417, 4) = "0.6242".
std::string fixed(double value, int digits);
// Shortest default formatting (6 significant digits): 0.1, 0.28, 2.4.
std::string plain(double value);
// A number for a datablock (9 significant digits); NaN for a non-finite value.
std::string datum(double value);
// Panel letter as the paper writes it: panel_label(0) = "(a)",
// panel_label(1, 2) = "(b₂)". Rows past 'z' continue as "(aa)", "(ab)", ...
std::string panel_label(size_t row, int column = 0);

// Throws std::invalid_argument(message) unless `ok`.
void require(bool ok, const std::string& message);
bool all_finite(const std::vector<double>& values);
// Throws std::invalid_argument("<what> must be strictly increasing") unless it is.
void require_increasing(const std::vector<double>& values, const std::string& what);

// Border, tics, key and fill style shared by all figures.
void write_base(std::ostream& gp);
// A light grid behind the data (on the major tics).
void write_grid(std::ostream& gp);

// A plot area in screen coordinates (0..1 across the canvas).
struct Box {
  double left, right, bottom, top;
};
// Cell (row, col) of a rows x cols grid filling `frame`, with `hgap`/`vgap`
// (screen units) between columns/rows; row 0 is the top row.
Box grid_cell(int row, int col, int rows, int cols, const Box& frame, double hgap, double vgap);
// `set lmargin/rmargin/bmargin/tmargin at screen ...` for `box`.
void write_margins(std::ostream& gp, const Box& box);

// Square panels side by side (fig3b, the flow field), in pixels: each
// panel's plot area with room for its z axis on its left, padding right,
// below (x axis) and above (title and the figure's key).
struct PanelRow {
  int plot_side, axis_width, right_pad, bottom_pad, top_pad;
  CanvasSize canvas(int panels) const {
    return {panels * (axis_width + plot_side) + right_pad, bottom_pad + plot_side + top_pad};
  }
};
// Sets each of `panels` panels' margins on a canvas of row.canvas(panels)
// and calls draw(i) for it, left to right (inside a multiplot).
void write_panel_row(std::ostream& gp, const PanelRow& row, int panels, const std::function<void(int)>& draw);

// A figure-wide key: a plot without axes in the strip `box` holding only the
// key, laid out in one row. `entries` are plot clauses (e.g. "keyentry with
// lines lc rgb 'red' title 'a', ..."). Turns off border, tics, labels,
// arrows, objects and titles, so it goes last in a multiplot page.
void write_key_strip(std::ostream& gp, const Box& box, const std::string& entries);

// The drum in the x-z plane, in mm: a pale disc behind the data and its
// outline in front, objects `first_id` and `first_id + 1`.
void write_drum(std::ostream& gp, double radius_m, int first_id);
// Axis ranges around the drum (mm) with a 4% margin; with `set size ratio -1`
// the drum is a circle.
void write_drum_ranges(std::ostream& gp, double radius_m);

}  // namespace drumseg::plots::style
