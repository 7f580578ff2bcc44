#include "drive_models_section.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "text.h"

namespace drumseg::report {

std::vector<analysis::DriveModelScore> drive_model_scores(const std::vector<RunSummary>& runs) {
  std::vector<const analysis::RunRecord*> records;
  for (const auto& r : runs) records.push_back(&r);
  return analysis::score_drive_models(records);
}

std::string model_drive_text(const RunSummary& r, analysis::DriveModel m) {
  const double v = analysis::drive_of(r, m);
  if (!std::isfinite(v)) return std::string(to_string(m)) + " n/a";
  return std::string(to_string(m)) + " " + signed_num(v, 3) + " (" +
         analysis::direction_text(analysis::drive_sense(v)) + ")";
}

Cell model_verdict_cell(const RunSummary& r, analysis::DriveModel m) {
  if (!std::isfinite(analysis::drive_of(r, m))) return Cell("n/a (not recorded)");
  const analysis::Verdict v = analysis::model_verdict(r, m);
  return Cell(to_string(v), mark_of(v));
}

nlohmann::ordered_json drive_models_section(Document& doc, const std::vector<RunSummary>& runs) {
  const auto scores = drive_model_scores(runs);
  const analysis::DriveModel best = analysis::best_alternative(scores);
  doc.h2("Which drive model predicts the roll");
  doc.para(
      "Each model's F̄τ/mg at the measured φ (+ ccw) against the sense of each run's significant roll, as Eq. 4's "
      "verdict is made: Eq. 4; Eq. 4b with the measured wall loads in place of mgΓ cos θ, with Eq. 4's phases and "
      "over the whole period (theory/measured_load_drive.h); the slip-weighted drive, friction μF_n where grains "
      "slide at the wall, in the sense they slide (analysis/wall_slip.h; files of format 3 and later). A run counts "
      "for a model when its roll is significant and the model has a value.");
  nlohmann::ordered_json models = nlohmann::ordered_json::array();
  std::vector<Row> rows;
  for (const auto& s : scores) {
    rows.push_back({to_string(s.model), std::to_string(s.judged), std::to_string(s.matches),
                    s.judged > 0 ? std::to_string(s.judged - s.matches) : std::string("—")});
    models.push_back({{"model", to_string(s.model)}, {"key", analysis::key_of(s.model)}, {"judged", s.judged},
                      {"matches", s.matches}});
  }
  doc.table({"drive model", "runs judged (a significant roll, a value)", "sense as the roll", "sense against the roll"},
            rows);
  const analysis::DriveModelScore& eq4 = scores.front();  // kDriveModels starts with Eq. 4
  const analysis::DriveModelScore& alt = scores[static_cast<size_t>(best)];
  auto of = [](const analysis::DriveModelScore& s) {
    return std::to_string(s.matches) + " of " + std::to_string(s.judged);
  };
  // Rates, not counts: an older file has Eq. 4 but no slip.
  const double eq4_rate = eq4.judged ? double(eq4.matches) / eq4.judged : 0;
  const double alt_rate = alt.judged ? double(alt.matches) / alt.judged : 0;
  std::string verdict;
  if (alt.judged == 0 && eq4.judged == 0)
    verdict = "No run here has a significant roll that a model can be judged by. The summary sets the " +
              std::string(to_string(best)) + " drive beside Eq. 4.";
  else if (alt.judged == 0)
    verdict = "Eq. 4 has " + of(eq4) + "; no other model has a value on a run with a significant roll (files "
              "older than the wall slip have no slip-weighted drive), so none can be set against it.";
  else
    verdict = std::string("The summary sets the ") + to_string(best) + " drive (" + of(alt) +
              "), the alternative with the largest share of matches here, beside Eq. 4 (" + of(eq4) + "): " +
              (eq4.judged == 0          ? "Eq. 4 is judged on no run."
               : alt_rate > eq4_rate    ? "it predicts the roll more often than Eq. 4."
               : alt_rate == eq4_rate   ? "it predicts the roll as often as Eq. 4."
                                        : "Eq. 4 predicts the roll more often.");
  doc.para(verdict);
  return {{"best_alternative", analysis::key_of(best)}, {"models", std::move(models)}};
}

}  // namespace drumseg::report
