// The long runs committed with drumseg (data/results/science: hours of
// simulation, made once and kept as report.json and figures), shown in a
// report beside the runs it analysed and marked as such: their Fig. 10 and a
// verdict table of their transport Q̄ against Eq. 4.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

#include "document.h"

namespace drumseg::report {

// Reads `dir`/report/report.json and `dir`/report/figures/fig10_qbar_vs_phi.png
// (copied to out_dir/figures/long_runs_fig10.png) and the caveat that opens
// `dir`/verdict.md (results made with older measures say so). Nothing when
// `dir` has no report.json; an unreadable one is named in `warn`.
void long_runs_section(Document& doc, const std::filesystem::path& out_dir, const std::string& dir,
                       double significance, const std::function<void(const std::string&)>& warn);

}  // namespace drumseg::report
