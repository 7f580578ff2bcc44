#include "plots/flow_field.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "plots/render.h"
#include "plots/style.h"
#include "plots/terminal.h"

namespace drumseg::plots {
namespace {

constexpr style::PanelRow kRow{420, 92, 15, 84, 92};  // pixels (style.h); room below for the scale
constexpr const char* kArrow = "#d35400";

void check_map(const FlowFieldMap& m, const std::string& what) {
  using style::require;
  require(m.nx > 0 && m.nz > 0 && std::isfinite(m.cell) && m.cell > 0, what + ": needs nx, nz >= 1 and a cell > 0 m");
  const size_t cells = static_cast<size_t>(m.nx) * static_cast<size_t>(m.nz);
  require(m.ux.size() == cells && m.uz.size() == cells && m.grains.size() == cells && m.heavy_share.size() == cells,
          what + ": ux, uz, grains and heavy_share must hold nx * nz = " + std::to_string(cells) + " cells");
}

bool inside_drum(const FlowFieldMap& m, int ix, int iz, double radius) {
  const double x = m.x0 + (ix + 0.5) * m.cell, z = m.z0 + (iz + 0.5) * m.cell;
  return std::hypot(x, z - radius) <= radius;
}

// The speed [m/s] drawn one cell long: the 90th percentile of the drawn
// cells' speeds over 0.9 (the surface's few fast cells would otherwise
// shrink the bed's roll to dots); 0 when no cell is drawn.
double speed_of_one_cell(const FlowFieldMap& m, double radius) {
  std::vector<double> speeds;
  for (int iz = 0; iz < m.nz; ++iz)
    for (int ix = 0; ix < m.nx; ++ix) {
      const size_t c = static_cast<size_t>(iz) * m.nx + ix;
      if (m.grains[c] >= kFlowFieldMinGrains && std::isfinite(m.ux[c]) && std::isfinite(m.uz[c]) &&
          inside_drum(m, ix, iz, radius))
        speeds.push_back(std::hypot(m.ux[c], m.uz[c]));
    }
  if (speeds.empty()) return 0.0;
  const size_t k = (speeds.size() - 1) * 9 / 10;
  std::nth_element(speeds.begin(), speeds.begin() + static_cast<long>(k), speeds.end());
  return speeds[k] / 0.9;
}

void write_panel(std::ostream& gp, const FlowFieldMap& m, double drum_radius, const std::string& title) {
  using namespace style;
  const double unit = speed_of_one_cell(m, drum_radius);
  const double scale = unit > 0 ? m.cell / unit : 0.0;  // m per (m/s)
  // Cells: x, z centre [mm], half side [mm], heavy share.
  gp << "$cells << EOD\n";
  const double half = 0.5 * m.cell * kMillimetre;
  for (int iz = 0; iz < m.nz; ++iz)
    for (int ix = 0; ix < m.nx; ++ix) {
      const size_t c = static_cast<size_t>(iz) * m.nx + ix;
      if (!std::isfinite(m.heavy_share[c]) || !inside_drum(m, ix, iz, drum_radius)) continue;
      gp << datum((m.x0 + (ix + 0.5) * m.cell) * kMillimetre) << " " << datum((m.z0 + (iz + 0.5) * m.cell) * kMillimetre)
         << " " << datum(half) << " " << datum(m.heavy_share[c]) << "\n";
    }
  gp << "EOD\n$arrows << EOD\n";
  for (int iz = 0; iz < m.nz; ++iz)
    for (int ix = 0; ix < m.nx; ++ix) {
      const size_t c = static_cast<size_t>(iz) * m.nx + ix;
      if (!(m.grains[c] >= kFlowFieldMinGrains) || !std::isfinite(m.ux[c]) || !std::isfinite(m.uz[c]) ||
          !inside_drum(m, ix, iz, drum_radius))
        continue;
      // Arrows longer than 1.5 cells are cut there (the surface's).
      const double cut = std::min(1.0, 1.5 * m.cell / (std::hypot(m.ux[c], m.uz[c]) * scale + 1e-300));
      const double dx = m.ux[c] * scale * cut * kMillimetre, dz = m.uz[c] * scale * cut * kMillimetre;
      gp << datum((m.x0 + (ix + 0.5) * m.cell) * kMillimetre - dx / 2) << " "
         << datum((m.z0 + (iz + 0.5) * m.cell) * kMillimetre - dz / 2) << " " << datum(dx) << " " << datum(dz) << "\n";
    }
  gp << "EOD\n";
  const double r_mm = drum_radius * kMillimetre;
  gp << "unset object\nunset label\n";
  write_drum(gp, drum_radius, 1);
  write_drum_ranges(gp, drum_radius);
  gp << "set title " << gnuplot_quote(title) << " noenhanced\n"
     << "set xlabel 'x [mm]'\nset ylabel 'z [mm]'\n"
     << "set xtics " << r_mm / 2 << "\nset ytics 0," << r_mm / 2 << "\nset mxtics 2\nset mytics 2\n"
     << "set cbrange [0:1]\nunset colorbox\n"
     << "set palette defined (0 '" << kGlassFill << "', 1 '" << kSteelFill << "')\n"
     << "set label 10 " << gnuplot_quote("arrow of one cell (" + plain(m.cell * kMillimetre) + " mm): " +
                                         fixed(unit * kMillimetre, 2) + " mm/s; cut at 1.5 cells")
     << " at graph 0.5, graph -0.17 center font ',11' noenhanced\n";
  gp << "plot $cells using 1:2:3:3:4 with boxxyerror fs solid 1.0 noborder fc palette notitle, "
     << "$arrows using 1:2:3:4 with vectors head size screen 0.008,25 filled lw 1.4 lc rgb '" << kArrow
     << "' notitle\n";
}

}  // namespace

void plot_flow_fields(const std::string& path, const std::vector<FlowFieldMap>& maps, double drum_radius) {
  style::require(!maps.empty() && maps.size() <= kFlowFieldMaxPanels,
                 "maps: give 1 to " + std::to_string(kFlowFieldMaxPanels) + " flow fields, got " +
                     std::to_string(maps.size()));
  style::require(std::isfinite(drum_radius) && drum_radius > 0, "drum_radius must be finite and > 0 [m]");
  for (size_t i = 0; i < maps.size(); ++i) check_map(maps[i], "maps[" + std::to_string(i) + "]");
  image_format_for_path(path);

  const int n = static_cast<int>(maps.size());
  const CanvasSize size = kRow.canvas(n);
  render_to_file(
      path,
      [&](std::ostream& gp) {
        style::write_base(gp);
        gp << "set multiplot\n";
        style::write_panel_row(gp, kRow, n, [&](int i) {
          write_panel(gp, maps[static_cast<size_t>(i)], drum_radius,
                      style::panel_label(static_cast<size_t>(i)) + " " + maps[static_cast<size_t>(i)].title);
        });
        style::write_key_strip(
            gp, {0, 1, 1.0 - 40.0 / size.height, 1},
            std::string("keyentry with boxes fs solid 1.0 noborder fc rgb '") + style::kGlassFill +
                "' title 'light (glass) only', keyentry with boxes fs solid 1.0 noborder fc rgb '" + style::kSteelFill +
                "' title 'heavy (steel) only', keyentry with vectors head filled lw 1.4 lc rgb '" + kArrow +
                "' title 'drift over 2 periods'");
        gp << "unset multiplot\n";
      },
      size);
}

}  // namespace drumseg::plots
