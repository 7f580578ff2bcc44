// The long runs committed with drumseg (data/results/ensembles: hours of
// simulation, made once and kept as report.json files), shown in a report
// beside the runs it analysed and marked as such: a verdict table of their
// transport Q̄ against Eq. 4 (and their Fig. 10 when the folder has one).
#pragma once

#include <filesystem>
#include <functional>
#include <string>

#include "document.h"

namespace drumseg::report {

// Reads `dir`/report/report.json, else every `dir`/*/report.json, and
// `dir`/report/figures/fig10_qbar_vs_phi.png when there is one (copied to
// out_dir/figures/long_runs_fig10.png). Nothing when `dir` has no
// report.json; nothing but a line in `warn` when its verdict.md or README.md
// opens with a "> " caveat (results made with an older model or measure say
// so there) or a report.json is unreadable.
void long_runs_section(Document& doc, const std::filesystem::path& out_dir, const std::string& dir,
                       double significance, const std::function<void(const std::string&)>& warn);

}  // namespace drumseg::report
