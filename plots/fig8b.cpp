#include "plots/fig8b.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

#include "plots/render.h"
#include "plots/style.h"
#include "plots/terminal.h"
#include "theory/wall_drive.h"

namespace drumseg::plots {
namespace {

struct Marker {
  int open;
  int filled;
};

// gnuplot point types: squares, circles, up triangles, down triangles,
// diamonds, pentagons (open, filled).
constexpr std::array<Marker, kFig8bMaxCurves> kMarkers{{{4, 5}, {6, 7}, {8, 9}, {10, 11}, {12, 13}, {14, 15}}};
constexpr std::array<const char*, kFig8bMaxCurves> kColours{"#1f5fa8", "#c0392b", "#2e8b57",
                                              "#8e44ad", "#d35400", "#555555"};

constexpr double kDegree = std::numbers::pi / 180.0;
constexpr int kCurveSteps = 360;   // curve sampled every 0.5 degree
constexpr int kSymbolStep = 6;     // a symbol every 6 degrees

using style::fixed;
using style::plain;

}  // namespace

void plot_fig8b(const std::string& path, const std::vector<double>& mus, double gamma) {
  if (mus.empty() || mus.size() > kMarkers.size())
    throw std::invalid_argument("mus: give 1 to " + std::to_string(kMarkers.size()) +
                                " friction coefficients, got " + std::to_string(mus.size()));
  for (const double mu : mus) theory::mean_tangential_drive_over_mg(0.0, mu, gamma);  // validates
  image_format_for_path(path);  // reject a bad extension before any work

  render_to_file(path, [&](std::ostream& gp) {
    // Data: one datablock per mu with the curve, one with the symbols.
    for (size_t i = 0; i < mus.size(); ++i) {
      gp << "$curve" << i << " << EOD\n";
      for (int k = 0; k <= kCurveSteps; ++k) {
        const double phi = std::numbers::pi * k / kCurveSteps;
        gp << 180.0 * k / kCurveSteps << " " << theory::mean_tangential_drive_over_mg(phi, mus[i], gamma)
           << "\n";
      }
      gp << "EOD\n";
      // Columns: phi [deg], drive, 1 on the Eq. 4a branch (phi <= 90 deg) else 0.
      gp << "$marks" << i << " << EOD\n";
      for (int deg = 0; deg <= 180; deg += kSymbolStep) {
        const double phi = std::numbers::pi * deg / 180;
        gp << deg << " " << theory::mean_tangential_drive_over_mg(phi, mus[i], gamma) << " "
           << (deg <= 90 ? 1 : 0) << "\n";
      }
      gp << "EOD\n";
    }

    // Zero crossings of all curves: phi [deg], 0.
    size_t n_zeros = 0;
    gp << "$zeros << EOD\n";
    for (const double mu : mus) {
      for (const double phi : theory::zero_crossing_angles(mu, gamma)) {
        gp << phi / kDegree << " 0\n";
        ++n_zeros;
      }
    }
    gp << "EOD\n";

    double y_min = -0.5, y_max = 0.0;
    for (const double mu : mus) {
      for (int k = 0; k <= kCurveSteps; ++k) {
        const double v = theory::mean_tangential_drive_over_mg(std::numbers::pi * k / kCurveSteps, mu, gamma);
        y_min = std::min(y_min, v);
        y_max = std::max(y_max, v);
      }
    }
    const double pad = 0.12 * (y_max - y_min);

    gp << "set title " << gnuplot_quote("Eq. 4: period-averaged tangential wall drive, Γ = " + plain(gamma))
       << "\n"
       << "set xlabel 'filling angle φ [deg]'\n"
       << "set ylabel 'F̄_τ / mg   (> 0: counterclockwise)'\n"
       << "set x2label 'filling fraction Φ = φ/π'\n"
       << "set xrange [0:180]\n"
       << "set xtics 0,30,180\nset mxtics 3\n"
       << "set link x2 via x/180 inverse x*180\n"
       << "set x2tics 0,0.1,1 format '%.1f'\n"
       << "set yrange [" << y_min - pad << ":" << y_max + pad << "]\n"
       << "set mytics 2\n"
       << "set grid xtics ytics mxtics mytics back lt 1 lw 0.7 lc rgb '#d0d0d0', lt 1 lw 0.4 lc rgb '#e6e6e6'\n"
       << "set border lw 1.2\n"
       << "set key bottom left box opaque samplen 2.5 spacing 1.3\n"
       << "set arrow from 0,0 to 180,0 nohead dt 2 lw 1.2 lc rgb 'black' back\n"
       << "set arrow from 90," << y_min - pad << " to 90," << y_max + pad
       << " nohead dt 3 lw 1 lc rgb '#777777' back\n"
       << "set label 'φ = π/2' at 91," << y_max + 0.55 * pad << " left tc rgb '#555555'\n";

    // Zero crossings: marked and labelled. Each curve falls through zero, so
    // the label goes above-right of the crossing (below-left near the right
    // edge); labels of crossings closer than 20 degrees are stacked.
    std::vector<double> labelled;
    for (size_t i = 0; i < mus.size(); ++i) {
      for (const double phi : theory::zero_crossing_angles(mus[i], gamma)) {
        const double deg = phi / kDegree;
        const auto near = std::count_if(labelled.begin(), labelled.end(),
                                        [&](double other) { return std::abs(other - deg) < 20; });
        const bool right_edge = deg > 135;
        const double lift = 1.8 + 2.6 * static_cast<double>(near);
        gp << "set label " << labelled.size() + 10 << " \"φ* = " << fixed(deg, 1)
           << "°\\nΦ* = " << fixed(phi / std::numbers::pi, 4) << "\""
           << " at " << deg << ",0 " << (right_edge ? "right" : "left") << " offset "
           << (right_edge ? "-1.2," : "1.2,") << (right_edge ? -lift : lift) << " tc rgb '" << kColours[i]
           << "' front\n";
        labelled.push_back(deg);
      }
    }

    gp << "plot ";
    for (size_t i = 0; i < mus.size(); ++i) {
      const std::string lc = std::string("lc rgb '") + kColours[i] + "'";
      const std::string n = std::to_string(i);
      gp << "$curve" << n << " using 1:2 with lines lw 2 " << lc << " notitle, "
         << "$marks" << n << " using 1:($3 == 1 ? $2 : NaN) with points pt " << kMarkers[i].open
         << " ps 1.6 " << lc << " notitle, "
         << "$marks" << n << " using 1:($3 == 0 ? $2 : NaN) with points pt " << kMarkers[i].filled
         << " ps 1.6 " << lc << " notitle, "
         << "keyentry with linespoints lw 2 pt " << kMarkers[i].open << " ps 1.6 " << lc << " title "
         << gnuplot_quote("μ = " + plain(mus[i])) << ", ";
    }
    if (n_zeros > 0) gp << "$zeros using 1:2 with points pt 3 ps 2.5 lw 2 lc rgb 'black' notitle, ";
    gp << "keyentry with points pt 6 ps 1.6 lc rgb 'black' title 'open: φ ≤ π/2 (Eq. 4a)', "
       << "keyentry with points pt 7 ps 1.6 lc rgb 'black' title 'filled: φ > π/2 (Eq. 4b)'";
    if (n_zeros > 0) gp << ", keyentry with points pt 3 ps 2.5 lw 2 lc rgb 'black' title 'zero crossing'";
    gp << "\n";
  });
}

}  // namespace drumseg::plots
