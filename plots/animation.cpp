#include "plots/animation.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "plots/render.h"
#include "plots/style.h"
#include "plots/terminal.h"

namespace drumseg::plots {
namespace {

// Pixels: a square plot area with room for the axes, the title and the key.
constexpr int kPlotSide = 480;
constexpr int kLeftAxis = 78;
constexpr int kRightPad = 30;
constexpr int kBottomPad = 62;
constexpr int kTopPad = 92;

bool has_gif_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".gif";
}

}  // namespace

void animate_snapshots(const std::string& gif_path, const std::vector<Snapshot>& frames, double drum_radius,
                       double delay_s) {
  using style::require;
  require(has_gif_extension(gif_path), "animation file '" + gif_path + "': the extension must be .gif");
  require(!frames.empty(), "frames: no snapshots to animate");
  require(std::isfinite(drum_radius) && drum_radius > 0, "drum_radius must be finite and > 0 [m]");
  require(std::isfinite(delay_s) && delay_s >= 0.01 && delay_s <= 600,
          "delay_s = " + style::plain(delay_s) + ": allowed 0.01 .. 600 s per frame");
  for (size_t i = 0; i < frames.size(); ++i) check_snapshot(frames[i], "frames[" + std::to_string(i) + "]");

  const auto terminals = available_terminals();
  if (std::find(terminals.begin(), terminals.end(), "gif") == terminals.end())
    throw std::runtime_error(
        "the installed gnuplot has no gif terminal (it needs libgd, e.g. Debian's gnuplot-nox); "
        "cannot write '" +
        gif_path + "'");

  const int width = kLeftAxis + kPlotSide + kRightPad, height = kBottomPad + kPlotSide + kTopPad;
  const auto centiseconds = static_cast<long>(std::lround(delay_s * 100));
  const Terminal gif{"gif", "animate delay " + std::to_string(centiseconds) + " loop 0 size " + std::to_string(width) +
                                "," + std::to_string(height) + " enhanced font 'DejaVuSans,12' linewidth 1.2"};
  render_with_terminal(gif_path, gif, [&](std::ostream& gp) {
    // One multiplot page per frame: the front view, then the key above it.
    for (const Snapshot& frame : frames) {
      gp << "set multiplot\n";
      style::write_base(gp);
      style::write_margins(
          gp, {static_cast<double>(kLeftAxis) / width, static_cast<double>(kLeftAxis + kPlotSide) / width,
               static_cast<double>(kBottomPad) / height, static_cast<double>(kBottomPad + kPlotSide) / height});
      write_snapshot_plot(gp, frame, drum_radius, frame.title);
      write_snapshot_key(gp, 1.0 - 40.0 / height);
      gp << "unset multiplot\n";
    }
  });
}

}  // namespace drumseg::plots
