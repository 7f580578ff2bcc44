// The report's drive models: per model (analysis/drive_model_scores.h) how
// often its sense is that of a significant roll over the report's runs, the
// best alternative to Eq. 4 named, and each run's value of it with its
// verdict (the summary table's theory columns).
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "analysis/drive_model_scores.h"
#include "document.h"
#include "run_summary.h"

namespace drumseg::report {

std::vector<analysis::DriveModelScore> drive_model_scores(const std::vector<RunSummary>& runs);

// "slip-weighted −0.25 (cw)", or "slip-weighted n/a" where the run has none.
std::string model_drive_text(const RunSummary& r, analysis::DriveModel m);

// The model's verdict on r's roll, marked; "n/a (not recorded)" where r has
// no value of it (a file older than the wall slip).
Cell model_verdict_cell(const RunSummary& r, analysis::DriveModel m);

// The table of scores and the sentence naming the best; report.json's
// "drive_model_scores" {best_alternative, models [{model, key, judged, matches}]}.
nlohmann::ordered_json drive_models_section(Document& doc, const std::vector<RunSummary>& runs);

}  // namespace drumseg::report
