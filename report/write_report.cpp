#include "write_report.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <system_error>

#include "analysis/paper_cases.h"
#include "document.h"
#include "drumseg_version.h"
#include "figure_data.h"
#include "figures.h"
#include "io/staged_directory.h"
#include "drive_models_section.h"
#include "ensembles.h"
#include "long_runs.h"
#include "verdict_panel.h"
#include "json_numbers.h"
#include "sections.h"
#include "text.h"
#include "io/atomic_file.h"
#include "schema/json_fields.h"

namespace drumseg::report {

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

struct Inputs {
  std::vector<RunData> data;         // runs with figure data
  std::vector<RunSummary> summaries; // every run
};

Inputs read_runs(const std::vector<std::string>& runs, const ReportOptions& o,
                 const std::function<void(const std::string&)>& note) {
  Inputs in;
  bool animated = false;
  for (const auto& path : runs) {
    if (looks_like_json(path)) {
      std::vector<RunSummary> runs_of_json = read_report_json(path);
      for (auto& d : read_report_figure_data(path, runs_of_json)) in.data.push_back(std::move(d));
      for (auto& s : runs_of_json) in.summaries.push_back(std::move(s));
      note(path + ": " + "runs read from a report.json");
      continue;
    }
    note("analysing " + path);
    const bool anim = o.animation && !animated;
    in.data.push_back(collect_run(path, o, anim));
    animated = animated || anim;
    in.summaries.push_back(in.data.back().summary);
  }
  return in;
}

// The figures in the document; report.json's "figures".
Json figures_section(Document& doc, const std::vector<Figure>& figures) {
  doc.h2("Figures");
  Json fig_json = Json::object();
  std::vector<std::string> not_drawn;
  for (const auto& f : figures) {
    if (f.files.empty()) {
      not_drawn.push_back(f.stem + ": " + f.error);
      fig_json[f.stem] = {{"files", Json::array()}, {"not_drawn", f.error}};
      continue;
    }
    std::string shown = f.files.front(), extra;
    for (size_t k = 1; k < f.files.size(); ++k) extra += (extra.empty() ? "" : ", ") + f.files[k];
    doc.figure(shown, f.caption, extra);
    fig_json[f.stem] = {{"files", f.files}};
    if (!f.error.empty()) {
      not_drawn.push_back(f.stem + " (partly): " + f.error);
      fig_json[f.stem]["error"] = f.error;
    }
  }
  if (!not_drawn.empty()) {
    doc.para("Figures not drawn:");
    doc.list(not_drawn);
  }
  return fig_json;
}

Json report_json(const Inputs& in, const ReportOptions& o, const std::string& generated, Json zero_crossings,
                 Json figures) {
  Json j;
  j["drumseg_report"] = 1;
  j["generated"] = generated;
  j["drumseg_version"] = kVersion;
  j["magnitudes"] = kMagnitudes;
  j["window"] = {{"from", json_number(o.analysis.t_from)}, {"to", json_number(o.analysis.t_to)},
                 {"default", "last half of each file"}};
  Json rj = Json::array();
  for (const auto& s : in.summaries) rj.push_back(s);
  j["runs"] = std::move(rj);
  j["zero_crossings"] = std::move(zero_crossings);
  Json pj = Json::array();
  for (const auto& c : analysis::paper_cases())
    pj.push_back({{"case", c.name()}, {"Phi", c.Phi}, {"N_heavy", c.n_heavy}, {"N_light", c.n_light},
                  {"pattern", to_string(c.pattern)}, {"convection", theory::to_string(c.convection)}, {"Qbar_s-1", c.qbar}});
  j["paper_reference"] = std::move(pj);
  // Each run at a paper case against it, by the one rule (analysis::paper_match).
  Json mj = Json::array();
  for (const auto& s : in.summaries)
    if (const analysis::PaperCase* c = analysis::paper_case_near(s.filling.nominal_Phi)) {
      const analysis::PaperMatch m = analysis::paper_match(*c, s.classification.label, s.measured_direction);
      mj.push_back({{"file", s.path}, {"case", c->name()}, {"pattern", m.pattern}, {"roll", m.roll}});
    }
  j["paper_match"] = std::move(mj);
  j["figures"] = std::move(figures);
  Json fd = Json::array();
  for (const auto& d : in.data) fd.push_back(figure_data_json(d));
  j["figure_data"] = std::move(fd);
  return j;
}

// The figures an earlier report of `out` wrote that this one did not
// (another run count, panel_*.png, long_runs_fig10.png).
void remove_old_figures(const fs::path& out, const std::vector<fs::path>& written) {
  const fs::path dir = out / "figures";
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return;
  const auto ours = [](const std::string& n) {
    if (n.rfind("panel_", 0) == 0 || n == "long_runs_fig10.png") return true;
    for (const auto& stem : figure_stems())
      for (const char* ext : {".png", ".svg", ".gif"})
        if (n == stem + ext) return true;
    return false;
  };
  std::vector<fs::path> old;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const fs::path rel = fs::path("figures") / e.path().filename();
    if (ours(e.path().filename().string()) && std::find(written.begin(), written.end(), rel) == written.end())
      old.push_back(e.path());
  }
  for (const auto& p : old) fs::remove(p, ec);
}

}  // namespace

void write_report(const std::vector<std::string>& runs, const std::string& out_dir, const ReportOptions& o) {
  const auto warn = o.warn ? o.warn : [](const std::string& m) { std::cerr << "warning: " << m << "\n"; };
  const auto note = o.note ? o.note : [](const std::string&) {};
  if (runs.empty()) throw std::invalid_argument("no run given");
  if (out_dir.empty()) throw std::invalid_argument("no output directory given");
  const fs::path out(out_dir);
  if (fs::exists(out) && !fs::is_directory(out)) throw std::invalid_argument(out_dir + " is not a directory");
  for (const auto& r : runs)
    if (!fs::exists(r)) throw std::invalid_argument(r + ": no such file");

  // Analyse everything before writing anything; write everything into a
  // stage, then move it in (io/staged_directory.h).
  const Inputs in = read_runs(runs, o, note);
  io::StagedDirectory staged(out);
  const fs::path stage = staged.path();
  fs::create_directories(stage / "figures");
  const std::vector<Figure> figures = draw_figures(stage, in.data, in.summaries, o, warn);

  // The answer first (the paper's cases), then the figures, the committed
  // long runs, the tables, and every number of every run last.
  Document doc;
  const std::string generated = now_iso();
  const double k = o.thresholds.significance;
  intro_section(doc, in.summaries.size(), o, generated);
  verdict_panel_section(doc, in.summaries, draw_panel_snapshots(stage, in.data, warn), k);
  const std::vector<CaseEnsemble> ensembles = case_ensembles(in.summaries);
  ensembles_section(doc, ensembles);
  Json fig_json = figures_section(doc, figures);
  long_runs_section(doc, stage, o.long_runs_dir, k, warn);
  conventions_section(doc, o);
  summary_section(doc, in.summaries);
  varied_section(doc, in.summaries);
  paper_section(doc, in.summaries);
  Json zero_json;
  zero_crossing_section(doc, in.summaries, zero_json);
  peer_section(doc, in.summaries);
  Json drive_json = drive_models_section(doc, in.summaries);
  wall_drive_section(doc, in.summaries, k);
  time_to_result_section(doc, in.summaries);
  provenance_section(doc, in.summaries);
  runs_section(doc, in.summaries);

  note("writing " + out.string());
  io::write_whole_file(stage / "report.md", doc.markdown());
  io::write_whole_file(stage / "report.html", doc.html(stage, "drumseg report"));
  // Compact: the decimated figure arrays of a 20-run sweep are 4 MB (6.5 MB
  // indented); report.md is the human-readable view.
  Json j = report_json(in, o, generated, std::move(zero_json), std::move(fig_json));
  j["ensembles"] = ensembles_json(ensembles);
  j["drive_model_scores"] = std::move(drive_json);
  io::write_whole_file(stage / "report.json", analysis::json_text(j) + "\n");
  remove_old_figures(out, staged.commit());
}

}  // namespace drumseg::report
