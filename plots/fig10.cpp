#include "plots/fig10.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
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
constexpr std::array<int, kFig10MaxFrictions> kPoints{5, 7, 9, 11, 13, 15};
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

void check_curves(const std::vector<QbarCurve>& curves, const std::string& what) {
  using style::require;
  require(!curves.empty() && curves.size() <= kPoints.size(), what + ": give 1 to " + std::to_string(kPoints.size()) +
                                                                  " friction coefficients, got " +
                                                                  std::to_string(curves.size()));
  for (size_t i = 0; i < curves.size(); ++i) {
    check_curve(curves[i], what + "[" + std::to_string(i) + "]");
    for (size_t j = 0; j < i; ++j)
      require(curves[j].mu != curves[i].mu, what + ": mu = " + style::plain(curves[i].mu) + " given twice");
  }
}

// One panel: datablocks, title, axes, theory crossings, case letters, plot.
// rank_of(mu): marker and colour index; y_lo, y_hi: the shared Q̄ range.
void write_panel(std::ostream& gp, size_t panel, const QbarPanel& p, const std::function<size_t(double)>& rank_of,
                 double y_lo, double y_hi, const std::vector<std::pair<std::string, double>>& labelled_points) {
  using namespace style;
  const auto& curves = p.curves;
  const double pad = 0.12 * (y_hi - y_lo);
  std::vector<size_t> order(curves.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return curves[a].mu < curves[b].mu; });
  gp << "unset arrow\nunset label\n";
  for (size_t i = 0; i < curves.size(); ++i) {
    std::vector<QbarPoint> points = curves[i].points;
    std::sort(points.begin(), points.end(), [](const QbarPoint& a, const QbarPoint& b) { return a.Phi < b.Phi; });
    gp << "$qbar" << panel << "_" << i << " << EOD\n";
    for (const auto& q : points) gp << datum(q.Phi) << " " << datum(q.qbar) << " " << datum(q.qbar_err) << "\n";
    gp << "EOD\n";
  }

  gp << "set title " << gnuplot_quote(p.title.empty() ? "Central flow rate against filling fraction" : p.title)
     << " noenhanced\n"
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
  for (const auto& c : curves) {
    const char* colour = kSeries[rank_of(c.mu)];
    for (const double phi : c.theory_zero_crossings_Phi) {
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
      for (const auto& q : c.points) {
        const double distance = std::abs(q.Phi - target);
        if (distance > kNearPhi) continue;
        if (!found || c.mu > best_mu || (c.mu == best_mu && distance < best_distance)) {
          found = true, best_mu = c.mu, best_distance = distance, x = q.Phi, y = q.qbar + q.qbar_err;
        }
      }
    gp << "set label " << next_id++ << " " << gnuplot_quote(label) << " at " << datum(x) << "," << datum(y)
       << " center offset 0,1.2 boxed front font ',15' noenhanced\n";
  }

  gp << "plot ";
  for (const size_t i : order) {
    const size_t rank = rank_of(curves[i].mu);
    const std::string lc = std::string(" lc rgb '") + kSeries[rank] + "'";
    const std::string block = "$qbar" + std::to_string(panel) + "_" + std::to_string(i);
    gp << block << " using 1:2 with lines lw 1.5" << lc << " notitle, " << block << " using 1:2:3 with yerrorbars pt "
       << kPoints[rank] << " ps 1.6 lw 1.5" << lc << " title " << gnuplot_quote("μ = " + plain(curves[i].mu)) << ", ";
  }
  gp << "keyentry with lines dt 2 lw 1.5 lc rgb '#404040' title 'theory: Φ* where F̄_τ = 0 (Eq. 4)'\n";
}

}  // namespace

void plot_qbar_vs_phi(const std::string& path, const std::vector<QbarCurve>& curves,
                      const std::vector<std::pair<std::string, double>>& labelled_points) {
  plot_qbar_panels(path, {QbarPanel{"", curves}}, labelled_points);
}

void plot_qbar_panels(const std::string& path, const std::vector<QbarPanel>& panels,
                      const std::vector<std::pair<std::string, double>>& labelled_points) {
  using style::require;
  require(!panels.empty() && panels.size() <= 2, "panels: give 1 or 2, got " + std::to_string(panels.size()));
  for (size_t k = 0; k < panels.size(); ++k)
    check_curves(panels[k].curves, panels.size() == 1 ? "curves" : "panels[" + std::to_string(k) + "].curves");
  for (const auto& [label, phi] : labelled_points) {
    require(!label.empty(), "labelled_points: empty label");
    require(std::isfinite(phi) && phi >= 0 && phi <= 1, "labelled_points: '" + label + "': Phi must be in [0, 1]");
  }
  image_format_for_path(path);  // reject a bad extension before any work

  // Markers and colours by rank of μ over all panels, so that μ = 0.1 gets
  // squares and 0.28 circles in whatever order the curves come.
  std::vector<double> mus;
  for (const auto& p : panels)
    for (const auto& c : p.curves)
      if (std::find(mus.begin(), mus.end(), c.mu) == mus.end()) mus.push_back(c.mu);
  std::sort(mus.begin(), mus.end());
  require(mus.size() <= kPoints.size(), "panels: at most " + std::to_string(kPoints.size()) + " values of mu in all");
  const auto rank_of = [&](double mu) {
    return static_cast<size_t>(std::find(mus.begin(), mus.end(), mu) - mus.begin());
  };

  double y_lo = 0, y_hi = 0;
  for (const auto& p : panels)
    for (const auto& c : p.curves)
      for (const auto& q : c.points) y_lo = std::min(y_lo, q.qbar - q.qbar_err), y_hi = std::max(y_hi, q.qbar + q.qbar_err);
  if (y_hi - y_lo <= 0) y_lo = -1, y_hi = 1;

  const CanvasSize size = panels.size() == 1 ? CanvasSize{} : CanvasSize{2000, 800};
  render_to_file(
      path,
      [&](std::ostream& gp) {
        style::write_base(gp);
        style::write_grid(gp);
        if (panels.size() > 1) gp << "set multiplot layout 1," << panels.size() << "\n";
        for (size_t k = 0; k < panels.size(); ++k) write_panel(gp, k, panels[k], rank_of, y_lo, y_hi, labelled_points);
        if (panels.size() > 1) gp << "unset multiplot\n";
      },
      size);
}

}  // namespace drumseg::plots
