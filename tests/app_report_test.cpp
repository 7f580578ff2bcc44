// End-to-end tests of `drumseg report` and `drumseg plot` on synthetic runs
// (analysis_synthetic.h) whose answers are known: a ccw-two-eye drumseg file
// at Phi ~ 0.65 (nominal 0.73: the paper's case B), a cw-two-eye drumseg file
// at Phi ~ 0.9 (nominal 0.95: case D) with wall contacts (for Fig. 6 and the
// measured drive), and a bne LAMMPS dump at Phi ~ 0.45. At mu = 0.28,
// Gamma = 2.4 Eq. 4 is negative (cw) at all three measured Phi, so: cw run
// "agree", ccw run "disagree", bne run "no convection measured"; the
// measured Q̄ changes sign (ccw to cw) between the two drumseg runs, above
// the theory's Phi* = 0.3767. Set DRUMSEG_REPORT_KEEP=1 to keep the files
// (the directory is printed).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>

#include "analysis_synthetic.h"
#include "cli_runner.h"
#include "drumseg_version.h"

namespace {

namespace fs = std::filesystem;
using namespace drumseg::analysis;
using namespace drumseg::io;
using drumseg::testing::Result;
using drumseg::testing::slurp;

using synthetic::write_case;

class ReportCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new drumseg::testing::TempDir();
    synthetic::Spec ccw;
    ccw.pattern = synthetic::Pattern::ccw_two_eye;
    ccw.grains = 300;
    ccw.duration = 8.0;  // a window of 4 s = 8 roll periods
    ccw.Phi = 0.65;
    synthetic::Trajectory a(ccw);
    write_case(a, (*dir_ / "ccw.h5").string(), "ccw073", 0.73, false);

    synthetic::Spec cw = ccw;
    cw.pattern = synthetic::Pattern::cw_two_eye;
    cw.Phi = 0.9;
    cw.grains = 400;
    cw.seed = 11;
    synthetic::Trajectory b(cw);
    write_case(b, (*dir_ / "cw.h5").string(), "cw095", 0.95, true);

    synthetic::Spec bne = ccw;
    bne.pattern = synthetic::Pattern::bne;
    bne.Phi = 0.45;
    bne.grains = 250;
    bne.seed = 5;
    synthetic::Trajectory d(bne);
    synthetic::write_dump(d, (*dir_ / "bne.dump").string());
  }
  static void TearDownTestSuite() {
    if (std::getenv("DRUMSEG_REPORT_KEEP")) {
      std::cerr << "kept " << dir_->path() << "\n";
      const fs::path keep = fs::temp_directory_path() / "drumseg-report-kept";
      fs::remove_all(keep);
      fs::copy(dir_->path(), keep, fs::copy_options::recursive);
      std::cerr << "copied to " << keep << "\n";
    }
    delete dir_;
  }
  // Runs `drumseg <args>` in the test directory (args must be shell-safe).
  static Result run(const std::string& args) {
    const fs::path out = path("stdout"), err = path("stderr");
    const std::string cmd = "cd '" + dir_->path().string() + "' && '" + DRUMSEG_EXE + "' " + args + " >'" +
                            out.string() + "' 2>'" + err.string() + "'";
    const int status = std::system(cmd.c_str());
    Result r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(out);
    r.err = slurp(err);
    return r;
  }
  static fs::path path(const std::string& rel) { return dir_->path() / rel; }
  static drumseg::testing::TempDir* dir_;
};

drumseg::testing::TempDir* ReportCli::dir_ = nullptr;

bool is_png(const fs::path& p) { return slurp(p).rfind("\x89PNG\r\n\x1a\n", 0) == 0; }
bool is_svg(const fs::path& p) { return slurp(p).find("<svg") != std::string::npos; }
bool is_gif(const fs::path& p) { return slurp(p).rfind("GIF8", 0) == 0; }

// The row of the summary table that starts with `name`.
std::string summary_row(const std::string& md, const std::string& name) {
  const size_t at = md.find("| " + name + " |");
  if (at == std::string::npos) return "";
  return md.substr(at, md.find('\n', at) - at);
}

// One report of the three runs, read as a person and a program would: the
// Markdown table, the self-contained HTML, the figure files, report.json.
// (One test: the report takes seconds, and ctest runs each test alone.)
TEST_F(ReportCli, ReportOfThreeRuns) {
  const Result report = run("report cw.h5 ccw.h5 bne.dump --heavy-types 2 --out rep --quiet");
  ASSERT_EQ(report.code, 0) << report.err;
  EXPECT_EQ(report.out, "wrote rep/{report.md, report.html, report.json, figures/}\n");
  // --- report.md ---
  const std::string md = slurp(path("rep/report.md"));
  EXPECT_NE(md.find("| case | N | Φ nominal / target | Φ measured | μ | Γ |"), std::string::npos);
  EXPECT_NE(md.find("## Time to result"), std::string::npos);
  // The two drumseg runs differ in their friction (and the dump has none): tabulated per run.
  const size_t varied = md.find("## What differs between the runs");
  ASSERT_NE(varied, std::string::npos);
  const std::string section = md.substr(varied, md.find("\n## ", varied + 1) - varied);
  EXPECT_NE(section.find("contact.friction"), std::string::npos) << section;
  EXPECT_EQ(section.find("run.wall_seconds"), std::string::npos) << "how a run went is not a varied key: " << section;
  EXPECT_NE(md.find("| case | N | simulated [s] | fill wall [s] | run wall [s] | particle-steps/s | threads |"),
            std::string::npos);
  const std::string cw_row = summary_row(md, "cw095"), ccw_row = summary_row(md, "ccw073"),
                    bne_row = summary_row(md, "bne");
  EXPECT_EQ(cw_row.rfind("| cw095 | 400 |", 0), 0u) << cw_row;  // N next to the name
  EXPECT_NE(cw_row.find("| cw-two-eye |"), std::string::npos) << cw_row;
  EXPECT_NE(cw_row.find("| agree |"), std::string::npos) << cw_row;
  EXPECT_NE(cw_row.find("D: cw-two-eye, Q̄ = 16.672"), std::string::npos) << cw_row;
  EXPECT_NE(cw_row.find("| pattern same; convection same |"), std::string::npos) << cw_row;
  EXPECT_NE(ccw_row.find("| ccw-two-eye |"), std::string::npos) << ccw_row;
  EXPECT_NE(ccw_row.find("| disagree |"), std::string::npos) << ccw_row;
  EXPECT_NE(ccw_row.find("B: ccw-two-eye, Q̄ = -4.4215"), std::string::npos) << ccw_row;
  EXPECT_NE(bne_row.find("| bne |"), std::string::npos) << bne_row;
  EXPECT_NE(bne_row.find("| no convection measured |"), std::string::npos) << bne_row;
  // Words, the magnitudes note, the sections.
  EXPECT_NE(md.find("theory and simulation give opposite directions"), std::string::npos);
  EXPECT_NE(md.find("not tuned to the paper"), std::string::npos);
  EXPECT_NE(md.find("## Zero crossings"), std::string::npos);
  EXPECT_NE(md.find("Q̄ < 0 → Q̄ > 0 between Φ = "), std::string::npos);
  EXPECT_NE(md.find("Φ* = 0.3767 lies outside the bracket"), std::string::npos);
  EXPECT_NE(md.find("## Measured tangential wall drive vs Eq. 4"), std::string::npos);
  EXPECT_NE(md.find("cw095 — wall drive per grain (wall contacts"), std::string::npos) << md;
  EXPECT_NE(md.find("| friction, whole period |"), std::string::npos);
  EXPECT_NE(md.find("## Parameters and provenance"), std::string::npos);
  EXPECT_NE(md.find("| case.nominal_Phi | 0.95 |"), std::string::npos) << md;
  EXPECT_NE(md.find("run: wall seconds 12.5"), std::string::npos);
  EXPECT_NE(md.find("| reader.dt | ITEM: TIME |"), std::string::npos) << md;
  EXPECT_NE(md.find("](figures/fig10_qbar_vs_phi.png)"), std::string::npos);
  // All three estimates with errors; the Eulerian ones minus the transport.
  for (const char* e : {"| estimate: transport | ", "| estimate: eulerian-lab | ", "| estimate: eulerian-drum | "})
    EXPECT_NE(md.find(e), std::string::npos) << e;
  EXPECT_NE(md.find("; − transport = "), std::string::npos);
  EXPECT_NE(md.find("(transport, "), std::string::npos) << "the verdict names the estimator the label used";

  // --- report.html ---
  const std::string html = slurp(path("rep/report.html"));
  EXPECT_NE(html.find("<table>"), std::string::npos);
  EXPECT_NE(html.find("data:image/png;base64,"), std::string::npos);
  EXPECT_NE(html.find("data:image/gif;base64,"), std::string::npos);
  // Every src= is a data URI; no stylesheet or script is fetched.
  int images = 0;
  for (size_t at = html.find("src="); at != std::string::npos; at = html.find("src=", at + 1)) {
    EXPECT_EQ(html.compare(at, 10, "src=\"data:"), 0) << html.substr(at, 60);
    ++images;
  }
  // fig3b, 5, 6, 8b, 9, the flow field, 10, animation, and the first
  // screen's snapshots of the two runs at paper cases (ccw073: B, cw095: D;
  // the dump is at none).
  EXPECT_EQ(images, 8 + 2);
  const size_t panel = md.find("## The paper's four cases: what drumseg finds");
  ASSERT_NE(panel, std::string::npos);
  EXPECT_LT(panel, md.find("## Figures"));
  EXPECT_LT(md.find("| B (Φ 0.73): ccw073 |"), md.find("| D (Φ 0.95): cw095 |"));
  EXPECT_NE(md.find("| D (Φ 0.95): cw095 |"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_NE(html.find("class=\"disagree\""), std::string::npos);

  // --- figures/ ---
  for (const char* stem : {"fig3b_snapshots", "fig5_mass_centres", "fig6_wall_force_maps", "fig8b_theory",
                           "fig9_flow_rates", "flow_field", "fig10_qbar_vs_phi"}) {
    const fs::path png = path(std::string("rep/figures/") + stem + ".png");
    const fs::path svg = path(std::string("rep/figures/") + stem + ".svg");
    EXPECT_TRUE(is_png(png)) << png;
    EXPECT_TRUE(is_svg(svg)) << svg;
  }
  EXPECT_TRUE(is_gif(path("rep/figures/animation.gif")));
  // Fig. 10: the transport and the paper's Eq. 6 side by side.
  const std::string fig10 = slurp(path("rep/figures/fig10_qbar_vs_phi.svg"));
  EXPECT_NE(fig10.find("transport: the grains"), std::string::npos);
  EXPECT_NE(fig10.find("eulerian-lab: fixed boxes, lab v_z"), std::string::npos);
  // Fig. 6 has one row per run with a map: only cw095.
  EXPECT_NE(slurp(path("rep/figures/fig6_wall_force_maps.svg")).find("cw095"), std::string::npos);

  // --- report.json ---
  const auto j = nlohmann::json::parse(slurp(path("rep/report.json")));
  EXPECT_EQ(j["drumseg_report"], 1);
  ASSERT_EQ(j["runs"].size(), 3u);
  const auto& cw = j["runs"][0];
  EXPECT_EQ(cw["case"], "cw095");
  EXPECT_EQ(cw["format"], "drumseg-hdf5");
  EXPECT_EQ(cw["pattern"], "cw-two-eye");
  EXPECT_EQ(cw["verdict"], "agree");
  EXPECT_EQ(cw["theory"]["direction"], "cw");
  EXPECT_EQ(cw["measured_direction"], "cw");
  EXPECT_EQ(cw["paper_case"], "D");
  EXPECT_DOUBLE_EQ(cw["filling"]["Phi_nominal"].get<double>(), 0.95);
  EXPECT_NEAR(cw["filling"]["Phi_measured"].get<double>(), 0.9, 0.06);
  EXPECT_DOUBLE_EQ(cw["mu"].get<double>(), 0.28);
  EXPECT_DOUBLE_EQ(cw["Gamma"].get<double>(), 2.4);
  EXPECT_GT(cw["Qbar"].get<double>(), 0);
  EXPECT_GT(cw["Qbar"].get<double>(), 3 * cw["Qbar_std_error"].get<double>());
  EXPECT_NEAR(cw["Qbar"].get<double>(), cw["Qbar_plus"].get<double>() + cw["Qbar_minus"].get<double>(), 1e-9);
  // Eq. 4 at the measured phi, mu = 0.28, Gamma = 2.4 (branch 4b).
  const double phi = cw["filling"]["phi_rad"].get<double>();
  EXPECT_NEAR(cw["theory"]["eq4_drive_over_mg"].get<double>(), 0.5 * (0.28 * 2.4 * std::sin(phi) - 1), 1e-12);
  // Mean grain mass: ratio = |drive| (rho_h + rho_l)/(rho_h - rho_l).
  EXPECT_NEAR(cw["theory"]["drive_buoyancy_ratio"].get<double>(),
              std::abs(cw["theory"]["eq4_drive_over_mg"].get<double>()) * (7900.0 + 2500) / (7900 - 2500), 1e-9);
  EXPECT_GT(cw["wall_friction"]["right_half_total_over_mg"].get<double>(), 0);
  // Per wall grain: F_tau = 0.2 m g at every right-half contact gives a
  // friction of 0.2 phi in Eq. 4's normalisation; the weight is < 0 there.
  const auto& grain = cw["wall_drive_per_grain"];
  EXPECT_EQ(grain["source"], "wall contacts");
  EXPECT_NEAR(grain["friction_over_mg"].get<double>(), 0.2 * phi, 1e-9);
  EXPECT_NEAR(grain["friction_rise_over_mg"].get<double>() + grain["friction_descent_over_mg"].get<double>(),
              0.2 * phi, 1e-9);
  EXPECT_LT(grain["gravity_over_mg"].get<double>(), 0);
  EXPECT_NEAR(grain["total_over_mg"].get<double>(),
              grain["friction_over_mg"].get<double>() + grain["gravity_over_mg"].get<double>(), 1e-12);
  EXPECT_NEAR(grain["eq4_lift_over_mg"].get<double>() + grain["eq4_push_over_mg"].get<double>() +
                  grain["eq4_gravity_over_mg"].get<double>(),
              cw["theory"]["eq4_drive_over_mg"].get<double>(), 1e-12);
  // A 4 s window of 2-period blocks: enough for the error's blocking scan.
  EXPECT_GE(grain["blocks"].get<long>(), 20);
  EXPECT_LT(3 * grain["total_std_error"].get<double>(), std::abs(grain["total_over_mg"].get<double>()));
  const bool same_sign = (grain["total_over_mg"].get<double>() > 0) == (cw["theory"]["eq4_drive_over_mg"].get<double>() > 0);
  EXPECT_EQ(grain["verdict"], same_sign ? "agree" : "disagree");
  EXPECT_EQ(cw["parameters"]["case.name"], "cw095");
  EXPECT_EQ(cw["drumseg_version"], drumseg::kVersion);
  const auto& ccw = j["runs"][1];
  EXPECT_EQ(ccw["pattern"], "ccw-two-eye");
  EXPECT_EQ(ccw["verdict"], "disagree");
  EXPECT_LT(ccw["Qbar"].get<double>(), 0);
  const auto& bne = j["runs"][2];
  EXPECT_EQ(bne["format"], "lammps-dump");
  EXPECT_EQ(bne["pattern"], "bne");
  EXPECT_EQ(bne["verdict"], "no convection measured");
  EXPECT_EQ(bne["convection"], false);
  EXPECT_FALSE(bne.contains("wall_friction"));
  // One mu group; theory Phi* = 2 atan(0.672)/pi; the measured sign change.
  ASSERT_EQ(j["zero_crossings"].size(), 1u);
  const auto& z = j["zero_crossings"][0];
  EXPECT_NEAR(z["theory_Phi"][0].get<double>(), 2 * std::atan(0.28 * 2.4) / std::numbers::pi, 1e-12);
  ASSERT_EQ(z["measured"].size(), 1u);
  EXPECT_EQ(z["measured"][0]["sense"], "ccw_to_cw");
  EXPECT_GT(z["measured"][0]["interpolated_Phi"].get<double>(), ccw["filling"]["Phi_measured"].get<double>());
  EXPECT_LT(z["measured"][0]["interpolated_Phi"].get<double>(), cw["filling"]["Phi_measured"].get<double>());
  EXPECT_EQ(j["paper_reference"].size(), 4u);
  // The runs at paper cases against them (analysis::paper_match), for the scripts.
  ASSERT_EQ(j["paper_match"].size(), 2u);
  for (const auto& m : j["paper_match"]) {
    const auto& run = m["case"] == "D" ? cw : ccw;
    EXPECT_EQ(m["file"], run["file"]);
    EXPECT_EQ(m["pattern"], true) << m;  // cw-two-eye at D, ccw-two-eye at B: the paper's labels
    EXPECT_EQ(m["roll"], run["measured_direction"] == (m["case"] == "D" ? "cw" : "ccw")) << m;
  }
  EXPECT_EQ(j["figures"]["fig6_wall_force_maps"]["files"].size(), 2u);
}

TEST_F(ReportCli, RefusesToOverwriteAndRebuildsFromJson) {
  const Result first = run("report ccw.h5 cw.h5 --out rep1 --no-animation --quiet");
  ASSERT_EQ(first.code, 0) << first.err;
  EXPECT_FALSE(fs::exists(path("rep1/figures/animation.gif")));
  const Result again = run("report ccw.h5 --out rep1");
  EXPECT_EQ(again.code, 2);
  EXPECT_NE(again.err.find("pass --force"), std::string::npos) << again.err;
  EXPECT_EQ(std::count(again.err.begin(), again.err.end(), '\n'), 1) << again.err;
  // A report of the earlier report.json: same rows and the same figures,
  // the per-run ones (3b, 5, 6, 9) from its figure_data; no animation.
  const Result rebuilt = run("report rep1/report.json --out rebuilt --quiet");
  ASSERT_EQ(rebuilt.code, 0) << rebuilt.err;
  const auto a = nlohmann::json::parse(slurp(path("rep1/report.json")));
  const auto b = nlohmann::json::parse(slurp(path("rebuilt/report.json")));
  EXPECT_EQ(a["runs"], b["runs"]);
  ASSERT_EQ(a["figure_data"].size(), 2u);
  EXPECT_EQ(a["figure_data"], b["figure_data"]);  // decimated once, then carried as is
  EXPECT_LE(a["figure_data"][0]["mass_centres"]["t"].size(), 1000u);
  for (const char* fig : {"fig10_qbar_vs_phi", "fig3b_snapshots", "fig5_mass_centres", "fig6_wall_force_maps",
                          "fig9_flow_rates", "flow_field"})
    EXPECT_TRUE(is_png(path(std::string("rebuilt/figures/") + fig + ".png"))) << fig;
  // Fig. 6 from report.json still names the run whose map it is.
  EXPECT_NE(slurp(path("rebuilt/figures/fig6_wall_force_maps.svg")).find("cw095"), std::string::npos);
  EXPECT_NE(slurp(path("rebuilt/report.md")).find("| cw095 |"), std::string::npos);
  // --force writes into the existing directory; Fig. 10 from report.json plus a dump.
  EXPECT_EQ(run("report rep1/report.json --out rebuilt --force --quiet").code, 0);
  const Result q = run("plot fig10 --out q.svg rep1/report.json bne.dump --heavy-types 2");
  EXPECT_EQ(q.code, 0) << q.err;
  EXPECT_TRUE(is_svg(path("q.svg")));
  // A report.json of an older drumseg lists its estimates as "estimates"
  // [{name, ...}] named frames, stroboscopic and in-situ: read back as the
  // transport, the mixed-frame ones skipped, so Fig. 10 has the transport panel only.
  auto old = nlohmann::json::parse(slurp(path("rep1/report.json")));
  for (auto& r : old["runs"]) {
    nlohmann::json e = nlohmann::json::array({r["flow"]["transport"], r["flow"]["eulerian-lab"]});
    e[0]["name"] = "stroboscopic";
    e[1]["name"] = "in-situ";
    r.erase("flow");
    r["estimates"] = e;
  }
  std::ofstream(path("old.json")) << old.dump();
  const Result o = run("plot fig10 --out old.svg old.json");
  ASSERT_EQ(o.code, 0) << o.err;
  const std::string old_svg = slurp(path("old.svg"));
  EXPECT_NE(old_svg.find("transport: the grains"), std::string::npos);
  EXPECT_EQ(old_svg.find("eulerian-lab:"), std::string::npos);
  ASSERT_EQ(run("report old.json --out oldrep --quiet").code, 0);
  const auto reread = nlohmann::json::parse(slurp(path("oldrep/report.json")));
  EXPECT_TRUE(reread["runs"][0]["flow"].contains("transport"));
  EXPECT_FALSE(reread["runs"][0]["flow"].contains("in-situ (mixed)"));
  EXPECT_FALSE(reread["runs"][0].contains("estimates"));
}

TEST_F(ReportCli, PlotDrawsOneFigure) {
  Result r = run("plot fig8b --out x.svg");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(is_svg(path("x.svg")));
  r = run("plot fig8b --out x.svg");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("exists; pass --force"), std::string::npos) << r.err;
  r = run("plot fig8b --out x.svg --force --mu 0.28 --gamma 3");
  EXPECT_EQ(r.code, 0) << r.err;
  r = run("plot fig3b --out snap.png ccw.h5 cw.h5");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(is_png(path("snap.png")));
  r = run("plot fig10 --out q10.png ccw.h5 cw.h5");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(is_png(path("q10.png")));
  r = run("plot fig6 --out m.svg cw.h5");
  EXPECT_EQ(r.code, 0) << r.err;
  r = run("plot flow-field --out ff.svg ccw.h5 cw.h5");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(slurp(path("ff.svg")).find("two rolls, ccw"), std::string::npos);
  EXPECT_NE(slurp(path("ff.svg")).find("two rolls, cw"), std::string::npos);
  r = run("plot animation --out a.gif bne.dump --heavy-types 2 --frames 5");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(is_gif(path("a.gif")));
}

TEST_F(ReportCli, BadInputExitsTwoWithOneLine) {
  std::ofstream(path("fake.json")) << "{}\n";
  std::ofstream(path("other.json")) << "{\"runs\": 1}\n";
  const std::pair<const char*, const char*> cases[] = {
      {"report nothing.h5 --out r1", "nothing.h5: no such file"},
      {"report ccw.h5", "--out DIR is required"},
      {"report --out r2", "no run given"},
      {"report ccw.h5 --out r3 --blocks 1", "blocks = 1 is out of range"},
      {"report ccw.h5 --out r4 --from 2 --to 1", "to = 1.000000 is before from = 2.000000"},
      {"plot fig99 --out a.png ccw.h5", "unknown figure 'fig99'"},
      {"plot fig8b --out a.txt", "--out"},
      {"plot fig8b --out a.svg --mu 0.1,x", "mu: 'x' is not a number"},
      {"plot fig6 --out m2.svg ccw.h5", "no wall-force map"},
      {"plot fig3b --out s.png fake.json", "needs trajectory files"},
      {"plot fig10 --out q3.svg other.json", "other.json: not a drumseg report.json"},
      {"plot animation --out a.png ccw.h5", "the animation is a GIF"},
      {"plot fig10 --out q2.svg nothing.json", "nothing.json: no such file"},
  };
  for (const auto& [args, message] : cases) {
    const Result r = run(args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << "\n" << r.err;
  }
  EXPECT_FALSE(fs::exists(path("r1")));
  EXPECT_FALSE(fs::exists(path("r4")));
}

}  // namespace
