// The report's sections, each one function writing into the document:
// intro (title, window), conventions (magnitudes, signs), summary (one row and one
// sentence per run), runs (every number of each run), the paper's reference
// values, the zero crossings (analysis/zero_crossings.h; also as JSON), the
// peer-code cross-check, time to result, the wall drive per grain against
// Eq. 4, and parameters/provenance.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "document.h"
#include "run_data.h"
#include "run_summary.h"

namespace drumseg::report {

// Said in the report and kept in report.json.
extern const char* const kMagnitudes;

// The title, when and from what the report was made, and the analysis window.
void intro_section(Document& doc, size_t runs, const ReportOptions& options, const std::string& generated);
// Magnitudes, signs, what "significant" and "window too short" mean.
void conventions_section(Document& doc, const ReportOptions& options);
void summary_section(Document& doc, const std::vector<RunSummary>& runs);
void runs_section(Document& doc, const std::vector<RunSummary>& runs);
// The keys that differ between the runs (varied_parameters.h), one row per run; nothing when none do.
void varied_section(Document& doc, const std::vector<RunSummary>& runs);
void paper_section(Document& doc, const std::vector<RunSummary>& runs);
// `out`: report.json's "zero_crossings".
void zero_crossing_section(Document& doc, const std::vector<RunSummary>& runs, nlohmann::ordered_json& out);
void peer_section(Document& doc, const std::vector<RunSummary>& runs);
void time_to_result_section(Document& doc, const std::vector<RunSummary>& runs);
// significance: the classifier's threshold, which the drive verdicts used.
void wall_drive_section(Document& doc, const std::vector<RunSummary>& runs, double significance);
void provenance_section(Document& doc, const std::vector<RunSummary>& runs);

}  // namespace drumseg::report
