// What the report's tables say about one run (report.json "runs"), and
// report.json read back: `drumseg report old/report.json new.h5` and
// `drumseg plot fig10 report.json` rebuild from it without the trajectories.
//
// RunSummary is made of the structs the analysis already has (classification,
// indices, mass centres, theory prediction) and a few of its own; each has its
// to_json / from_json below (report.json's names, written in run_summary.cpp
// only). NaN numbers are written as null, an infinite standard error as "inf";
// enums as their words (one to_string / from_string each). Reading a field
// that is missing or of the wrong type throws analysis::FieldError naming it
// (e.g. "time_s.first: missing"); fields an older drumseg did not write are
// optional and say so where they are read.
#pragma once

#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "analysis/analyze.h"
#include "analysis/classify.h"
#include "analysis/flow_rate.h"
#include "analysis/json_fields.h"
#include "analysis/open_trajectory.h"
#include "analysis/theory_comparison.h"
#include "analysis/wall_drive_measure.h"
#include "analysis/wall_forces.h"

namespace drumseg::report {

// An estimate of Q̄ in report.json: today's four estimators
// (analysis/flow_rate.h), or the two mixed-frame ones of an older drumseg
// (its "frames" and "in-situ": drum boxes with lab v_z), whose "stroboscopic"
// is today's transport.
enum class EstimateKind { transport, eulerian_lab, eulerian_drum, period_mean_eulerian, frames_mixed, in_situ_mixed };
// "transport", "eulerian-lab", "eulerian-drum", "period-mean-eulerian", "frames (mixed)", "in-situ (mixed)".
const char* to_string(EstimateKind k);
// The inverse of to_string, and the older names; throws std::invalid_argument
// naming the text and the allowed ones.
EstimateKind estimate_kind_from(const std::string& text);
EstimateKind estimate_kind_of(analysis::FlowEstimator e);

// Nominal and measured filling (measured NaN: no wall grains), "filling"
// as in summary.json (analysis/bed_measures.h).
using analysis::Filling;

// The drum's parameters the theory needs, and the densities.
struct DrumParameters {
  double mu = 0, gamma = 0, frequency = 0, g = 9.8;
  double rho_heavy = 0, rho_light = 0;  // [kg/m^3]
  std::string density_source;
};

// One estimate of Q̄ ("estimates" entries).
struct Estimate {
  EstimateKind kind = EstimateKind::transport;
  double qbar = 0, se = 0, plus = 0, minus = 0;
  long samples = 0;
  std::string source;  // frames or in-situ (empty: older file)
  double minus_transport = std::numeric_limits<double>::quiet_NaN();  // Eulerian ones
  double minus_transport_se = std::numeric_limits<double>::quiet_NaN();
  double block_time = 0, effective_samples = 0;  // [s], independent samples (NaN: unknown)
  analysis::SignificanceClaim claim = analysis::SignificanceClaim::not_significant;  // significance.h
  // This estimate alone against Eq. 4: its direction when significant
  // (analysis::measured_direction) and verdict_of that direction, the
  // theory's and its claim (analysis/theory_comparison.h); set by
  // RunSummary::judge_estimates.
  theory::Direction direction = theory::Direction::none;
  analysis::Verdict verdict = analysis::Verdict::no_convection_measured;
};

// The estimate the classifier used (the top-level "Qbar..." fields, named as
// in summary.json: Qbar_estimator, Qbar_source; its claim is
// classification.claim).
struct UsedFlow {
  EstimateKind kind = EstimateKind::transport;
  std::string source;  // frames or in-situ (empty: older file)
  double qbar = 0, se = 0, plus = 0, minus = 0;
  double block_time = 0, effective_samples = 0;
};

// "wall_drive": the summed friction of the wall-force map (analysis/wall_forces.h).
struct WallDriveProfile {
  std::string source;
  double periods = 0;
  analysis::WallDrive drive;
};

// "wall_drive_per_grain": the measured drive per wall grain
// (analysis/wall_drive_measure.h) beside Eq. 4's terms at the measured phi.
struct GrainDrive {
  std::string source;
  analysis::DriveVerdict verdict = analysis::DriveVerdict::undecided;
  long blocks = 0;
  double mean_contacts = 0;
  double friction = 0, friction_se = 0, gravity = 0, gravity_se = 0, total = 0, total_se = 0;
  double friction_rise = 0, friction_descent = 0, gravity_rise = 0, gravity_descent = 0;
  double eq4_lift = 0, eq4_push = 0, eq4_gravity = 0;  // theory::DriveTerms at the measured phi
};

// Everything the report's tables say about one run (report.json "runs").
struct RunSummary {
  std::string path, name;
  analysis::FileFormat format = analysis::FileFormat::drumseg_hdf5;
  long heavy = 0, light = 0, frames = 0, window_frames = 0;
  analysis::TimeWindow time;  // "time_s", as summary.json
  Filling filling;
  DrumParameters drum;
  analysis::TheoryPrediction theory;  // at the measured filling
  UsedFlow used;
  std::vector<Estimate> estimates;
  bool legacy_in_situ = false;  // a format-1 in-situ flow rate was ignored
  analysis::Classification classification;
  theory::Direction measured_direction = theory::Direction::none;
  analysis::Verdict verdict = analysis::Verdict::no_convection_measured;  // analysis/theory_comparison.h
  analysis::SegregationIndices indices;
  analysis::MassCentres centres{};
  std::optional<WallDriveProfile> drive;
  std::optional<GrainDrive> grain_drive;
  std::map<std::string, std::string> parameters;  // /parameters (drumseg files)
  std::string drumseg_version, file_date;
  std::string paper_case;  // "A".."D" or empty

  // Sets direction and verdict of each estimate from its claim and
  // theory.direction.
  void judge_estimates();
};

void to_json(nlohmann::ordered_json& j, const Estimate& e);
void from_json(const nlohmann::json& j, Estimate& e);
void to_json(nlohmann::ordered_json& j, const WallDriveProfile& w);
void from_json(const nlohmann::json& j, WallDriveProfile& w);
void to_json(nlohmann::ordered_json& j, const GrainDrive& g);
void from_json(const nlohmann::json& j, GrainDrive& g);
void to_json(nlohmann::ordered_json& j, const RunSummary& s);
void from_json(const nlohmann::json& j, RunSummary& s);

// The same as from_json, errors as std::invalid_argument "not a drumseg
// report run entry: <field>: <problem>".
RunSummary run_summary_from_json(const nlohmann::json& j);

// The runs of a report.json; throws std::invalid_argument naming the file
// and the field when it is not one.
std::vector<RunSummary> read_report_json(const std::string& path);
// True when `path` holds JSON (its first non-blank byte is '{').
bool looks_like_json(const std::string& path);

}  // namespace drumseg::report
