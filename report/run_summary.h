// What the report's tables say about one run (report.json "runs"), and
// report.json read back: `drumseg report old/report.json new.h5` and
// `drumseg plot fig10 report.json` rebuild from it without the trajectories.
// NaN numbers are written as null, an infinite standard error as "inf".
#pragma once

#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "analysis/theory_comparison.h"

namespace drumseg::report {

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
    // This estimate alone against Eq. 4: its direction when significant
    // (analysis::measured_direction) and verdict_of that direction, the
    // theory's and its claim (analysis/theory_comparison.h).
    theory::Direction direction = theory::Direction::none;
    analysis::Verdict verdict = analysis::Verdict::no_convection_measured;
  };
  // A report.json of an older drumseg names its estimates frames,
  // stroboscopic (= transport) and in-situ (drum boxes with lab v_z: mixed);
  // they are read back as "frames (mixed)", "transport", "in-situ (mixed)".
  std::vector<Estimate> estimates;
  // Sets direction and verdict of each estimate from its claim and
  // theory_direction.
  void judge_estimates();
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

}  // namespace drumseg::report
