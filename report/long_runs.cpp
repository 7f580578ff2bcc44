#include "long_runs.h"

#include <fstream>

#include "analysis/paper_cases.h"
#include "run_summary.h"
#include "text.h"

namespace drumseg::report {

namespace fs = std::filesystem;

namespace {

// The first paragraph of verdict.md when it is a "> ..." caveat.
std::string caveat_of(const fs::path& verdict_md) {
  std::ifstream in(verdict_md);
  std::string line;
  std::getline(in, line);
  return line.rfind("> ", 0) == 0 ? line.substr(2) : std::string();
}

Row verdict_row(const RunSummary& r) {
  const analysis::FlowEntry* transport = r.flow_entry(analysis::FlowEstimator::transport);
  const analysis::PaperCase* c = analysis::paper_case_near(r.filling.nominal_Phi);
  std::string q = "—", verdict = "—";
  Mark mark = Mark::none;
  if (transport) {  // judged when read back (RunRecord::judge_flow)
    q = signed_num(transport->estimate.q_bar, 1) + " ± " + sig(transport->estimate.std_error, 2);
    verdict = to_string(transport->verdict);
    mark = mark_of(transport->verdict);
  }
  return {Cell(r.name), Cell(std::to_string(r.heavy + r.light)), Cell(num(r.filling.Phi, 3)), Cell(sig(r.drum.mu)),
          Cell(c ? c->name() + ": " + c->pattern : "—"), Cell(r.classification.label), Cell(q),
          Cell(analysis::direction_text(r.theory.direction)), Cell(verdict, mark)};
}

}  // namespace

void long_runs_section(Document& doc, const fs::path& out_dir, const std::string& dir, double significance,
                       const std::function<void(const std::string&)>& warn) {
  const fs::path json = fs::path(dir) / "report" / "report.json";
  if (dir.empty() || !fs::exists(json)) return;
  std::vector<RunSummary> runs;
  try {
    runs = read_report_json(json.string());
  } catch (const std::exception& e) {
    warn("long runs not shown: " + std::string(e.what()));
    return;
  }
  doc.h2("Long runs committed with drumseg (not made by this report)");
  doc.para("From " + json.string() + ": " + std::to_string(runs.size()) + " runs of 20-240 s each, made once (" +
           (fs::path(dir) / "README.md").string() + " says how and in how many core-hours) and kept so that "
           "nobody has to rerun them to see the whole Φ range. The transport Q̄ is the roll; its verdict against "
           "Eq. 4 uses the same rule as the runs above (|Q̄| ≥ " + sig(significance, 2) + " se).");
  if (const std::string caveat = caveat_of(fs::path(dir) / "verdict.md"); !caveat.empty()) doc.note(caveat);
  const fs::path fig = fs::path(dir) / "report" / "figures" / "fig10_qbar_vs_phi.png";
  if (fs::exists(fig)) {
    std::error_code ec;
    fs::copy_file(fig, out_dir / "figures" / "long_runs_fig10.png", fs::copy_options::overwrite_existing, ec);
    if (ec) warn("long runs' Fig. 10 not copied: " + ec.message());
    else
      doc.figure("figures/long_runs_fig10.png",
                 "Committed long runs, Fig. 10: Q̄ vs measured Φ for μ = 0.1 and 0.28. Look at where Q̄ changes "
                 "sign against the dashed Φ* of Eq. 4.",
                 "");
  }
  std::vector<Row> rows;
  for (const auto& r : runs) rows.push_back(verdict_row(r));
  doc.table({"run", "N", "Φ measured", "μ", "paper", "label (then)", "Q̄ transport ± se [s⁻¹]", "Eq. 4",
             "transport vs Eq. 4"},
            rows);
}

}  // namespace drumseg::report
