// The per-run figure data report.json keeps ("figure_data": the last
// frame, mass centres and grain tracks decimated to 1000 and 500 points,
// Fig. 9's series, the wall-force map, the flow field; five significant
// digits), so that `drumseg report report.json` redraws Figs. 3b, 5, 6, 9
// and the flow field without the runs.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "run_data.h"

namespace drumseg::report {

nlohmann::ordered_json figure_data_json(const RunData& d);

// One RunData per run of `runs` (read_report_json of the same file) that has
// figure data; empty for an older report.json.
std::vector<RunData> read_report_figure_data(const std::string& path, const std::vector<RunSummary>& runs);

}  // namespace drumseg::report
