#include "plots/fig3b.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "plots/render.h"
#include "plots/style.h"
#include "plots/terminal.h"

namespace drumseg::plots {
namespace {

constexpr size_t kMaxPanels = kFig3bMaxPanels;
constexpr style::PanelRow kRow{380, 92, 15, 62, 92};  // pixels (style.h)

}  // namespace

void check_snapshot(const Snapshot& s, const std::string& what) {
  using style::require;
  const size_t n = s.x.size();
  require(n > 0, what + ": no grains");
  require(s.z.size() == n && s.heavy.size() == n && s.radius.size() == n,
          what + ": x, z, heavy and radius must have one entry per grain (sizes " + std::to_string(n) + ", " +
              std::to_string(s.z.size()) + ", " + std::to_string(s.heavy.size()) + ", " +
              std::to_string(s.radius.size()) + ")");
  require(style::all_finite(s.x) && style::all_finite(s.z), what + ": x and z must be finite");
  for (size_t i = 0; i < n; ++i) {
    require(std::isfinite(s.radius[i]) && s.radius[i] > 0,
            what + ": radius[" + std::to_string(i) + "] must be finite and > 0");
  }
}

void write_snapshot_plot(std::ostream& gp, const Snapshot& s, double drum_radius, const std::string& title) {
  using namespace style;
  // Columns: x [mm], z [mm], radius [mm], 1 heavy / 0 light.
  gp << "$grains << EOD\n";
  for (size_t i = 0; i < s.x.size(); ++i)
    gp << datum(s.x[i] * kMillimetre) << " " << datum(s.z[i] * kMillimetre) << " " << datum(s.radius[i] * kMillimetre)
       << " " << (s.heavy[i] ? 1 : 0) << "\n";
  gp << "EOD\n";

  const double r_mm = drum_radius * kMillimetre;
  gp << "unset object\n";
  write_drum(gp, drum_radius, 1);
  write_drum_ranges(gp, drum_radius);
  gp << "set title " << gnuplot_quote(title) << " noenhanced\n"
     << "set xlabel 'x [mm]'\nset ylabel 'z [mm]'\n"
     << "set xtics " << r_mm / 2 << "\nset ytics 0," << r_mm / 2 << "\n"
     << "set mxtics 2\nset mytics 2\n";
  gp << "plot $grains using 1:($4 == 0 ? $2 : NaN):3 with circles fs solid 1.0 border lw 0.5 lc rgb '" << kGlassEdge
     << "' fc rgb '" << kGlassFill << "' notitle, "
     << "$grains using 1:($4 == 1 ? $2 : NaN):3 with circles fs solid 1.0 border lw 0.5 lc rgb '" << kSteelEdge
     << "' fc rgb '" << kSteelFill << "' notitle\n";
}

void write_snapshot_key(std::ostream& gp, double bottom) {
  using namespace style;
  write_key_strip(gp, {0, 1, bottom, 1},
                  std::string("keyentry with circles fs solid 1.0 border lw 0.5 lc rgb '") + kGlassEdge + "' fc rgb '" +
                      kGlassFill + "' title 'light (glass)', " +
                      "keyentry with circles fs solid 1.0 border lw 0.5 lc rgb '" + kSteelEdge + "' fc rgb '" +
                      kSteelFill + "' title 'heavy (steel)'");
}

void plot_snapshots(const std::string& path, const std::vector<Snapshot>& panels, double drum_radius) {
  style::require(
      !panels.empty() && panels.size() <= kMaxPanels,
      "panels: give 1 to " + std::to_string(kMaxPanels) + " snapshots, got " + std::to_string(panels.size()));
  style::require(std::isfinite(drum_radius) && drum_radius > 0, "drum_radius must be finite and > 0 [m]");
  for (size_t i = 0; i < panels.size(); ++i) check_snapshot(panels[i], "panels[" + std::to_string(i) + "]");
  image_format_for_path(path);  // reject a bad extension before any work

  const int n = static_cast<int>(panels.size());
  const CanvasSize size = kRow.canvas(n);
  render_to_file(
      path,
      [&](std::ostream& gp) {
        style::write_base(gp);
        gp << "set multiplot\n";
        style::write_panel_row(gp, kRow, n, [&](int i) {
          write_snapshot_plot(gp, panels[static_cast<size_t>(i)], drum_radius,
                              style::panel_label(static_cast<size_t>(i)) + " " + panels[static_cast<size_t>(i)].title);
        });
        write_snapshot_key(gp, 1.0 - 40.0 / size.height);
        gp << "unset multiplot\n";
      },
      size);
}

}  // namespace drumseg::plots
