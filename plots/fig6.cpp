#include "plots/fig6.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "plots/render.h"
#include "plots/style.h"
#include "plots/terminal.h"

namespace drumseg::plots {
namespace {

constexpr size_t kMaxCases = kFig6MaxMaps;
constexpr int kMaxBins = 3600;
constexpr double kFirstT = 0.5, kLastT = 2.0;  // t/T shown, as the paper
constexpr double kDrumAxisHalfRange = 1.3;     // y2 axis: z_vib/A in [-1.3, 1.3]

// Pixels. A row: title and the A-E labels, plot area, x axis; a column: the
// θ axis, the plot area, the z_vib axis, then the colour box and its labels.
constexpr int kWidth = 1500;
constexpr int kColumn = kWidth / 2;
constexpr int kLeftAxis = 80;
constexpr int kSecondAxis = 62;
constexpr int kBoxWidth = 16;
constexpr int kBoxLabels = 118;
constexpr int kPlotWidth = kColumn - kLeftAxis - kSecondAxis - kBoxWidth - kBoxLabels;
constexpr int kPlotHeight = 250;
constexpr int kRowHeight = 380;
constexpr int kTitleRoom = 66;
constexpr int kBottomNote = 30;

constexpr const char* kNote =
    "grey: no wall contact in the bin;  A-E: t = 3/4 T, T, 5/4 T, 3/2 T, 7/4 T;  M, N: θ = ±90°;  "
    "L (dotted): drum position z_vib/A = sin(2π t/T)";

struct QuarterLine {
  const char* name;
  double t_over_T;
};
constexpr std::array<QuarterLine, 5> kQuarterLines{{{"A", 0.75}, {"B", 1.0}, {"C", 1.25}, {"D", 1.5}, {"E", 1.75}}};

void check_map(const WallForceMap& m, const std::string& what) {
  using style::require;
  require(m.theta_bins >= 2 && m.theta_bins <= kMaxBins,
          what + ": theta_bins = " + std::to_string(m.theta_bins) + "; allowed 2.." + std::to_string(kMaxBins));
  require(m.phase_bins >= 2 && m.phase_bins <= kMaxBins,
          what + ": phase_bins = " + std::to_string(m.phase_bins) + "; allowed 2.." + std::to_string(kMaxBins));
  const auto cells = static_cast<size_t>(m.theta_bins) * static_cast<size_t>(m.phase_bins);
  require(m.fn.size() == cells && m.ftau.size() == cells,
          what + ": fn and ftau need theta_bins * phase_bins = " + std::to_string(cells) + " values, got " +
              std::to_string(m.fn.size()) + " and " + std::to_string(m.ftau.size()));
  const auto finite_or_nan = [](double v) { return std::isfinite(v) || std::isnan(v); };
  require(
      std::all_of(m.fn.begin(), m.fn.end(), finite_or_nan) && std::all_of(m.ftau.begin(), m.ftau.end(), finite_or_nan),
      what + ": fn and ftau must be finite or NaN (no data), not infinite");
  require(std::isfinite(m.periods_averaged) && m.periods_averaged >= 0,
          what + ": periods_averaged must be finite and >= 0");
}

// The map of `values` on the (t/T, θ) grid, the phase bins repeated to cover
// t/T from kFirstT to kLastT and one bin beyond each end (clipped by the
// axis), one row per θ bin.
void write_map(std::ostream& gp, const std::string& block, const WallForceMap& m, const std::vector<double>& values) {
  const double dt = 1.0 / m.phase_bins;
  const int first = static_cast<int>(std::floor(kFirstT / dt)) - 1;
  const int last = static_cast<int>(std::ceil(kLastT / dt)) + 1;
  gp << block << " << EOD\n";
  for (int i = 0; i < m.theta_bins; ++i) {
    const double theta = -180.0 + 360.0 * (i + 0.5) / m.theta_bins;
    for (int j = first; j < last; ++j) {
      const int k = ((j % m.phase_bins) + m.phase_bins) % m.phase_bins;
      gp << style::datum((j + 0.5) * dt) << " " << style::datum(theta) << " "
         << style::datum(values[static_cast<size_t>(i) * static_cast<size_t>(m.phase_bins) + static_cast<size_t>(k)])
         << "\n";
    }
    gp << "\n";
  }
  gp << "EOD\n";
}

double max_abs(const std::vector<double>& values) {
  double top = 0;
  for (const double v : values)
    if (std::isfinite(v)) top = std::max(top, std::abs(v));
  return top;
}

// Everything of one panel except the palette and colour range: axes, lines
// M, N, A-E, L, the no-data background and the plot command.
void write_panel(std::ostream& gp, const std::string& block, const std::string& title, const std::string& cblabel,
                 const style::Box& box, double px_x, const std::string& note) {
  using namespace style;
  write_margins(gp, box);
  gp << "unset object\nunset arrow\nunset label\n"
     << "set object 1 rectangle from graph 0,0 to graph 1,1 behind fc rgb '#c8c8c8' fs solid 1.0 noborder\n"
     << "set title " << gnuplot_quote(title) << " noenhanced offset 0,0.5\n"
     << "set xrange [" << kFirstT << ":" << kLastT << "]\nset yrange [-180:180]\n"
     << "set xtics 0.5,0.25,2 format '%g' nomirror\nset mxtics 1\n"
     << "set ytics -180,90,180 nomirror\nset mytics 3\n"
     << "set y2range [" << -kDrumAxisHalfRange << ":" << kDrumAxisHalfRange << "]\n"
     << "set y2tics -1,1,1 format '%g'\nset my2tics 2\n"
     << "set xlabel 't / T'\nset ylabel 'θ [deg]'\nset y2label 'z_{vib} / A' offset -1.5,0\n"
     << "set cblabel " << gnuplot_quote(cblabel) << " offset -0.5,0\n"
     << "set colorbox vertical user origin " << box.right + kSecondAxis * px_x << "," << box.bottom << " size "
     << kBoxWidth * px_x << "," << box.top - box.bottom << " border\n";
  // M and N: θ = ±90°; A-E: quarter periods; labels outside the plot area.
  gp << "set arrow 1 from graph 0, first 90 to graph 1, first 90 nohead dt 2 lw 1.2 lc rgb '#202020' front\n"
     << "set arrow 2 from graph 0, first -90 to graph 1, first -90 nohead dt 2 lw 1.2 lc rgb '#202020' front\n"
     << "set label 1 'M' at graph 1, first 90 right offset -0.4,0.6 front font ',12'\n"
     << "set label 2 'N' at graph 1, first -90 right offset -0.4,0.6 front font ',12'\n";
  for (size_t q = 0; q < kQuarterLines.size(); ++q) {
    gp << "set arrow " << q + 3 << " from " << kQuarterLines[q].t_over_T << ", graph 0 to " << kQuarterLines[q].t_over_T
       << ", graph 1 nohead dt 2 lw 1.2 lc rgb '#202020' front\n"
       << "set label " << q + 3 << " '" << kQuarterLines[q].name << "' at " << kQuarterLines[q].t_over_T
       << ", graph 1 center offset 0,0.55 front font ',12'\n";
  }
  // L: z_vib/A = sin(2π t/T), labelled beside its maximum at t = 5/4 T.
  const double t_label = 1.31;
  const double theta_label = 180.0 / kDrumAxisHalfRange * std::sin(2 * std::numbers::pi * t_label) + 16.0;
  if (!note.empty())
    gp << "set label 20 " << gnuplot_quote(note) << " at screen 0.5,0 center offset 0,0.9 font ',11' noenhanced\n";
  gp << "set label 10 'L' at " << t_label << "," << theta_label << " left front font ',12'\n"
     << "set samples 400\n"
     << "plot " << block << " using 1:2:3 with image notitle, "
     << "sin(2*pi*x) axes x1y2 with lines dt 3 lw 2.4 lc rgb '#000000' notitle\n";
}

}  // namespace

void plot_wall_force_maps(const std::string& path, const std::vector<WallForceMap>& maps) {
  using style::require;
  require(!maps.empty() && maps.size() <= kMaxCases,
          "maps: give 1 to " + std::to_string(kMaxCases) + " cases, got " + std::to_string(maps.size()));
  for (size_t i = 0; i < maps.size(); ++i) check_map(maps[i], "maps[" + std::to_string(i) + "]");
  image_format_for_path(path);  // reject a bad extension before any work

  const int rows = static_cast<int>(maps.size());
  const CanvasSize size{kWidth, rows * kRowHeight + kBottomNote};
  const double px_x = 1.0 / size.width, px_y = 1.0 / size.height;

  render_to_file(
      path,
      [&](std::ostream& gp) {
        using namespace style;
        write_base(gp);
        gp << "set multiplot\n";
        for (int row = 0; row < rows; ++row) {
          const auto i = static_cast<size_t>(row);
          const WallForceMap& m = maps[i];
          const double top = 1.0 - (row * kRowHeight + kTitleRoom) * px_y;
          const double bottom = top - kPlotHeight * px_y;
          const std::string periods =
              " (averaged over " + plain(std::round(m.periods_averaged)) + " periods)";

          // (1) normal force: white (none) to dark brown (strong).
          const std::string fn_block = "$fn" + std::to_string(i);
          write_map(gp, fn_block, m, m.fn);
          double lo = 0, hi = 0;
          for (const double v : m.fn)
            if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
          if (hi - lo <= 0) hi = lo + 1;
          gp << "set palette defined (0 '#ffffff', 0.2 '#fff3b0', 0.45 '#fdb863', 0.7 '#e66101', 1 '#5b1a05')\n"
             << "set cbrange [" << datum(lo) << ":" << datum(hi) << "]\nset cbtics autofreq\n";
          double left = kLeftAxis * px_x;
          write_panel(gp, fn_block, panel_label(i, 1) + " " + m.title + ": normal force" + periods, "F_n [N]",
                      {left, left + kPlotWidth * px_x, bottom, top}, px_x, "");

          // (2) tangential force: blue (clockwise) - white (0) - red (counterclockwise).
          const std::string ft_block = "$ft" + std::to_string(i);
          write_map(gp, ft_block, m, m.ftau);
          double half = max_abs(m.ftau);
          if (half <= 0) half = 1;
          gp << "set palette defined (-1 '#053061', -0.6 '#4393c3', -0.2 '#d1e5f0', 0 '#f7f7f7', 0.2 '#fddbc7', "
                "0.6 '#d6604d', 1 '#67001f')\n"
             << "set cbrange [" << datum(-half) << ":" << datum(half) << "]\nset cbtics autofreq\n";
          left += kColumn * px_x;
          write_panel(gp, ft_block, panel_label(i, 2) + " " + m.title + ": tangential force" + periods,
                      "F_τ [N]  (> 0: CCW)", {left, left + kPlotWidth * px_x, bottom, top}, px_x,
                      row + 1 == rows ? kNote : "");
        }
        gp << "unset multiplot\n";
      },
      size);
}

}  // namespace drumseg::plots
