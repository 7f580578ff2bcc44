// The theory-vs-simulation report (`drumseg report`): every run (a drumseg
// HDF5 trajectory or a LAMMPS / LIGGGHTS dump) goes through one streaming
// analysis::analyze pass (window default: the last half of the file) that
// also collects what the figures need; then out_dir gets
//   report.md     tables and text, figures linked from figures/
//   report.html   the same, self-contained (figures as base64 data URIs)
//   report.json   every number of the tables (read back by read_report_json,
//                 so `drumseg report old/report.json new.h5` and `drumseg plot
//                 fig10 report.json` rebuild from it without the trajectories)
//   figures/      PNG + SVG of each figure the data allows: fig3b (last
//                 frame of each run), fig5 (mass centres, grain tracks), fig6
//                 (wall-force maps, runs with a map), fig8b (Eq. 4 at the
//                 runs' mu and Gamma), fig9 (Q_z,j of the bottom, middle and
//                 top subregions), fig10 (Q̄ vs measured Phi per mu, with
//                 the theory's zero crossings), animation.gif (first run).
//
// Per run: nominal and measured Phi, mu, Gamma, Eq. 4 F̄τ/(m g) at the
// measured phi and its direction (theory/wall_drive.h), the drive/buoyancy
// ratio (theory/buoyancy.h, mean grain mass), Q̄ ± se of the estimate the
// classifier used, Q̄⁺, Q̄⁻, label and reason, and the verdict
// (analysis/theory_comparison.h, which owns the rule).
// Every Q̄ error comes with its blocking scan (analysis/blocking.h): block
// length in seconds and effective independent samples.
// Magnitudes are reported as measured, not tuned (DESIGN.md "Magnitudes");
// the paper's reference values (pattern, Q̄) stand next to a run whose
// nominal Phi is within 0.005 of a paper case.
//
// Libraries throw; std::invalid_argument for bad input (an existing non-empty
// out_dir without force, unreadable runs), std::runtime_error otherwise. A
// figure that gnuplot fails to draw is named in the report and in `warn`,
// and the rest is still written.
#pragma once

#include <functional>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "analysis/analyze.h"
#include "analysis/dump_reader.h"
#include "analysis/theory_comparison.h"
#include "plots/fig10.h"
#include "plots/fig3b.h"
#include "plots/fig5.h"
#include "plots/fig6.h"
#include "plots/fig9.h"

namespace drumseg::app {

struct ReportOptions {
  analysis::DumpOptions dump;            // LAMMPS dumps only
  analysis::AnalysisOptions analysis;    // window, bins, mu override
  analysis::ClassifierThresholds thresholds;
  bool force = false;                    // write into an existing non-empty out_dir
  bool animation = true;                 // animation.gif of the first run
  int animation_frames = 48;             // at most this many frames, evenly spaced
  double animation_delay = 0.1;          // [s] per frame
  int tracks = 4;                        // grain tracks per run in Fig. 5 (half heavy)
  std::function<void(const std::string&)> warn;  // warnings (null: stderr)
  std::function<void(const std::string&)> note;  // progress (null: silent)
};

// Everything the report's tables say about one run (report.json "runs").
struct RunSummary {
  std::string path, format, name;
  long heavy = 0, light = 0, frames = 0, window_frames = 0;
  double t_first = 0, t_last = 0, t_from = 0, t_to = 0;
  std::string window_source;   // "steady state", "second half" or "given"
  double nominal_Phi = 0;
  std::string nominal_Phi_source;
  double Phi = 0, phi = 0, fill_height = 0;  // measured (NaN: no wall grains)
  double mu = 0, gamma = 0, frequency = 0, g = 9.8;
  double rho_heavy = 0, rho_light = 0;
  std::string density_source;
  double eq4_over_mg = 0;            // at the measured phi
  std::optional<theory::Direction> theory_direction;  // empty: no measured filling
  double drive_buoyancy_ratio = 0;
  double qbar = 0, qbar_se = 0, qbar_plus = 0, qbar_minus = 0;
  std::string qbar_source;           // the estimator the label used (--flow)
  // The used estimate's claim (analysis/significance.h) and error scan.
  std::string qbar_claim;
  double qbar_block_time = 0, qbar_effective_samples = 0;
  struct Estimate {
    std::string name;                // transport, eulerian-lab, eulerian-drum
    double qbar, se, plus, minus;
    long samples;
    std::string source;              // frames or in-situ
    double minus_transport = std::numeric_limits<double>::quiet_NaN();     // Eulerian ones
    double minus_transport_se = std::numeric_limits<double>::quiet_NaN();
    double block_time = 0, effective_samples = 0;  // [s], independent samples (NaN: unknown)
    std::string claim;                             // analysis/significance.h
  };
  // A report.json of an older drumseg names its estimates frames,
  // stroboscopic (= transport) and in-situ (drum boxes with lab v_z: mixed);
  // they are read back as "frames (mixed)", "transport", "in-situ (mixed)".
  std::vector<Estimate> estimates;
  bool legacy_in_situ = false;       // a format-1 in-situ flow rate was ignored
  std::string label, reason;
  bool convection = false;
  double significance = 0, column_speed = 0;
  theory::Direction measured_direction = theory::Direction::none;
  analysis::Verdict verdict = analysis::Verdict::no_convection_measured;  // analysis/theory_comparison.h
  double vertical = 0, radial = 0, eyes = 0;
  double z_heavy = 0, z_light = 0, x_heavy = 0, x_light = 0;
  // Measured wall drive (analysis/wall_forces.h), when the run has a map.
  bool has_drive = false;
  std::string wall_map_source;
  double wall_periods = 0, drive_right_half_total = 0;
  std::vector<double> drive_theta, drive_total, drive_per_contact;
  std::vector<long> drive_rows;
  // Measured drive per wall grain (analysis/wall_drive_measure.h) in Eq. 4's
  // normalisation, beside Eq. 4's two terms at the measured phi.
  bool has_grain_drive = false;
  std::string grain_drive_source, grain_drive_verdict;
  long grain_drive_blocks = 0;
  double grain_mean_contacts = 0;
  double grain_friction = 0, grain_friction_se = 0, grain_gravity = 0, grain_gravity_se = 0;
  double grain_total = 0, grain_total_se = 0, grain_friction_rise = 0, grain_friction_descent = 0;
  double grain_gravity_rise = 0, grain_gravity_descent = 0;
  double eq4_lift = 0, eq4_push = 0, eq4_gravity = 0;  // theory::DriveTerms at the measured phi
  std::map<std::string, std::string> parameters;  // /parameters (drumseg files)
  std::string drumseg_version, file_date;
  std::string paper_case;  // "A".."D" or empty
};

nlohmann::ordered_json to_json(const RunSummary& s);
RunSummary run_summary_from_json(const nlohmann::json& j);

// The runs of a report.json; throws std::invalid_argument naming the file
// when it is not one.
std::vector<RunSummary> read_report_json(const std::string& path);
// True when `path` holds JSON (its first non-blank byte is '{').
bool looks_like_json(const std::string& path);

// What one analysis pass collects for the figures, beside the summary.
struct RunData {
  RunSummary summary;
  plots::Snapshot last_frame;
  plots::MassCentreSeries centres;
  std::vector<plots::GrainTrack> tracks;
  std::optional<plots::FlowRateSeries> flow;  // needs >= 2 window frames
  int box_bottom = 0, box_middle = 0, box_top = 0;
  std::optional<plots::WallForceMap> wall_map;  // theta, phase bins >= 2
  std::vector<plots::Snapshot> animation;
  double drum_radius = 0.05;
};

// The per-run figure data a report.json keeps (figure_data: decimated mass
// centres and tracks, the last frame, Fig. 9's series, the wall map), one
// RunData per run of `runs` (read_report_json of the same file) that has it;
// empty for an older report.json.
std::vector<RunData> read_report_figure_data(const std::string& path, const std::vector<RunSummary>& runs);

// Analyses one trajectory; animation frames only when `with_animation`.
RunData collect_run(const std::string& path, const ReportOptions& options, bool with_animation);

// Fig. 10's curves (runs grouped by mu, measured Phi, the theory's zero
// crossings at each group's Gamma) of the Q̄ the labels used, or of the
// named estimate (runs without it are left out), and its letters (runs at a
// paper case).
std::vector<plots::QbarCurve> qbar_curves(const std::vector<RunSummary>& runs, const std::string& estimate = "");
std::vector<std::pair<std::string, double>> qbar_letters(const std::vector<RunSummary>& runs);
// Fig. 10's panels: the transport and the paper's Eq. 6 (eulerian-lab) side
// by side; a panel no run has is left out (an older report.json has no
// eulerian-lab), and with neither, the Q̄ the labels used.
std::vector<plots::QbarPanel> qbar_panels(const std::vector<RunSummary>& runs);

// See the top of this file. Runs that are report.json files contribute
// their rows (and Fig. 8b, Fig. 10 points) but no trajectory figures.
void write_report(const std::vector<std::string>& runs, const std::string& out_dir, const ReportOptions& options);

}  // namespace drumseg::app
