#include "verdict_panel.h"

#include <algorithm>
#include <cmath>

#include "analysis/classify.h"
#include "analysis/paper_cases.h"
#include "plots/fig3b.h"
#include "text.h"
#include "io/run_metadata.h"

namespace drumseg::report {

namespace key = io::provenance;

namespace fs = std::filesystem;

namespace {

std::string roll_words(theory::Direction d) {
  return d == theory::Direction::ccw ? "counterclockwise" : d == theory::Direction::cw ? "clockwise" : "no roll";
}

std::string parameter(const RunSummary& r, const std::string& key) {
  const auto it = r.parameters.find(key);
  return it == r.parameters.end() ? std::string() : it->second;
}

std::string start_text(const RunSummary& r) {
  const std::string time = parameter(r, "state.time");
  if (time.empty())
    return r.format == io::FileFormat::drumseg_hdf5 ? "poured and settled, then vibrated from t = 0"
                                                          : "read from a " + std::string(io::to_string(r.format)) + " file";
  std::string made_by = parameter(r, key::kMadeBy);
  if (made_by.empty()) made_by = parameter(r, "state.file");
  const double t = std::stod(time);
  const std::string until = parameter(r, "state.run_duration");
  const std::string going = !until.empty() && std::stod(until) > t + 1e-6
                                ? " (that run was still going: it is to reach " + sig(std::stod(until), 4) + " s)"
                                : "";
  return "continued from the state at t = " + sig(t, 4) + " s of the run made by " + made_by + going +
         "; this run: t = " + sig(r.time.first, 4) + "–" + sig(r.time.last, 4) + " s";
}

// The model of the bed (keys absent: a run of the first model, config.h's
// from_key_values) and, when the analysis measured it, its order and
// sideways segregation: "bed: lattice fill, monodisperse, paper S_t; ...".
std::string bed_text(const RunSummary& r) {
  if (r.format != io::FileFormat::drumseg_hdf5) return "";
  auto number = [&](const std::string& key, double absent) {
    const std::string v = parameter(r, key);
    return v.empty() ? absent : std::stod(v);
  };
  const std::string fill = parameter(r, "fill.method"), tangential = parameter(r, "contact.tangential");
  const double sl = number("light.diameter_spread", 0.0), sh = number("heavy.diameter_spread", 0.0);
  const auto percent = [](double s) { return "±" + sig(100.0 * s, 2) + " %"; };
  const std::string sizes = sl == 0.0 && sh == 0.0 ? std::string("monodisperse")
                            : sl == sh           ? "diameters " + percent(sl)
                                                 : "diameters light " + percent(sl) + ", heavy " + percent(sh);
  std::string t = "bed: " + (fill.empty() ? std::string("lattice") : fill) + " fill, " + sizes + ", " +
                  (tangential.empty() ? std::string("paper") : tangential) + " S_t";
  if (const double mu_r = number("contact.rolling_friction", 0.0); mu_r > 0.0) t += ", rolling friction " + sig(mu_r, 3);
  for (const auto& [key, what] : {std::pair<const char*, const char*>{"contact.wall_restitution", "rim"},
                                  {"contact.plate_restitution", "plate"}})
    if (const double e = number(key, -1.0); e >= 0.0) t += std::string(", ") + what + " restitution " + sig(e, 3);
  if (r.structure) {
    const analysis::BedStructure& b = *r.structure;
    t += "; layering across the gap " + sig(b.gap_layering_contrast.mean, 3) + " (random ≈ 0.7–1.0, six sharp layers > 1.4)"
         ", crystalline fraction " + sig(b.crystalline_fraction.mean, 2) + ", I_x = " +
         signed_num(b.lateral_segregation_index.mean) + " ± " + sig(b.lateral_segregation_index.std_error, 2);
  }
  return t;
}

}  // namespace

std::optional<PanelRow> panel_row(const RunSummary& r, double significance) {
  const analysis::PaperCase* c = analysis::paper_case_near(r.filling.nominal_Phi);
  if (!c) return std::nullopt;
  PanelRow p;
  p.case_text = c->name() + " (Φ " + num(c->Phi, 2) + ")";
  p.paper = std::string(analysis::pattern_words(c->pattern)) + "; roll: " + roll_words(c->convection) + " (Q̄ = " +
            sig(c->qbar, 3) + " s⁻¹)";
  const analysis::PaperMatch match = analysis::paper_match(*c, r.classification.label, r.measured_direction);
  const auto as_paper = [](bool same) { return same ? " — as the paper" : " — the paper differs"; };
  p.drumseg = std::string(analysis::pattern_words(r.classification.label)) + as_paper(match.pattern) + " (measured Φ " +
              num(r.filling.Phi, 3) + ")";
  p.roll = "Q̄ = " + qbar_text(r) + " (" + std::string(analysis::to_string(r.flow_used)) + "): " +
           (r.measured_direction == theory::Direction::none ? std::string("not significant")
                                                            : roll_words(r.measured_direction)) +
           as_paper(match.roll);
  p.theory = r.theory.direction ? roll_words(*r.theory.direction) + " (F̄τ/(mg) = " + signed_num(r.theory.eq4_over_mg) + ")"
                                : std::string("n/a (no measured filling)");
  p.mark = mark_of(r.verdict);
  const std::string se = sig(r.classification.significance, 2) + " se";
  switch (r.verdict) {
    case analysis::Verdict::agree:
      p.verdict = "agree";
      p.reason = "the roll turns " + roll_words(r.measured_direction) + " as Eq. 4 predicts (|Q̄| = " + se + ")";
      break;
    case analysis::Verdict::disagree:
      p.verdict = "disagree";
      p.reason = "the roll turns " + roll_words(r.measured_direction) + ", Eq. 4 predicts " +
                 roll_words(*r.theory.direction) + " (|Q̄| = " + se + ")";
      break;
    case analysis::Verdict::no_convection_measured:
      p.verdict = "not significant";
      p.reason = "|Q̄| = " + se + " < " + sig(significance, 2) + " se: no roll measured in this window" +
                 (r.theory.direction ? "; Eq. 4 predicts " + roll_words(*r.theory.direction) : std::string());
      break;
    case analysis::Verdict::window_too_short:
      p.verdict = "not significant";
      p.reason = "the window is too short: Q̄'s error has not levelled off in the blocking scan";
      break;
    case analysis::Verdict::theory_no_drive:
      p.verdict = "no claim";
      p.reason = "Eq. 4 gives no drive at this Φ";
      break;
    case analysis::Verdict::no_measured_filling:
      p.verdict = "no claim";
      p.reason = "no measured filling: Eq. 4 cannot be evaluated";
      break;
  }
  p.start = start_text(r);
  if (const std::string bed = bed_text(r); !bed.empty()) p.start += "; " + bed;
  return p;
}

std::map<std::string, std::string> draw_panel_snapshots(const fs::path& out_dir, const std::vector<RunData>& data,
                                                        const std::function<void(const std::string&)>& warn) {
  std::map<std::string, std::string> images;
  int k = 0;
  for (const auto& d : data) {
    if (!analysis::paper_case_near(d.summary.filling.nominal_Phi) || d.last_frame.x.empty()) continue;
    const std::string name = "figures/panel_" + std::to_string(k++) + ".png";
    try {
      plots::plot_snapshots((out_dir / name).string(), {d.last_frame}, d.drum_radius);
      images[d.summary.path] = name;
    } catch (const std::exception& e) {
      warn("snapshot of " + d.summary.name + " not drawn: " + e.what());
    }
  }
  return images;
}

void verdict_panel_section(Document& doc, const std::vector<RunSummary>& runs,
                           const std::map<std::string, std::string>& snapshots, double significance) {
  std::vector<std::pair<std::string, const RunSummary*>> at_cases;
  for (const auto& r : runs)
    if (const analysis::PaperCase* c = analysis::paper_case_near(r.filling.nominal_Phi)) at_cases.emplace_back(c->name(), &r);
  if (at_cases.empty()) return;
  std::stable_sort(at_cases.begin(), at_cases.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  doc.h2("The paper's four cases: what drumseg finds");
  doc.para("Roll: Q̄ < 0 is a counterclockwise roll on the right half of the drum, Q̄ > 0 clockwise; a roll is "
           "claimed when |Q̄| ≥ " + sig(significance, 2) + " standard errors (blocking scan). Theory: the sign of "
           "Eq. 4's mean tangential wall drive at the measured Φ.");
  std::vector<Row> rows;
  std::vector<std::string> starts;
  for (const auto& [letter, r] : at_cases) {
    const PanelRow p = *panel_row(*r, significance);
    const auto img = snapshots.find(r->path);
    rows.push_back({Cell(p.case_text + ": " + r->name), Cell(p.paper),
                    img == snapshots.end() ? Cell(p.drumseg) : Cell::with_image(img->second, p.drumseg), Cell(p.roll),
                    Cell(p.theory), Cell(p.verdict + ": " + p.reason, p.mark)});
    starts.push_back(r->name + ": " + p.start);
  }
  doc.table({"case", "the paper", "drumseg (last frame: dark = heavy)", "roll (measured)", "Eq. 4 at measured Φ",
             "theory vs simulation"},
            rows);
  doc.list(starts);
}

}  // namespace drumseg::report
