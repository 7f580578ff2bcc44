#include "run_summary.h"

#include <cctype>
#include <fstream>
#include <stdexcept>

namespace drumseg::report {

using Json = nlohmann::ordered_json;
using analysis::FieldError;
using analysis::json_number;
using analysis::json_se;
using analysis::number;
using analysis::number_or;
using analysis::text;
using analysis::text_or;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

namespace {

constexpr EstimateKind kEstimateKinds[] = {EstimateKind::transport, EstimateKind::eulerian_lab,
                                           EstimateKind::eulerian_drum, EstimateKind::period_mean_eulerian,
                                           EstimateKind::frames_mixed,
                                           EstimateKind::in_situ_mixed};

// An enum field read through its from_string, the error naming the field.
template <class F>
auto word(const nlohmann::json& j, const char* key, F from) {
  const std::string t = text(j, key);
  try {
    return from(t);
  } catch (const std::invalid_argument& e) {
    throw FieldError(key, e.what());
  }
}

analysis::SignificanceClaim claim_word(const std::string& t) {
  if (const auto c = analysis::significance_claim_from(t)) return *c;
  throw std::invalid_argument("\"" + t + "\" is not one of significant, not significant, window too short");
}

// A claim, or for a file from before the blocking scan (no claim) its
// fixed-block error judged by today's rule, window not flagged.
analysis::SignificanceClaim claim_or_judged(const nlohmann::json& j, const char* key, double q, double se) {
  if (j.contains(key)) return word(j, key, claim_word);
  return analysis::significance_claim(q, se, false, analysis::kSignificanceThreshold);
}

theory::Direction measured_word(const std::string& t) {
  const auto d = analysis::direction_from_text(t);
  if (!d) throw std::invalid_argument("\"" + t + "\" is not one of ccw, cw, none");
  return *d;
}

Json theory_json(const analysis::TheoryPrediction& t) {
  return {{"eq4_drive_over_mg", json_number(t.eq4_over_mg)},
          {"direction", analysis::direction_text(t.direction)},
          {"drive_buoyancy_ratio", json_number(t.drive_buoyancy_ratio)}};
}

analysis::TheoryPrediction theory_from(const nlohmann::json& j) {
  analysis::TheoryPrediction t;
  t.eq4_over_mg = number(j, "eq4_drive_over_mg");
  t.direction = word(j, "direction", analysis::direction_from_text);
  t.drive_buoyancy_ratio = number(j, "drive_buoyancy_ratio");
  return t;
}

// The read-back of an object-valued field, errors prefixed with its key.
template <class F>
auto within(const nlohmann::json& j, const char* key, F read) {
  if (!j.contains(key)) throw FieldError(key, "missing");
  try {
    return read(j.at(key));
  } catch (const FieldError& e) {
    throw e.within(key);
  }
}

// The flat top-level fields, in report.json's order, split by topic.
void write_file_and_filling(Json& j, const RunSummary& s) {
  j["file"] = s.path;
  j["format"] = analysis::to_string(s.format);
  j["case"] = s.name;
  j["grains"] = {{"heavy", s.heavy}, {"light", s.light}};
  j["frames"] = {{"read", s.frames}, {"in_window", s.window_frames}};
  j["time_s"] = s.time;
  j["filling"] = s.filling;
  j["mu"] = s.drum.mu;
  j["Gamma"] = s.drum.gamma;
  j["frequency_hz"] = s.drum.frequency;
  j["g_m_s2"] = s.drum.g;
  j["densities_kg_m3"] = {{"heavy", s.drum.rho_heavy}, {"light", s.drum.rho_light}, {"source", s.drum.density_source}};
  j["theory"] = theory_json(s.theory);
}

void write_flow_and_classification(Json& j, const RunSummary& s) {
  j["Qbar"] = json_number(s.used.qbar);
  j["Qbar_std_error"] = json_se(s.used.se);
  j["Qbar_plus"] = json_number(s.used.plus);
  j["Qbar_minus"] = json_number(s.used.minus);
  j["Qbar_estimator"] = to_string(s.used.kind);
  j["Qbar_source"] = s.used.source;
  j["Qbar_claim"] = analysis::to_string(s.classification.claim);
  j["Qbar_block_time_s"] = json_number(s.used.block_time);
  j["Qbar_effective_samples"] = json_number(s.used.effective_samples);
  j["estimates"] = s.estimates;
  j["legacy_in_situ_ignored"] = s.legacy_in_situ;
  j["pattern"] = s.classification.label;
  j["reason"] = s.classification.reason;
  j["convection"] = s.classification.convection;
  j["Qbar_significance"] = json_number(s.classification.significance);
  j["column_speed_m_s"] = json_number(s.classification.column_speed);
  j["measured_direction"] = theory::to_string(s.measured_direction);
  j["verdict"] = analysis::to_string(s.verdict);
  j["indices"] = s.indices;
  j["mass_centres_m"] = s.centres;
}

void read_file_and_filling(const nlohmann::json& j, RunSummary& s) {
  s.path = text(j, "file");
  s.format = word(j, "format", [](const std::string& t) {
    if (const auto f = analysis::file_format_from(t)) return *f;
    throw std::invalid_argument("\"" + t + "\" is not one of drumseg-hdf5, lammps-dump");
  });
  s.name = text(j, "case");
  within(j, "grains", [&](const nlohmann::json& g) {
    s.heavy = analysis::integer(g, "heavy");
    s.light = analysis::integer(g, "light");
  });
  within(j, "frames", [&](const nlohmann::json& f) {
    s.frames = analysis::integer(f, "read");
    s.window_frames = analysis::integer(f, "in_window");
  });
  s.time = analysis::field<analysis::TimeWindow>(j, "time_s");
  if (j.contains("filling")) {
    s.filling = analysis::field<Filling>(j, "filling");
  } else {  // an older report.json: flat fields, no wall-grain count
    s.filling.nominal_Phi = number(j, "Phi_nominal");
    s.filling.nominal_Phi_source = text(j, "Phi_nominal_source");
    s.filling.Phi = number(j, "Phi_measured");
    s.filling.phi = number(j, "phi_measured_rad");
    s.filling.height = number(j, "H_f_m");
    s.filling.wall_grains = 0;
  }
  s.drum.mu = number(j, "mu");
  s.drum.gamma = number(j, "Gamma");
  s.drum.frequency = number(j, "frequency_hz");
  s.drum.g = number(j, "g_m_s2");
  within(j, "densities_kg_m3", [&](const nlohmann::json& d) {
    s.drum.rho_heavy = number(d, "heavy");
    s.drum.rho_light = number(d, "light");
    s.drum.density_source = text(d, "source");
  });
  s.theory = within(j, "theory", theory_from);
}

void read_flow_and_classification(const nlohmann::json& j, RunSummary& s) {
  s.used.qbar = number(j, "Qbar");
  s.used.se = number(j, "Qbar_std_error");
  s.used.plus = number(j, "Qbar_plus");
  s.used.minus = number(j, "Qbar_minus");
  if (j.contains("Qbar_estimator")) {
    s.used.kind = word(j, "Qbar_estimator", estimate_kind_from);
    s.used.source = text(j, "Qbar_source");
  } else {  // an older drumseg: its Qbar_source named the estimator
    s.used.kind = word(j, "Qbar_source", estimate_kind_from);
  }
  s.used.block_time = number_or(j, "Qbar_block_time_s", kNaN);  // older files: no blocking scan
  s.used.effective_samples = number_or(j, "Qbar_effective_samples", kNaN);
  s.estimates = analysis::elements<Estimate>(j, "estimates");
  if (!j.contains("Qbar_estimator"))  // an older file: the used estimate's source from its entry
    for (const Estimate& e : s.estimates)
      if (e.kind == s.used.kind) s.used.source = e.source;
  s.judge_estimates();  // by today's rules, whatever the file says
  s.legacy_in_situ = analysis::boolean_or(j, "legacy_in_situ_ignored", false);
  auto& c = s.classification;
  c.claim = claim_or_judged(j, "Qbar_claim", s.used.qbar, s.used.se);
  c.label = text(j, "pattern");
  c.reason = text(j, "reason");
  c.convection = analysis::boolean(j, "convection");
  c.significance = number(j, "Qbar_significance");
  c.column_speed = number(j, "column_speed_m_s");
  s.measured_direction = word(j, "measured_direction", measured_word);
  s.verdict = word(j, "verdict", analysis::verdict_from_string);
  s.indices = analysis::field<analysis::SegregationIndices>(j, "indices");
  s.centres = analysis::field<analysis::MassCentres>(j, "mass_centres_m");
}

}  // namespace

const char* to_string(EstimateKind k) {
  switch (k) {
    case EstimateKind::transport: return "transport";
    case EstimateKind::eulerian_lab: return "eulerian-lab";
    case EstimateKind::eulerian_drum: return "eulerian-drum";
    case EstimateKind::period_mean_eulerian: return "period-mean-eulerian";
    case EstimateKind::frames_mixed: return "frames (mixed)";
    case EstimateKind::in_situ_mixed: return "in-situ (mixed)";
  }
  return "";
}

EstimateKind estimate_kind_from(const std::string& text) {
  for (const EstimateKind k : kEstimateKinds)
    if (text == to_string(k)) return k;
  // An older drumseg's names of the same estimates.
  if (text == "stroboscopic") return EstimateKind::transport;
  if (text == "frames") return EstimateKind::frames_mixed;
  if (text == "in-situ") return EstimateKind::in_situ_mixed;
  throw std::invalid_argument("\"" + text + "\" is not one of transport, eulerian-lab, eulerian-drum, period-mean-eulerian, "
                              "frames (mixed), in-situ (mixed) (or an older stroboscopic, frames, in-situ)");
}

EstimateKind estimate_kind_of(analysis::FlowEstimator e) {
  switch (e) {
    case analysis::FlowEstimator::transport: return EstimateKind::transport;
    case analysis::FlowEstimator::eulerian_lab: return EstimateKind::eulerian_lab;
    case analysis::FlowEstimator::eulerian_drum: return EstimateKind::eulerian_drum;
    case analysis::FlowEstimator::period_mean_eulerian: return EstimateKind::period_mean_eulerian;
  }
  return EstimateKind::transport;
}

void RunSummary::judge_estimates() {
  for (Estimate& e : estimates) {
    e.direction = analysis::measured_direction(e.qbar, e.claim == analysis::SignificanceClaim::significant);
    e.verdict = analysis::verdict_of(theory.direction, e.direction, e.claim);
  }
}

void to_json(Json& j, const Estimate& e) {
  j = {{"name", to_string(e.kind)},
       {"Qbar", json_number(e.qbar)},
       {"std_error", json_se(e.se)},
       {"Qbar_plus", json_number(e.plus)},
       {"Qbar_minus", json_number(e.minus)},
       {"samples", e.samples},
       {"source", e.source},
       {"minus_transport", json_number(e.minus_transport)},
       {"minus_transport_std_error", json_se(e.minus_transport_se)},
       {"block_time_s", json_number(e.block_time)},
       {"effective_samples", json_number(e.effective_samples)},
       {"claim", analysis::to_string(e.claim)},
       {"direction", theory::to_string(e.direction)},
       {"verdict", analysis::to_string(e.verdict)}};
}

// direction and verdict are not read: judge_estimates sets them by today's
// rules. Fields an older drumseg did not write: source, minus_transport
// (and its error), block_time_s, effective_samples, claim.
void from_json(const nlohmann::json& j, Estimate& e) {
  e = Estimate{};
  e.kind = word(j, "name", estimate_kind_from);
  e.qbar = number(j, "Qbar");
  e.se = number(j, "std_error");
  e.plus = number(j, "Qbar_plus");
  e.minus = number(j, "Qbar_minus");
  e.samples = analysis::integer(j, "samples");
  e.source = text_or(j, "source", "");
  e.minus_transport = number_or(j, "minus_transport", kNaN);
  e.minus_transport_se = number_or(j, "minus_transport_std_error", kNaN);
  e.block_time = number_or(j, "block_time_s", kNaN);
  e.effective_samples = number_or(j, "effective_samples", kNaN);
  e.claim = claim_or_judged(j, "claim", e.qbar, e.se);
}

void to_json(Json& j, const WallDriveProfile& w) {
  j = {{"source", w.source},
       {"periods", w.periods},
       {"right_half_total_over_mg", json_number(w.drive.right_half_total_over_mg)},
       {"theta_rad", w.drive.theta},
       {"total_over_mg", analysis::json_numbers(w.drive.total_over_mg)},
       {"per_contact_over_mg", analysis::json_numbers(w.drive.per_contact_over_mg)},
       {"rows", w.drive.rows}};
}

void from_json(const nlohmann::json& j, WallDriveProfile& w) {
  w.source = text(j, "source");
  w.periods = number(j, "periods");
  w.drive.right_half_total_over_mg = number(j, "right_half_total_over_mg");
  w.drive.theta = analysis::numbers(j, "theta_rad");
  w.drive.total_over_mg = analysis::numbers(j, "total_over_mg");
  w.drive.per_contact_over_mg = analysis::numbers(j, "per_contact_over_mg");
  w.drive.rows = analysis::field<std::vector<long>>(j, "rows");
  const size_t n = w.drive.theta.size();
  if (w.drive.total_over_mg.size() != n || w.drive.per_contact_over_mg.size() != n || w.drive.rows.size() != n)
    throw FieldError("theta_rad", "total_over_mg, per_contact_over_mg and rows must have its length");
}

void to_json(Json& j, const GrainDrive& g) {
  j = {{"source", g.source},
       {"blocks", g.blocks},
       {"mean_contacts", json_number(g.mean_contacts)},
       {"friction_over_mg", json_number(g.friction)},
       {"friction_std_error", json_se(g.friction_se)},
       {"gravity_over_mg", json_number(g.gravity)},
       {"gravity_std_error", json_se(g.gravity_se)},
       {"total_over_mg", json_number(g.total)},
       {"total_std_error", json_se(g.total_se)},
       {"friction_rise_over_mg", json_number(g.friction_rise)},
       {"friction_descent_over_mg", json_number(g.friction_descent)},
       {"gravity_rise_over_mg", json_number(g.gravity_rise)},
       {"gravity_descent_over_mg", json_number(g.gravity_descent)},
       {"eq4_lift_over_mg", json_number(g.eq4_lift)},
       {"eq4_push_over_mg", json_number(g.eq4_push)},
       {"eq4_gravity_over_mg", json_number(g.eq4_gravity)},
       {"verdict", analysis::to_string(g.verdict)}};
}

void from_json(const nlohmann::json& j, GrainDrive& g) {
  g.source = text(j, "source");
  g.verdict = word(j, "verdict", [](const std::string& t) {
    if (const auto v = analysis::drive_verdict_from(t)) return *v;
    throw std::invalid_argument("\"" + t + "\" is not one of agree, disagree, undecided, window too short");
  });
  g.blocks = analysis::integer(j, "blocks");
  g.mean_contacts = number(j, "mean_contacts");
  g.friction = number(j, "friction_over_mg");
  g.friction_se = number(j, "friction_std_error");
  g.gravity = number(j, "gravity_over_mg");
  g.gravity_se = number(j, "gravity_std_error");
  g.total = number(j, "total_over_mg");
  g.total_se = number(j, "total_std_error");
  g.friction_rise = number(j, "friction_rise_over_mg");
  g.friction_descent = number(j, "friction_descent_over_mg");
  g.gravity_rise = number(j, "gravity_rise_over_mg");
  g.gravity_descent = number(j, "gravity_descent_over_mg");
  g.eq4_lift = number(j, "eq4_lift_over_mg");
  g.eq4_push = number(j, "eq4_push_over_mg");
  g.eq4_gravity = number(j, "eq4_gravity_over_mg");
}

void to_json(Json& j, const RunSummary& s) {
  j = Json::object();
  write_file_and_filling(j, s);
  write_flow_and_classification(j, s);
  if (s.drive) j["wall_drive"] = *s.drive;
  if (s.grain_drive) j["wall_drive_per_grain"] = *s.grain_drive;
  j["parameters"] = s.parameters;
  j["drumseg_version"] = s.drumseg_version;
  j["file_date"] = s.file_date;
  j["paper_case"] = s.paper_case;
}

void from_json(const nlohmann::json& j, RunSummary& s) {
  if (!j.is_object()) throw FieldError("run", std::string("expected an object, got ") + j.type_name());
  s = RunSummary{};
  read_file_and_filling(j, s);
  read_flow_and_classification(j, s);
  if (j.contains("wall_drive")) s.drive = analysis::field<WallDriveProfile>(j, "wall_drive");
  if (j.contains("wall_drive_per_grain")) s.grain_drive = analysis::field<GrainDrive>(j, "wall_drive_per_grain");
  s.parameters = analysis::field<std::map<std::string, std::string>>(j, "parameters");
  s.drumseg_version = text(j, "drumseg_version");
  s.file_date = text(j, "file_date");
  s.paper_case = text(j, "paper_case");
}

RunSummary run_summary_from_json(const nlohmann::json& j) {
  try {
    return j.get<RunSummary>();
  } catch (const FieldError& e) {
    throw std::invalid_argument(std::string("not a drumseg report run entry: ") + e.what());
  }
}

bool looks_like_json(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char c = 0;
  while (in.get(c))
    if (!std::isspace(static_cast<unsigned char>(c))) return c == '{';
  return false;
}

std::vector<RunSummary> read_report_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": no such file");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(path + ": not valid JSON (" + e.what() + ")");
  }
  if (!j.is_object() || !j.contains("drumseg_report") || !j.contains("runs") || !j["runs"].is_array())
    throw std::invalid_argument(path + ": not a drumseg report.json (no \"drumseg_report\" and \"runs\")");
  try {
    return analysis::elements<RunSummary>(j, "runs");
  } catch (const FieldError& e) {
    throw std::invalid_argument(path + ": not a drumseg report.json: " + e.what());
  }
}

}  // namespace drumseg::report
