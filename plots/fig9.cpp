#include "plots/fig9.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "plots/render.h"
#include "plots/style.h"
#include "plots/terminal.h"

namespace drumseg::plots {
namespace {

constexpr size_t kMaxCases = kFig9MaxSeries;

// Pixels: a column holds the Q axis, the plot area and the z_vib axis; a row
// the title, the key, the plot area and the t axis.
constexpr int kWidth = 1500;
constexpr int kLeftAxis = 82;
constexpr int kSecondAxis = 88;
constexpr int kColumnGap = 20;
constexpr int kPlotHeight = 300;
constexpr int kRowHeight = 440;
constexpr int kTitleRoom = 66;  // two title lines
constexpr int kKeyStrip = 40;

// Share of the panel height above the Q curves, kept for the drum position.
constexpr double kDrumShare = 0.24;

void check_series(const FlowRateSeries& s, const std::string& what) {
  using style::require;
  const size_t n = s.t.size();
  require(n >= 2, what + ": need at least 2 times, got " + std::to_string(n));
  require(s.q_bottom.size() == n && s.q_middle.size() == n && s.q_top.size() == n && s.drum_z.size() == n,
          what + ": q_bottom, q_middle, q_top and drum_z must have one entry per time (" + std::to_string(n) + ")");
  require(style::all_finite(s.t) && style::all_finite(s.q_bottom) && style::all_finite(s.q_middle) &&
              style::all_finite(s.q_top) && style::all_finite(s.drum_z),
          what + ": times, flow rates and drum positions must be finite");
  style::require_increasing(s.t, what + ": t");
  require(std::isfinite(s.qbar_plus) && s.qbar_plus >= 0,
          what + ": qbar_plus (sum of the positive mean flow rates) must be finite and >= 0");
  require(std::isfinite(s.qbar_minus) && s.qbar_minus <= 0,
          what + ": qbar_minus (sum of the negative mean flow rates) must be finite and <= 0");
}

}  // namespace

void plot_flow_rates(const std::string& path, const std::vector<FlowRateSeries>& series) {
  using style::require;
  require(!series.empty() && series.size() <= kMaxCases,
          "series: give 1 to " + std::to_string(kMaxCases) + " cases, got " + std::to_string(series.size()));
  for (size_t i = 0; i < series.size(); ++i) check_series(series[i], "series[" + std::to_string(i) + "]");
  image_format_for_path(path);  // reject a bad extension before any work

  const int n = static_cast<int>(series.size());
  const int cols = std::min(n, 2);
  const int rows = (n + cols - 1) / cols;
  const int column = kWidth / 2;
  const int plot_width = column - kLeftAxis - kSecondAxis - kColumnGap;
  const CanvasSize size{cols == 1 ? column + 60 : kWidth, kKeyStrip + rows * kRowHeight + 10};
  const double px_x = 1.0 / size.width, px_y = 1.0 / size.height;

  render_to_file(
      path,
      [&](std::ostream& gp) {
        using namespace style;
        write_base(gp);
        gp << "set multiplot\n";
        for (int p = 0; p < n; ++p) {
          const auto i = static_cast<size_t>(p);
          const FlowRateSeries& s = series[i];
          const int row = p / cols, col = p % cols;
          const double left = (col * column + kLeftAxis) * px_x;
          const double top = 1.0 - (kKeyStrip + row * kRowHeight + kTitleRoom) * px_y;
          write_margins(gp, {left, left + plot_width * px_x, top - kPlotHeight * px_y, top});

          // Columns: t [s], bottom, middle, top [1/s], z_vib [mm].
          gp << "$flow" << i << " << EOD\n";
          for (size_t k = 0; k < s.t.size(); ++k)
            gp << datum(s.t[k]) << " " << datum(s.q_bottom[k]) << " " << datum(s.q_middle[k]) << " "
               << datum(s.q_top[k]) << " " << datum(s.drum_z[k] * kMillimetre) << "\n";
          gp << "EOD\n";

          // Q axis: the curves and both mean lines, with room on top for z_vib.
          double q_lo = std::min(0.0, s.qbar_minus), q_hi = std::max(0.0, s.qbar_plus);
          for (const auto* v : {&s.q_bottom, &s.q_middle, &s.q_top}) {
            q_lo = std::min(q_lo, *std::min_element(v->begin(), v->end()));
            q_hi = std::max(q_hi, *std::max_element(v->begin(), v->end()));
          }
          if (q_hi - q_lo <= 0) q_hi = q_lo + 1;
          const double q_span = (q_hi - q_lo) / (1.0 - kDrumShare - 0.04);
          // z_vib axis: the drum's travel fills the top share of the panel.
          const auto [z_min_it, z_max_it] = std::minmax_element(s.drum_z.begin(), s.drum_z.end());
          double z_lo = *z_min_it * kMillimetre, z_hi = *z_max_it * kMillimetre;
          if (z_hi - z_lo <= 0) z_lo -= 0.5, z_hi += 0.5;
          const double z_span = (z_hi - z_lo) / (kDrumShare - 0.04);
          const double qbar = s.qbar_plus + s.qbar_minus;

          gp << "unset arrow\nunset label\n";
          write_grid(gp);
          const std::string sense = qbar > 0 ? " (clockwise)" : qbar < 0 ? " (counterclockwise)" : "";
          // Two title lines: the case, then the summed mean flow rates.
          gp << "set title " << gnuplot_quote(panel_label(i) + " " + s.title) << " . \"\\n\" . "
             << gnuplot_quote("Q̄⁺ = " + fixed(s.qbar_plus, 4) + ",  Q̄⁻ = " + fixed(s.qbar_minus, 4) +
                              ",  Q̄ = " + fixed(qbar, 4) + " s⁻¹" + sense)
             << " noenhanced\n"
             << "set xrange [" << datum(s.t.front()) << ":" << datum(s.t.back()) << "]\n"
             << "set yrange [" << datum(q_lo - 0.02 * q_span) << ":" << datum(q_lo + 0.98 * q_span) << "]\n"
             << "set y2range [" << datum(z_hi + 0.02 * z_span - z_span) << ":" << datum(z_hi + 0.02 * z_span) << "]\n"
             << "set xtics autofreq nomirror\nset mxtics 2\nset ytics autofreq nomirror\nset mytics 2\n"
             << "set y2tics " << datum(z_lo) << "," << datum((z_hi - z_lo) / 2) << "," << datum(z_hi)
             << " format '%.2f' textcolor rgb '" << kDrumMotion << "'\n"
             << "set xlabel 't [s]'\nset ylabel 'Q_z [s^{-1}]'\n"
             << "set y2label 'z_{vib} [mm]' textcolor rgb '" << kDrumMotion << "' offset -0.5,"
             << (0.5 - kDrumShare / 2 - 0.02) * kPlotHeight / 17.0 << "\n"
             << "unset key\n"
             << "plot $flow" << i << " using 1:2 with lines lw 1.4 lc rgb '" << kSeries[0] << "', "
             << "$flow" << i << " using 1:3 with lines lw 1.4 lc rgb '" << kSeries[1] << "', "
             << "$flow" << i << " using 1:4 with lines lw 1.4 lc rgb '" << kSeries[2] << "', " << datum(s.qbar_plus)
             << " with lines dt 2 lw 2 lc rgb 'black', " << datum(s.qbar_minus)
             << " with lines dt 4 lw 2 lc rgb 'black', $flow" << i << " using 1:5 axes x1y2 with lines lw 1.6 lc rgb '"
             << kDrumMotion << "'\n";
        }
        const auto line = [](const char* colour, const std::string& extra, const std::string& title) {
          return std::string("keyentry with lines lw 2 lc rgb '") + colour + "' " + extra + " title " +
                 gnuplot_quote(title) + " noenhanced";
        };
        write_key_strip(gp, {0, 1, 1.0 - kKeyStrip * px_y, 1},
                        line(kSeries[0], "", "bottom") + ", " + line(kSeries[1], "", "middle") + ", " +
                            line(kSeries[2], "", "top subregion") + ", " + line("black", "dt 2", "Q̄⁺") + ", " +
                            line("black", "dt 4", "Q̄⁻") + ", " + line(kDrumMotion, "", "drum position"));
        gp << "unset multiplot\n";
      },
      size);
}

}  // namespace drumseg::plots
