#include "figures.h"

#include <algorithm>

#include "plots/animation.h"
#include "plots/fig10.h"
#include "plots/fig3b.h"
#include "plots/fig5.h"
#include "plots/fig6.h"
#include "plots/flow_field.h"
#include "plots/fig8b.h"
#include "plots/fig9.h"
#include "qbar_curves.h"
#include "text.h"
#include "theory/paper_parameters.h"

namespace drumseg::report {

namespace fs = std::filesystem;

namespace {

class FigureWriter {
 public:
  FigureWriter(fs::path out_dir, std::function<void(const std::string&)> warn)
      : out_(std::move(out_dir)), warn_(std::move(warn)) {}

  // Draws `stem` as PNG and SVG with fn(path).
  void draw(const std::string& stem, const std::string& caption, const std::function<void(const std::string&)>& fn,
            const std::vector<std::string>& exts = {".png", ".svg"}) {
    Figure f{stem, caption, {}, ""};
    for (const auto& ext : exts) {
      const std::string rel = "figures/" + stem + ext;
      try {
        fn((out_ / rel).string());
        f.files.push_back(rel);
      } catch (const std::exception& e) {
        f.error = e.what();
        warn_("figure " + stem + ext + " not drawn: " + e.what());
        break;
      }
    }
    figures_.push_back(std::move(f));
  }
  void skip(const std::string& stem, const std::string& why) { figures_.push_back({stem, "", {}, why}); }
  std::vector<Figure> take() { return std::move(figures_); }

 private:
  fs::path out_;
  std::function<void(const std::string&)> warn_;
  std::vector<Figure> figures_;
};

const char* kNoTrajectory = "no trajectory among the runs";

void fig3b(FigureWriter& figs, const std::vector<RunData>& data, double R) {
  if (data.empty()) return figs.skip("fig3b_snapshots", kNoTrajectory);
  std::vector<plots::Snapshot> panels;
  for (size_t k = 0; k < std::min(data.size(), plots::kFig3bMaxPanels); ++k) panels.push_back(data[k].last_frame);
  figs.draw("fig3b_snapshots",
            "Fig. 3b: the last frame of each run as the paper's camera sees it, through the front plate: the grains "
            "within one diameter of it (pale: light glass, dark: heavy steel)" +
                (data.size() > plots::kFig3bMaxPanels ? "; the first " + std::to_string(plots::kFig3bMaxPanels) + " runs" : "") +
                ". Look at where the dark grains sit: at the bottom (Brazil-nut), in a central core (dumpling), in "
                "two off-axis eyes (two-eye) or still on top (as poured).",
            [&](const std::string& p) { plots::plot_snapshots(p, panels, R); });
}

void fig5(FigureWriter& figs, const std::vector<RunData>& data, double R) {
  std::vector<plots::MassCentreSeries> series;
  std::vector<std::vector<plots::GrainTrack>> tracks;
  for (const auto& d : data) {
    if (series.size() == plots::kFig5MaxCases) break;
    if (d.centres.t.size() < 2) continue;
    series.push_back(d.centres);
    std::vector<plots::GrainTrack> t;
    for (const auto& g : d.tracks)
      if (!g.x.empty() && t.size() < plots::kFig5MaxTracks) t.push_back(g);
    tracks.push_back(std::move(t));
  }
  if (series.empty())
    return figs.skip("fig5_mass_centres", data.empty() ? kNoTrajectory : "fewer than 2 frames per run");
  figs.draw("fig5_mass_centres",
            "Fig. 5: mass centres z̄ and x̄ of heavy (solid) and light (open) grains vs time, and a few grain "
            "tracks over the analysis window" +
                (data.size() > plots::kFig5MaxCases ? "; the first " + std::to_string(plots::kFig5MaxCases) + " runs" : "") +
                ". Look at whether the heavy and light z̄ still move apart (segregation under way) or run flat (a "
                "developed pattern), and at the sense in which the tracks loop (the roll).",
            [&](const std::string& p) { plots::plot_mass_centres(p, series, tracks, R); });
}

void fig6(FigureWriter& figs, const std::vector<RunData>& data) {
  std::vector<plots::WallForceMap> maps;
  for (const auto& d : data)
    if (d.wall_map && maps.size() < plots::kFig6MaxMaps) maps.push_back(*d.wall_map);
  if (maps.empty())
    return figs.skip("fig6_wall_force_maps",
                     "no run has a wall-force map (dumps carry none; drumseg files need wall samples or in-situ maps)");
  figs.draw("fig6_wall_force_maps",
            "Fig. 6: phase-averaged normal and tangential wall forces vs wall angle θ and time t/T (runs with a "
            "wall-force map). Look at the sign of the tangential force where the grains touch the rim while the "
            "drum rises and falls: its average is the drive that Eq. 4 predicts.",
            [&](const std::string& p) { plots::plot_wall_force_maps(p, maps); });
}

void fig8b(FigureWriter& figs, const std::vector<RunSummary>& summaries) {
  std::vector<double> mus(theory::kPaperFrictions.begin(), theory::kPaperFrictions.end());  // the paper's, then the runs'
  for (const auto& s : summaries)
    if (std::none_of(mus.begin(), mus.end(), [&](double m) { return mu_key(m) == mu_key(s.drum.mu); }) && mus.size() < plots::kFig8bMaxCurves)
      mus.push_back(s.drum.mu);
  std::sort(mus.begin(), mus.end());
  const double gamma = summaries.front().drum.gamma;
  figs.draw("fig8b_theory",
            "Fig. 8b: Eq. 4 mean tangential wall drive F̄τ/(mg) vs filling angle φ at Γ = " + sig(gamma) +
                " for the paper's μ = 0.1, 0.28 and the runs' μ, with its zero crossings. Look at where each "
                "curve crosses zero: a counterclockwise drive on one side, clockwise on the other (the paper's "
                "Fig. 8b).",
            [&](const std::string& p) { plots::plot_fig8b(p, mus, gamma); });
}

void fig9(FigureWriter& figs, const std::vector<RunData>& data) {
  std::vector<plots::FlowRateSeries> series;
  std::string boxes;
  for (const auto& d : data) {
    if (!d.flow || series.size() == plots::kFig9MaxSeries) continue;
    series.push_back(*d.flow);
    boxes += (boxes.empty() ? "" : "; ") + d.summary.name + ": j = " + std::to_string(d.box_bottom) + ", " +
             std::to_string(d.box_middle) + ", " + std::to_string(d.box_top);
  }
  if (series.empty())
    return figs.skip("fig9_flow_rates", data.empty() ? kNoTrajectory : "fewer than 2 frames in a window");
  figs.draw("fig9_flow_rates",
            "Fig. 9: local flow rate Q_z,j (eulerian-lab: boxes fixed in the lab, lab v_z) of the bottom, middle "
            "and top (surface) subregions over the last frames of the window, with its Q̄⁺ (dashed), Q̄⁻ "
            "(dash-dot) and the drum position (" +
                boxes + "). Look at Q̄⁺ and Q̄⁻ of the middle subregion: the sign of their sum is the Eulerian "
                "roll sense, to set beside the transport Q̄.",
            [&](const std::string& p) { plots::plot_flow_rates(p, series); });
}

void flow_field(FigureWriter& figs, const std::vector<RunData>& data, double R) {
  std::vector<plots::FlowFieldMap> maps;
  for (const auto& d : data)
    if (d.flow_field && maps.size() < plots::kFlowFieldMaxPanels) maps.push_back(*d.flow_field);
  if (maps.empty())
    return figs.skip("flow_field", data.empty() ? kNoTrajectory : "no stroboscopic pair of frames in a window");
  figs.draw("flow_field",
            "The flow field: the grains' drift over two periods (stroboscopic pairs, the transport's) on 5 mm cells "
            "of the front view, over the share of heavy grains per cell, with the rolls it holds (each half's "
            "rigid-rotation rate, significant at the classifier's threshold)" +
                (data.size() > plots::kFlowFieldMaxPanels
                     ? "; the first " + std::to_string(plots::kFlowFieldMaxPanels) + " runs"
                     : "") +
                ". Look at the number of rolls and where they turn: the paper's patterns are two mirrored rolls; "
                "a bed segregated sideways turns on one side only.",
            [&](const std::string& p) { plots::plot_flow_fields(p, maps, R); });
}

void fig10(FigureWriter& figs, const std::vector<RunSummary>& summaries) {
  const auto panels = qbar_panels(summaries);
  const auto letters = qbar_letters(summaries);
  if (panels.empty()) return figs.skip("fig10_qbar_vs_phi", "no run has a finite Q̄ and Φ");
  figs.draw("fig10_qbar_vs_phi",
            "Fig. 10: Q̄ ± se vs measured Φ, one curve per μ, the transport (the roll) and the paper's Eq. 6 "
            "(eulerian-lab) side by side, with the theory's zero crossings Φ* (dashed); letters mark runs at "
            "the paper's cases A–D. Look at the sign of Q̄ on either side of the dashed Φ*: the theory says the "
            "roll turns over there.",
            [&](const std::string& p) { plots::plot_qbar_panels(p, panels, letters); });
}

void animation(FigureWriter& figs, const std::vector<RunData>& data, double R, double delay) {
  const auto first = std::find_if(data.begin(), data.end(), [](const RunData& d) { return !d.animation.empty(); });
  if (first == data.end()) return figs.skip("animation", kNoTrajectory);
  figs.draw("animation",
            "Animation of " + first->summary.name + " (" + std::to_string(first->animation.size()) +
                " frames, the grains at the front plate as the paper's camera sees them). Look at the dark (heavy) "
                "grains: whether they drift as a roll or stay put.",
            [&](const std::string& p) { plots::animate_snapshots(p, first->animation, R, delay); }, {".gif"});
}

}  // namespace

const std::vector<std::string>& figure_stems() {
  static const std::vector<std::string> stems = {"fig3b_snapshots", "fig5_mass_centres", "fig6_wall_force_maps",
                                                 "fig8b_theory",    "fig9_flow_rates",   "flow_field",
                                                 "fig10_qbar_vs_phi", "animation"};
  return stems;
}

std::vector<Figure> draw_figures(const fs::path& out_dir, const std::vector<RunData>& data,
                                 const std::vector<RunSummary>& summaries, const ReportOptions& o,
                                 const std::function<void(const std::string&)>& warn) {
  FigureWriter figs(out_dir, warn);
  const double R = data.empty() ? theory::kPaperDrumRadius : data.front().drum_radius;
  fig3b(figs, data, R);
  fig5(figs, data, R);
  fig6(figs, data);
  fig9(figs, data);
  flow_field(figs, data, R);
  fig10(figs, summaries);
  fig8b(figs, summaries);
  if (o.animation) animation(figs, data, R, o.animation_delay);
  return figs.take();
}

}  // namespace drumseg::report
