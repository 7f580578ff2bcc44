#include "plots/fig5.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "plots/render.h"
#include "plots/style.h"
#include "plots/terminal.h"

namespace drumseg::plots {
namespace {

constexpr size_t kMaxCases = kFig5MaxCases;
constexpr size_t kMaxTracks = kFig5MaxTracks;
static_assert(kMaxTracks <= style::kSeries.size());
constexpr int kSymbolsPerCurve = 28;

// Pixels. A row: title, plot area kPlotHeight high, x axis; columns: z̄(t),
// x̄(t) of width kTimeWidth, then the square trajectory panel and its key.
constexpr int kWidth = 1600;
constexpr int kPlotHeight = 230;
constexpr int kRowHeight = 345;
constexpr int kTopPad = 40;  // the figure's key
constexpr int kLeftAxis = 78;
constexpr int kGap = 88;
constexpr int kTrackKey = 230;
constexpr int kTimeWidth = (kWidth - kLeftAxis - 2 * kGap - kPlotHeight - kTrackKey) / 2;

void check_series(const MassCentreSeries& s, const std::string& what) {
  using style::require;
  const size_t n = s.t.size();
  require(n >= 2, what + ": need at least 2 times, got " + std::to_string(n));
  require(s.z_heavy.size() == n && s.z_light.size() == n && s.x_heavy.size() == n && s.x_light.size() == n,
          what + ": z_heavy, z_light, x_heavy and x_light must have one entry per time (" + std::to_string(n) + ")");
  require(style::all_finite(s.t) && style::all_finite(s.z_heavy) && style::all_finite(s.z_light) &&
              style::all_finite(s.x_heavy) && style::all_finite(s.x_light),
          what + ": times and mass centres must be finite");
  style::require_increasing(s.t, what + ": t");
}

void check_track(const GrainTrack& g, const std::string& what) {
  using style::require;
  require(!g.x.empty(), what + ": no points");
  require(g.z.size() == g.x.size(), what + ": x and z must have the same length (" + std::to_string(g.x.size()) + ", " +
                                        std::to_string(g.z.size()) + ")");
  require(style::all_finite(g.x) && style::all_finite(g.z), what + ": x and z must be finite");
}

// Mass centres of one case: t, z_h, z_l, x_h, x_l (mm).
void write_centres(std::ostream& gp, const MassCentreSeries& s, size_t index) {
  using style::datum;
  using style::kMillimetre;
  gp << "$centres" << index << " << EOD\n";
  for (size_t k = 0; k < s.t.size(); ++k)
    gp << datum(s.t[k]) << " " << datum(s.z_heavy[k] * kMillimetre) << " " << datum(s.z_light[k] * kMillimetre) << " "
       << datum(s.x_heavy[k] * kMillimetre) << " " << datum(s.x_light[k] * kMillimetre) << "\n";
  gp << "EOD\n";
}

// Heavy (solid) and light (open) curves of columns `heavy`, `light`.
void write_species_plot(std::ostream& gp, const std::string& block, int heavy, int light, int interval) {
  using namespace style;
  gp << "plot " << block << " using 1:" << heavy << " with linespoints lw 1.3 pt " << kHeavyPoint << " ps 1.0 pi "
     << interval << " lc rgb '" << kHeavyLine << "', " << block << " using 1:" << light
     << " with linespoints lw 1.3 pt " << kLightPoint << " ps 1.0 pi " << interval << " lc rgb '" << kLightLine
     << "'\n";
}

}  // namespace

void plot_mass_centres(const std::string& path, const std::vector<MassCentreSeries>& series,
                       const std::vector<std::vector<GrainTrack>>& tracks_per_case, double drum_radius) {
  using style::require;
  require(!series.empty() && series.size() <= kMaxCases,
          "series: give 1 to " + std::to_string(kMaxCases) + " cases, got " + std::to_string(series.size()));
  require(tracks_per_case.size() == series.size(), "tracks_per_case: one list per case expected (" +
                                                       std::to_string(series.size()) + "), got " +
                                                       std::to_string(tracks_per_case.size()));
  require(std::isfinite(drum_radius) && drum_radius > 0, "drum_radius must be finite and > 0 [m]");
  for (size_t i = 0; i < series.size(); ++i) {
    check_series(series[i], "series[" + std::to_string(i) + "]");
    require(tracks_per_case[i].size() <= kMaxTracks,
            "tracks_per_case[" + std::to_string(i) + "]: at most " + std::to_string(kMaxTracks) + " tracks per case");
    for (size_t k = 0; k < tracks_per_case[i].size(); ++k)
      check_track(tracks_per_case[i][k], "tracks_per_case[" + std::to_string(i) + "][" + std::to_string(k) + "]");
  }
  image_format_for_path(path);  // reject a bad extension before any work

  const int rows = static_cast<int>(series.size());
  const CanvasSize size{kWidth, kTopPad + rows * kRowHeight + 10};
  const double px_x = 1.0 / size.width, px_y = 1.0 / size.height;

  render_to_file(
      path,
      [&](std::ostream& gp) {
        using namespace style;
        write_base(gp);
        for (size_t i = 0; i < series.size(); ++i) write_centres(gp, series[i], i);
        gp << "set multiplot\n";
        for (int row = 0; row < rows; ++row) {
          const auto i = static_cast<size_t>(row);
          const MassCentreSeries& s = series[i];
          const std::string block = "$centres" + std::to_string(i);
          const int interval = std::max(1, static_cast<int>(s.t.size()) / kSymbolsPerCurve);
          const double top = 1.0 - (kTopPad + row * kRowHeight + 40) * px_y;
          const double bottom = top - kPlotHeight * px_y;
          double left = kLeftAxis * px_x;

          // (1) z̄_h, z̄_l against t; the figure's key above the first row.
          gp << "unset object\nunset arrow\nunset label\n"
             << "set size noratio\nset autoscale xy\nset xrange [*:*] noextend\nset yrange [*:*]\n"
             << "set xtics autofreq\nset ytics autofreq\nset mxtics 2\nset mytics 2\n";
          write_grid(gp);
          write_margins(gp, {left, left + kTimeWidth * px_x, bottom, top});
          gp << "set title " << gnuplot_quote(panel_label(i, 1) + " " + s.title) << " noenhanced\n"
             << "set xlabel 't [s]'\nset ylabel 'z̄ [mm]'\n";
          gp << "unset key\n";
          write_species_plot(gp, block, 2, 3, interval);

          // (2) x̄_h, x̄_l against t, with the zero line.
          left += (kTimeWidth + kGap) * px_x;
          write_margins(gp, {left, left + kTimeWidth * px_x, bottom, top});
          gp << "unset key\nset title " << gnuplot_quote(panel_label(i, 2) + " " + s.title) << " noenhanced\n"
             << "set ylabel 'x̄ [mm]'\n"
             << "set arrow 1 from graph 0, first 0 to graph 1, first 0 nohead dt 2 lw 1 lc rgb '#808080' back\n";
          write_species_plot(gp, block, 4, 5, interval);

          // (3) grain trajectories inside the drum.
          left += (kTimeWidth + kGap) * px_x;
          const Box square{left, left + kPlotHeight * px_x, bottom, top};
          write_margins(gp, square);
          gp << "unset grid\nunset arrow\n";
          write_drum(gp, drum_radius, 1);
          write_drum_ranges(gp, drum_radius);
          const double r_mm = drum_radius * kMillimetre;
          gp << "set xtics " << r_mm / 2 << "\nset ytics 0," << r_mm / 2 << "\n"
             << "set title " << gnuplot_quote(panel_label(i, 3) + " " + s.title) << " noenhanced\n"
             << "set xlabel 'x [mm]'\nset ylabel 'z [mm]'\n"
             << "set key at screen " << square.right + 12 * px_x << "," << top
             << " left top vertical Left reverse samplen 2 width 1 spacing 1.1\n";
          const auto& tracks = tracks_per_case[i];
          for (size_t k = 0; k < tracks.size(); ++k) {
            gp << "$track" << i << "_" << k << " << EOD\n";
            for (size_t p = 0; p < tracks[k].x.size(); ++p)
              gp << datum(tracks[k].x[p] * kMillimetre) << " " << datum(tracks[k].z[p] * kMillimetre) << "\n";
            gp << "EOD\n";
          }
          gp << "plot ";
          for (size_t k = 0; k < tracks.size(); ++k) {
            const std::string name = "$track" + std::to_string(i) + "_" + std::to_string(k);
            const std::string lc = std::string(" lc rgb '") + kSeries[k] + "'";
            const int point = tracks[k].heavy ? kHeavyPoint : kLightPoint;
            gp << name << " using 1:2 with lines lw 1.2" << lc << " notitle, " << name
               << " every ::0::0 using 1:2 with points pt " << point << " ps 1.4" << lc << " notitle, "
               << "keyentry with linespoints lw 1.2 pt " << point << lc << " title " << gnuplot_quote(tracks[k].label)
               << " noenhanced, ";
          }
          // Something to plot even without tracks: the drum centre.
          gp << "'+' using (0):(" << r_mm << ") every ::0::0 with points pt 1 ps 0.8 lc rgb '#9a9a9a' notitle\n";
        }
        write_key_strip(gp, {0, 1, 1.0 - kTopPad * px_y, 1},
                        std::string("keyentry with linespoints lw 1.3 pt ") + std::to_string(kHeavyPoint) +
                            " lc rgb '" + kHeavyLine + "' title 'heavy (steel)', keyentry with linespoints lw 1.3 pt " +
                            std::to_string(kLightPoint) + " lc rgb '" + kLightLine + "' title 'light (glass)'");
        gp << "unset multiplot\n";
      },
      size);
}

}  // namespace drumseg::plots
