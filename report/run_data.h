// One run's analysis pass for the report (collect_run): the summary and
// what the figures need (last frame, mass centres and grain tracks, Fig.
// 9's Q_z,j of three subregions, the wall-force map, the flow field,
// animation frames),
// and that figure data in report.json, decimated, both ways.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "analysis/analyze.h"
#include "io/dump_reader.h"
#include "plots/fig3b.h"
#include "plots/fig5.h"
#include "plots/fig6.h"
#include "plots/fig9.h"
#include "plots/flow_field.h"
#include "run_summary.h"
#include "theory/paper_parameters.h"

namespace drumseg::report {

struct ReportOptions {
  io::DumpOptions dump;            // LAMMPS dumps only
  analysis::AnalysisOptions analysis;    // window, bins, mu override
  analysis::ClassifierThresholds thresholds;
  bool animation = true;                 // animation.gif of the first run
  int animation_frames = 48;             // at most this many frames, evenly spaced
  double animation_delay = 0.1;          // [s] per frame
  int tracks = 4;                        // grain tracks per run in Fig. 5 (half heavy)
  std::string long_runs_dir;             // committed long runs to show (long_runs.h); empty: none
  std::function<void(const std::string&)> warn;  // warnings (null: stderr)
  std::function<void(const std::string&)> note;  // progress (null: silent)
};

// What one analysis pass collects for the figures, beside the summary.
struct RunData {
  RunSummary summary;
  plots::Snapshot last_frame;
  plots::MassCentreSeries centres;
  std::vector<plots::GrainTrack> tracks;
  std::optional<plots::FlowRateSeries> flow;  // needs >= 2 window frames
  int box_bottom = 0, box_middle = 0, box_top = 0;
  std::optional<plots::WallForceMap> wall_map;  // theta, phase bins >= 2
  std::optional<plots::FlowFieldMap> flow_field;  // needs >= 1 stroboscopic pair
  std::vector<plots::Snapshot> animation;
  double drum_radius = theory::kPaperDrumRadius;
};

// Analyses one trajectory; animation frames only when `with_animation`.
RunData collect_run(const std::string& path, const ReportOptions& options, bool with_animation);

}  // namespace drumseg::report
