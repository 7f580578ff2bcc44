#include "plots/fig10.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include "plots/render.h"
#include "plots/style.h"
#include "plots/terminal.h"

namespace drumseg::plots {
namespace {

// gnuplot point types by rank of μ: filled squares, circles, up triangles,
// down triangles, diamonds, pentagons.
constexpr std::array<int, 6> kPoints{5, 7, 9, 11, 13, 15};
constexpr double kNearPhi = 0.03;

void check_curve(const QbarCurve& c, const std::string& what) {
  using style::require;
  require(std::isfinite(c.mu) && c.mu >= 0, what + ": mu must be finite and >= 0");
  require(!c.points.empty(), what + ": no points");
  for (size_t k = 0; k < c.points.size(); ++k) {
    const QbarPoint& p = c.points[k];
    const std::string where = what + ".points[" + std::to_string(k) + "]";
    require(std::isfinite(p.Phi) && p.Phi >= 0 && p.Phi <= 1, where + ": Phi must be in [0, 1]");
    require(std::isfinite(p.qbar), where + ": qbar must be finite");
    require(std::isfinite(p.qbar_err) && p.qbar_err >= 0, where + ": qbar_err must be finite and >= 0");
  }
  for (const double phi : c.theory_zero_crossings_Phi)
    require(std::isfinite(phi) && phi >= 0 && phi <= 1, what + ": theory_zero_crossings_Phi must be in [0, 1]");
}

}  // namespace

void plot_qbar_vs_phi(const std::string& path, const std::vector<QbarCurve>& curves,
                      const std::vector<std::pair<std::string, double>>& labelled_points) {
  using style::require;
  require(!curves.empty() && curves.size() <= kPoints.size(), "curves: give 1 to " + std::to_string(kPoints.size()) +
                                                                  " friction coefficients, got " +
                                                                  std::to_string(curves.size()));
  for (size_t i = 0; i < curves.size(); ++i) {
    check_curve(curves[i], "curves[" + std::to_string(i) + "]");
    for (size_t j = 0; j < i; ++j)
      require(curves[j].mu != curves[i].mu, "curves: mu = " + style::plain(curves[i].mu) + " given twice");
  }
  for (const auto& [label, phi] : labelled_points) {
    require(!label.empty(), "labelled_points: empty label");
    require(std::isfinite(phi) && phi >= 0 && phi <= 1, "labelled_points: '" + label + "': Phi must be in [0, 1]");
  }
  image_format_for_path(path);  // reject a bad extension before any work

  // Markers and colours by rank of μ, so that μ = 0.1 gets squares and 0.28
  // circles in whatever order the curves come.
  std::vector<size_t> order(curves.size()), rank(curves.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return curves[a].mu < curves[b].mu; });
  for (size_t r = 0; r < order.size(); ++r) rank[order[r]] = r;

  double y_lo = 0, y_hi = 0;
  for (const auto& c : curves)
    for (const auto& p : c.points)
      y_lo = std::min(y_lo, p.qbar - p.qbar_err), y_hi = std::max(y_hi, p.qbar + p.qbar_err);
  if (y_hi - y_lo <= 0) y_lo = -1, y_hi = 1;
  const double pad = 0.12 * (y_hi - y_lo);

  render_to_file(path, [&](std::ostream& gp) {
    using namespace style;
    write_base(gp);
    write_grid(gp);
    for (size_t i = 0; i < curves.size(); ++i) {
      std::vector<QbarPoint> points = curves[i].points;
      std::sort(points.begin(), points.end(), [](const QbarPoint& a, const QbarPoint& b) { return a.Phi < b.Phi; });
      gp << "$qbar" << i << " << EOD\n";
      for (const auto& p : points) gp << datum(p.Phi) << " " << datum(p.qbar) << " " << datum(p.qbar_err) << "\n";
      gp << "EOD\n";
    }

    gp << "set title 'Central flow rate against filling fraction'\n"
       << "set xlabel 'filling fraction Φ'\nset ylabel 'Q̄ [s^{-1}]   (> 0: clockwise)'\n"
       << "set xrange [0:1]\nset xtics 0,0.1,1 format '%.1f'\nset mxtics 2\nset mytics 2\n"
       << "set yrange [" << datum(y_lo - pad) << ":" << datum(y_hi + 1.6 * pad) << "]\n"
       << "set key top left box opaque samplen 2.5 spacing 1.3\n"
       << "set style textbox opaque noborder margins 1,1\n"
       << "set arrow 1 from 0,0 to 1,0 nohead dt 1 lw 1.2 lc rgb '#606060' back\n";

    // Theory zero crossings: dashed verticals, labels rotated along them;
    // crossings of different curves closer than 0.04 get their labels apart.
    int next_id = 2;
    std::vector<double> labelled;
    for (size_t i = 0; i < curves.size(); ++i) {
      const char* colour = kSeries[rank[i]];
      for (const double phi : curves[i].theory_zero_crossings_Phi) {
        const auto near =
            std::count_if(labelled.begin(), labelled.end(), [&](double other) { return std::abs(other - phi) < 0.04; });
        gp << "set arrow " << next_id << " from " << datum(phi) << ", graph 0 to " << datum(phi)
           << ", graph 1 nohead dt 2 lw 1.5 lc rgb '" << colour << "' back\n"
           << "set label " << next_id << " " << gnuplot_quote("Φ* = " + fixed(phi, 4)) << " at " << datum(phi)
           << ", graph " << 0.03 + 0.3 * static_cast<double>(near) << " left rotate by 90 offset -0.5,0 tc rgb '"
           << colour << "' front\n";
        labelled.push_back(phi);
        ++next_id;
      }
    }

    // Case letters: above the error bar of the nearest point within kNearPhi.
    for (const auto& [label, target] : labelled_points) {
      double best_mu = -1, best_distance = kNearPhi, x = target, y = 0;
      bool found = false;
      for (const auto& c : curves)
        for (const auto& p : c.points) {
          const double distance = std::abs(p.Phi - target);
          if (distance > kNearPhi) continue;
          if (!found || c.mu > best_mu || (c.mu == best_mu && distance < best_distance)) {
            found = true, best_mu = c.mu, best_distance = distance, x = p.Phi, y = p.qbar + p.qbar_err;
          }
        }
      gp << "set label " << next_id++ << " " << gnuplot_quote(label) << " at " << datum(x) << "," << datum(y)
         << " center offset 0,1.2 boxed front font ',15' noenhanced\n";
    }

    gp << "plot ";
    for (const size_t i : order) {
      const std::string lc = std::string(" lc rgb '") + kSeries[rank[i]] + "'";
      const std::string block = "$qbar" + std::to_string(i);
      gp << block << " using 1:2 with lines lw 1.5" << lc << " notitle, " << block << " using 1:2:3 with yerrorbars pt "
         << kPoints[rank[i]] << " ps 1.6 lw 1.5" << lc << " title " << gnuplot_quote("μ = " + plain(curves[i].mu))
         << ", ";
    }
    gp << "keyentry with lines dt 2 lw 1.5 lc rgb '#404040' title 'theory: Φ* where F̄_τ = 0 (Eq. 4)'\n";
  });
}

}  // namespace drumseg::plots
