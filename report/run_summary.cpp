#include "run_summary.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "json_numbers.h"
#include "text.h"

namespace drumseg::report {

using Json = nlohmann::ordered_json;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void RunSummary::judge_estimates() {
  for (Estimate& e : estimates) {
    const auto claim = analysis::significance_claim_from(e.claim);
    e.direction = analysis::measured_direction(e.qbar, claim == analysis::SignificanceClaim::significant);
    e.verdict = analysis::verdict_of(theory_direction, e.direction, claim);
  }
}

Json to_json(const RunSummary& s) {
  Json j;
  j["file"] = s.path;
  j["format"] = s.format;
  j["case"] = s.name;
  j["grains"] = {{"heavy", s.heavy}, {"light", s.light}};
  j["frames"] = {{"read", s.frames}, {"in_window", s.window_frames}};
  j["time_s"] = {{"first", s.t_first}, {"last", s.t_last}, {"from", s.t_from}, {"to", s.t_to},
                 {"window_source", s.window_source}};
  j["Phi_nominal"] = json_number(s.nominal_Phi);
  j["Phi_nominal_source"] = s.nominal_Phi_source;
  j["Phi_measured"] = json_number(s.Phi);
  j["phi_measured_rad"] = json_number(s.phi);
  j["H_f_m"] = json_number(s.fill_height);
  j["mu"] = s.mu;
  j["Gamma"] = s.gamma;
  j["frequency_hz"] = s.frequency;
  j["g_m_s2"] = s.g;
  j["densities_kg_m3"] = {{"heavy", s.rho_heavy}, {"light", s.rho_light}, {"source", s.density_source}};
  j["theory"] = {{"eq4_drive_over_mg", json_number(s.eq4_over_mg)},
                 {"direction", analysis::direction_text(s.theory_direction)},
                 {"drive_buoyancy_ratio", json_number(s.drive_buoyancy_ratio)}};
  j["Qbar"] = json_number(s.qbar);
  j["Qbar_std_error"] = json_se(s.qbar_se);
  j["Qbar_plus"] = json_number(s.qbar_plus);
  j["Qbar_minus"] = json_number(s.qbar_minus);
  j["Qbar_source"] = s.qbar_source;
  j["Qbar_claim"] = s.qbar_claim;
  j["Qbar_block_time_s"] = json_number(s.qbar_block_time);
  j["Qbar_effective_samples"] = json_number(s.qbar_effective_samples);
  Json est = Json::array();
  for (const auto& e : s.estimates)
    est.push_back({{"name", e.name},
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
                   {"claim", e.claim},
                   {"direction", theory::to_string(e.direction)},
                   {"verdict", analysis::to_string(e.verdict)}});
  j["estimates"] = std::move(est);
  j["legacy_in_situ_ignored"] = s.legacy_in_situ;
  j["pattern"] = s.label;
  j["reason"] = s.reason;
  j["convection"] = s.convection;
  j["Qbar_significance"] = json_number(s.significance);
  j["column_speed_m_s"] = json_number(s.column_speed);
  j["measured_direction"] = theory::to_string(s.measured_direction);
  j["verdict"] = analysis::to_string(s.verdict);
  j["indices"] = {{"vertical", s.vertical}, {"radial", s.radial}, {"eyes", s.eyes}};
  j["mass_centres_m"] = {{"z_heavy", json_number(s.z_heavy)},
                         {"z_light", json_number(s.z_light)},
                         {"x_heavy", json_number(s.x_heavy)},
                         {"x_light", json_number(s.x_light)}};
  if (s.has_drive) {
    Json d;
    d["source"] = s.wall_map_source;
    d["periods"] = s.wall_periods;
    d["right_half_total_over_mg"] = json_number(s.drive_right_half_total);
    Json th = Json::array(), tot = Json::array(), per = Json::array(), rows = Json::array();
    for (size_t k = 0; k < s.drive_theta.size(); ++k) {
      th.push_back(s.drive_theta[k]);
      tot.push_back(json_number(s.drive_total[k]));
      per.push_back(json_number(s.drive_per_contact[k]));
      rows.push_back(s.drive_rows[k]);
    }
    d["theta_rad"] = std::move(th);
    d["total_over_mg"] = std::move(tot);
    d["per_contact_over_mg"] = std::move(per);
    d["rows"] = std::move(rows);
    j["wall_drive"] = std::move(d);
  }
  if (s.has_grain_drive) {
    j["wall_drive_per_grain"] = {{"source", s.grain_drive_source},
                                 {"blocks", s.grain_drive_blocks},
                                 {"mean_contacts", json_number(s.grain_mean_contacts)},
                                 {"friction_over_mg", json_number(s.grain_friction)},
                                 {"friction_std_error", json_se(s.grain_friction_se)},
                                 {"gravity_over_mg", json_number(s.grain_gravity)},
                                 {"gravity_std_error", json_se(s.grain_gravity_se)},
                                 {"total_over_mg", json_number(s.grain_total)},
                                 {"total_std_error", json_se(s.grain_total_se)},
                                 {"friction_rise_over_mg", json_number(s.grain_friction_rise)},
                                 {"friction_descent_over_mg", json_number(s.grain_friction_descent)},
                                 {"gravity_rise_over_mg", json_number(s.grain_gravity_rise)},
                                 {"gravity_descent_over_mg", json_number(s.grain_gravity_descent)},
                                 {"eq4_lift_over_mg", json_number(s.eq4_lift)},
                                 {"eq4_push_over_mg", json_number(s.eq4_push)},
                                 {"eq4_gravity_over_mg", json_number(s.eq4_gravity)},
                                 {"verdict", s.grain_drive_verdict}};
  }
  j["parameters"] = s.parameters;
  j["drumseg_version"] = s.drumseg_version;
  j["file_date"] = s.file_date;
  j["paper_case"] = s.paper_case;
  return j;
}

RunSummary run_summary_from_json(const nlohmann::json& j) {
  RunSummary s;
  try {
    s.path = j.at("file").get<std::string>();
    s.format = j.value("format", "");
    s.name = j.value("case", stem_of(s.path));
    s.heavy = j.at("grains").value("heavy", 0L);
    s.light = j.at("grains").value("light", 0L);
    s.frames = j.at("frames").value("read", 0L);
    s.window_frames = j.at("frames").value("in_window", 0L);
    const auto& t = j.at("time_s");
    s.t_first = number_of(t, "first");
    s.t_last = number_of(t, "last");
    s.t_from = number_of(t, "from");
    s.t_to = number_of(t, "to");
    s.window_source = t.value("window_source", "");
    s.nominal_Phi = number_of(j, "Phi_nominal");
    s.nominal_Phi_source = j.value("Phi_nominal_source", "");
    s.Phi = number_of(j, "Phi_measured");
    s.phi = number_of(j, "phi_measured_rad");
    s.fill_height = number_of(j, "H_f_m");
    s.mu = number_of(j, "mu");
    s.gamma = number_of(j, "Gamma");
    s.frequency = number_of(j, "frequency_hz");
    s.g = number_of(j, "g_m_s2");
    const auto& d = j.at("densities_kg_m3");
    s.rho_heavy = number_of(d, "heavy");
    s.rho_light = number_of(d, "light");
    s.density_source = d.value("source", "");
    const auto& th = j.at("theory");
    s.eq4_over_mg = number_of(th, "eq4_drive_over_mg");
    s.theory_direction = analysis::direction_from_text(th.value("direction", "n/a"));
    s.drive_buoyancy_ratio = number_of(th, "drive_buoyancy_ratio");
    s.qbar = number_of(j, "Qbar");
    s.qbar_se = number_of(j, "Qbar_std_error");
    s.qbar_plus = number_of(j, "Qbar_plus");
    s.qbar_minus = number_of(j, "Qbar_minus");
    s.qbar_source = j.value("Qbar_source", "");
    // report.json files from before the blocking scan have no claim: their
    // fixed-block errors are judged by the same rule, window not flagged.
    auto claim_of = [](const nlohmann::json& o, double q, double se) {
      return o.contains("claim") ? o["claim"].get<std::string>()
             : o.contains("Qbar_claim")
                 ? o["Qbar_claim"].get<std::string>()
                 : std::string(to_string(analysis::significance_claim(q, se, false, analysis::kSignificanceThreshold)));
    };
    s.qbar_claim = claim_of(j, s.qbar, s.qbar_se);
    s.qbar_block_time = number_of(j, "Qbar_block_time_s");
    s.qbar_effective_samples = number_of(j, "Qbar_effective_samples");
    for (const auto& e : j.at("estimates")) {
      RunSummary::Estimate x{};
      x.name = e.value("name", "");
      if (x.name == "stroboscopic") x.name = "transport";  // older drumseg: the same estimator
      else if (x.name == "in-situ" || x.name == "frames") x.name += " (mixed)";
      x.qbar = number_of(e, "Qbar");
      x.se = number_of(e, "std_error");
      x.plus = number_of(e, "Qbar_plus");
      x.minus = number_of(e, "Qbar_minus");
      x.samples = e.value("samples", 0L);
      x.source = e.value("source", "");
      x.minus_transport = e.contains("minus_transport") ? number_of(e, "minus_transport") : kNaN;
      x.minus_transport_se = e.contains("minus_transport_std_error") ? number_of(e, "minus_transport_std_error") : kNaN;
      x.block_time = number_of(e, "block_time_s");
      x.effective_samples = number_of(e, "effective_samples");
      x.claim = claim_of(e, x.qbar, x.se);
      s.estimates.push_back(std::move(x));
    }
    s.judge_estimates();  // by today's rules, whatever the file says
    s.legacy_in_situ = j.value("legacy_in_situ_ignored", false);
    s.label = j.at("pattern").get<std::string>();
    s.reason = j.value("reason", "");
    s.convection = j.at("convection").get<bool>();
    s.significance = number_of(j, "Qbar_significance");
    s.column_speed = number_of(j, "column_speed_m_s");
    s.measured_direction = analysis::direction_from_text(j.value("measured_direction", "none"))
                               .value_or(theory::Direction::none);
    s.verdict = analysis::verdict_from_string(j.at("verdict").get<std::string>());
    const auto& ix = j.at("indices");
    s.vertical = number_of(ix, "vertical");
    s.radial = number_of(ix, "radial");
    s.eyes = number_of(ix, "eyes");
    const auto& mc = j.at("mass_centres_m");
    s.z_heavy = number_of(mc, "z_heavy");
    s.z_light = number_of(mc, "z_light");
    s.x_heavy = number_of(mc, "x_heavy");
    s.x_light = number_of(mc, "x_light");
    if (j.contains("wall_drive")) {
      const auto& w = j["wall_drive"];
      s.has_drive = true;
      s.wall_map_source = w.value("source", "");
      s.wall_periods = number_of(w, "periods");
      s.drive_right_half_total = number_of(w, "right_half_total_over_mg");
      for (size_t k = 0; k < w.at("theta_rad").size(); ++k) {
        s.drive_theta.push_back(w["theta_rad"][k].get<double>());
        s.drive_total.push_back(w["total_over_mg"][k].is_null() ? kNaN : w["total_over_mg"][k].get<double>());
        s.drive_per_contact.push_back(w["per_contact_over_mg"][k].is_null() ? kNaN
                                                                            : w["per_contact_over_mg"][k].get<double>());
        s.drive_rows.push_back(w["rows"][k].get<long>());
      }
    }
    if (j.contains("wall_drive_per_grain")) {
      const auto& w = j["wall_drive_per_grain"];
      s.has_grain_drive = true;
      s.grain_drive_source = w.value("source", "");
      s.grain_drive_verdict = w.value("verdict", "");
      s.grain_drive_blocks = w.value("blocks", 0L);
      s.grain_mean_contacts = number_of(w, "mean_contacts");
      s.grain_friction = number_of(w, "friction_over_mg");
      s.grain_friction_se = number_of(w, "friction_std_error");
      s.grain_gravity = number_of(w, "gravity_over_mg");
      s.grain_gravity_se = number_of(w, "gravity_std_error");
      s.grain_total = number_of(w, "total_over_mg");
      s.grain_total_se = number_of(w, "total_std_error");
      s.grain_friction_rise = number_of(w, "friction_rise_over_mg");
      s.grain_friction_descent = number_of(w, "friction_descent_over_mg");
      s.grain_gravity_rise = number_of(w, "gravity_rise_over_mg");
      s.grain_gravity_descent = number_of(w, "gravity_descent_over_mg");
      s.eq4_lift = number_of(w, "eq4_lift_over_mg");
      s.eq4_push = number_of(w, "eq4_push_over_mg");
      s.eq4_gravity = number_of(w, "eq4_gravity_over_mg");
    }
    if (j.contains("parameters"))
      for (const auto& [k, v] : j["parameters"].items()) s.parameters[k] = v.get<std::string>();
    s.drumseg_version = j.value("drumseg_version", "");
    s.file_date = j.value("file_date", "");
    s.paper_case = j.value("paper_case", "");
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("not a drumseg report run entry: ") + e.what());
  }
  return s;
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
  std::vector<RunSummary> runs;
  for (const auto& r : j["runs"]) {
    try {
      runs.push_back(run_summary_from_json(r));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(path + ": " + e.what());
    }
  }
  return runs;
}

}  // namespace drumseg::report
