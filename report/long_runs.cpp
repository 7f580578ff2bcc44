#include "long_runs.h"

#include <algorithm>
#include <fstream>
#include <iterator>

#include "analysis/paper_cases.h"
#include "run_summary.h"
#include "text.h"

namespace drumseg::report {

namespace fs = std::filesystem;

namespace {

// The first line of a results folder's verdict.md or README.md when it is a
// "> ..." caveat: the folder's own word that its results were made with an
// older model or measure.
std::string caveat_of(const fs::path& dir) {
  for (const char* name : {"verdict.md", "README.md"}) {
    std::ifstream in(dir / name);
    std::string line;
    if (std::getline(in, line) && line.rfind("> ", 0) == 0) return line.substr(2);
  }
  return "";
}

// dir/report/report.json, else every dir/*/report.json in name order (an
// ensemble's reports, one per case).
std::vector<fs::path> report_files(const fs::path& dir) {
  if (fs::exists(dir / "report" / "report.json")) return {dir / "report" / "report.json"};
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (entry.is_directory() && fs::exists(entry.path() / "report.json")) files.push_back(entry.path() / "report.json");
  std::sort(files.begin(), files.end());
  return files;
}

Row verdict_row(const RunSummary& r) {
  const analysis::FlowEntry* transport = r.flow_entry(analysis::FlowEstimator::transport);
  const analysis::PaperCase* c = analysis::paper_case_near(r.filling.nominal_Phi);
  std::string q = "—", verdict = "—";
  Mark mark = Mark::none;
  if (transport) {  // judged when read back (RunRecord::judge_flow)
    q = signed_num(transport->estimate.q_bar.value, 1) + " ± " + sig(transport->estimate.q_bar.std_error, 2);
    verdict = to_string(transport->verdict);
    mark = mark_of(transport->verdict);
  }
  return {Cell(r.name), Cell(std::to_string(r.heavy + r.light)), Cell(num(r.filling.Phi, 3)), Cell(sig(r.drum.mu)),
          Cell(c ? c->name() + ": " + to_string(c->pattern) : "—"), Cell(to_string(r.classification.label)), Cell(q),
          Cell(analysis::direction_text(r.theory.direction)), Cell(verdict, mark)};
}

}  // namespace

void long_runs_section(Document& doc, const fs::path& out_dir, const std::string& dir, double significance,
                       const std::function<void(const std::string&)>& warn) {
  if (dir.empty() || !fs::is_directory(dir)) return;
  const std::vector<fs::path> files = report_files(dir);
  if (files.empty()) return;
  // Results that say they were made with an older model or measure are not
  // shown as if they were today's.
  if (const std::string caveat = caveat_of(dir); !caveat.empty()) {
    warn("long runs not shown: " + dir + " says its results are not today's: " + caveat.substr(0, 160));
    return;
  }
  std::vector<RunSummary> runs;
  try {
    for (const auto& f : files) {
      auto part = read_report_json(f.string());
      runs.insert(runs.end(), std::make_move_iterator(part.begin()), std::make_move_iterator(part.end()));
    }
  } catch (const std::exception& e) {
    warn("long runs not shown: " + std::string(e.what()));
    return;
  }
  doc.h2("Long runs committed with drumseg (not made by this report)");
  doc.para("From " + dir + " (" + std::to_string(files.size()) + " report.json, " + std::to_string(runs.size()) +
           " runs), made once (" + (fs::path(dir) / "README.md").string() + " says how and in how many "
           "core-hours) and kept so that nobody has to rerun them. The transport Q̄ is the roll; its verdict "
           "against Eq. 4 uses the same rule as the runs above (|Q̄| ≥ " + sig(significance, 2) + " se).");
  const fs::path fig = fs::path(dir) / "report" / "figures" / "fig10_qbar_vs_phi.png";
  if (fs::exists(fig)) {
    std::error_code ec;
    fs::copy_file(fig, out_dir / "figures" / "long_runs_fig10.png", fs::copy_options::overwrite_existing, ec);
    if (ec) warn("long runs' Fig. 10 not copied: " + ec.message());
    else
      doc.figure("figures/long_runs_fig10.png",
                 "Committed long runs, Fig. 10: Q̄ vs measured Φ. Look at where Q̄ changes sign against the "
                 "dashed Φ* of Eq. 4.",
                 "");
  }
  std::vector<Row> rows;
  for (const auto& r : runs) rows.push_back(verdict_row(r));
  doc.table({"run", "N", "Φ measured", "μ", "paper", "label (then)", "Q̄ transport ± se [s⁻¹]", "Eq. 4",
             "transport vs Eq. 4"},
            rows);
}

}  // namespace drumseg::report
