// The report's first screen: one row per run at one of the paper's cases
// (RunSummary::paper_case), in the order A-D: the paper's pattern in words,
// drumseg's pattern with a snapshot of its last frame, the roll's sense (Q̄
// ± se of the estimate the label used), Eq. 4's direction at the measured Φ,
// and whether theory and simulation agree, with a one-line reason; then
// where each run started (a shipped state, or a pour).
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "document.h"
#include "run_data.h"

namespace drumseg::report {

struct PanelRow {
  std::string case_text;     // "B (Φ 0.73)"
  std::string paper;         // the paper's pattern in words, and its roll
  std::string drumseg;       // the label in words, "as the paper" or not (analysis::paper_match)
  std::string roll;          // "Q̄ = -12.3 ± 4.1 s⁻¹ (transport): counterclockwise — as the paper"
  std::string theory;        // "counterclockwise (F̄τ/(mg) = +0.0123 at Φ 0.745)"
  std::string verdict;       // "agree", "disagree", "not significant", "window too short", "no claim"
  Mark mark = Mark::none;
  std::string reason;        // one line
  std::string start;         // "continued from the state at t = 45.9 s of the run made by ..." or "poured and settled"
};

// Null when `r` is not at a paper case.
std::optional<PanelRow> panel_row(const RunSummary& r, double significance);

// Draws figures/panel_<k>.png (the last frame of each paper-case run with a
// trajectory); returns the image of each run by its path. A snapshot that
// cannot be drawn is named in `warn` and left out.
std::map<std::string, std::string> draw_panel_snapshots(const std::filesystem::path& out_dir,
                                                        const std::vector<RunData>& data,
                                                        const std::function<void(const std::string&)>& warn);

// Nothing when no run is at a paper case.
void verdict_panel_section(Document& doc, const std::vector<RunSummary>& runs,
                           const std::map<std::string, std::string>& snapshots, double significance);

}  // namespace drumseg::report
