// What the report's tables say about one run (report.json "runs"), and
// report.json read back: `drumseg report old/report.json new.h5` and
// `drumseg plot fig10 report.json` rebuild from it without the trajectories.
//
// RunSummary is the analysis's RunRecord (analysis/run_record.h: the
// fields summary.json has too, under the same names, serialised in
// schema/json_fields.h) and what only the report has: the case name, the
// file's parameters, drumseg version and date, the paper case. Reading a
// field that is missing or of the wrong type throws analysis::FieldError
// naming it (e.g. "time_s.first: missing"); an older report.json's names
// are read there too.
#pragma once

#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "analysis/analyze.h"
#include "analysis/run_record.h"
#include "analysis/classify.h"
#include "analysis/flow_rate.h"
#include "schema/json_fields.h"
#include "io/open_trajectory.h"
#include "analysis/theory_comparison.h"
#include "analysis/wall_drive_measure.h"
#include "analysis/wall_forces.h"

namespace drumseg::report {

using analysis::Filling;

// Everything the report's tables say about one run (report.json "runs").
struct RunSummary : analysis::RunRecord {
  std::string name;
  std::map<std::string, std::string> parameters;  // /parameters (drumseg files)
  std::string drumseg_version, file_date;
  std::string paper_case;  // "A".."D" or empty
};

// The RunRecord's fields, then case, parameters, drumseg_version, file_date, paper_case.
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
