// The report's first screen: one row per run at a paper case, its words
// from the run's verdict, and where the run started.
#include <gtest/gtest.h>

#include "report/verdict_panel.h"

namespace {

using namespace drumseg::report;
using drumseg::analysis::Verdict;
using drumseg::theory::Direction;

RunSummary run_at(double nominal_Phi, const std::string& label, Direction measured, Direction theory,
                  Verdict verdict) {
  RunSummary r;
  r.name = "r";
  r.path = "r.h5";
  r.format = drumseg::io::FileFormat::drumseg_hdf5;
  r.filling.nominal_Phi = nominal_Phi;
  r.filling.Phi = nominal_Phi + 0.01;
  r.classification.label = drumseg::analysis::pattern_from(label).value();
  drumseg::analysis::FlowEntry used;
  used.estimate.q_bar.value = measured == Direction::ccw ? -20 : measured == Direction::cw ? 20 : 1;
  used.estimate.q_bar.std_error = 4;
  r.flow = {used};
  r.flow_used = drumseg::analysis::FlowEstimator::transport;
  r.classification.significance = std::abs(used.estimate.q_bar.value) / used.estimate.q_bar.std_error;
  r.measured_direction = measured;
  r.theory.direction = theory;
  r.theory.eq4_over_mg = theory == Direction::ccw ? 0.1 : -0.1;
  r.verdict = verdict;
  return r;
}

TEST(VerdictPanel, RunsAwayFromThePaperCasesHaveNoRow) {
  EXPECT_FALSE(panel_row(run_at(0.60, "mixed", Direction::none, Direction::cw, Verdict::no_convection_measured), 3));
  EXPECT_TRUE(panel_row(run_at(0.73, "mixed", Direction::none, Direction::cw, Verdict::no_convection_measured), 3));
}

TEST(VerdictPanel, CaseBWithTheRollOfThePaperAgrees) {
  const auto p = *panel_row(run_at(0.73, "ccw-two-eye", Direction::ccw, Direction::ccw, Verdict::agree), 3);
  EXPECT_EQ(p.case_text, "B (Φ 0.73)");
  EXPECT_NE(p.paper.find("counterclockwise two-eye"), std::string::npos);
  EXPECT_NE(p.drumseg.find("as the paper"), std::string::npos);
  EXPECT_NE(p.roll.find(": counterclockwise — as the paper"), std::string::npos) << p.roll;
  EXPECT_EQ(p.verdict, "agree");
  EXPECT_EQ(p.mark, Mark::agree);
  EXPECT_NE(p.reason.find("5 se"), std::string::npos);
}

TEST(VerdictPanel, OppositeSensesDisagreeAndSayBoth) {
  const auto p = *panel_row(run_at(0.95, "mixed", Direction::ccw, Direction::cw, Verdict::disagree), 3);
  EXPECT_EQ(p.verdict, "disagree");
  EXPECT_EQ(p.mark, Mark::disagree);
  EXPECT_NE(p.reason.find("turns counterclockwise, Eq. 4 predicts clockwise"), std::string::npos);
  EXPECT_NE(p.drumseg.find("the paper differs"), std::string::npos);
  EXPECT_NE(p.roll.find("counterclockwise — the paper differs"), std::string::npos) << p.roll;  // D rolls cw
}

TEST(VerdictPanel, AWeakRollIsNotSignificantAndTheThresholdIsNamed) {
  const auto p = *panel_row(run_at(0.48, "bne", Direction::none, Direction::cw, Verdict::no_convection_measured), 2.5);
  EXPECT_EQ(p.verdict, "not significant");
  EXPECT_NE(p.reason.find("< 2.5 se"), std::string::npos);
  EXPECT_NE(p.roll.find("not significant — as the paper"), std::string::npos) << p.roll;  // A: no roll
  const auto q = *panel_row(run_at(0.48, "bne", Direction::none, Direction::cw, Verdict::window_too_short), 3);
  EXPECT_EQ(q.verdict, "not significant");
  EXPECT_NE(q.reason.find("too short"), std::string::npos);
}

TEST(VerdictPanel, TheStartNamesTheStateAndItsTime) {
  RunSummary r = run_at(0.87, "dumpling", Direction::none, Direction::cw, Verdict::no_convection_measured);
  EXPECT_EQ(panel_row(r, 3)->start.rfind("poured and settled", 0), 0u);
  r.parameters["state.time"] = "45.9332";
  r.parameters["state.made_by"] = "bash data/run_cases.sh (drumseg abc1234), run C_target_s1";
  r.time.first = 45.9332;
  r.time.last = 50.9332;
  EXPECT_EQ(panel_row(r, 3)->start,
            "continued from the state at t = 45.93 s of the run made by bash data/run_cases.sh (drumseg abc1234), "
            "run C_target_s1; this run: t = 45.93–50.93 s; bed: lattice fill, monodisperse, paper S_t");
  r.parameters["state.run_duration"] = "155";
  EXPECT_NE(panel_row(r, 3)->start.find("run C_target_s1 (that run was still going: it is to reach 155 s)"),
            std::string::npos);
  r.parameters["state.run_duration"] = "45.9332";
  EXPECT_EQ(panel_row(r, 3)->start.find("still going"), std::string::npos);
}

// Which model made the bed: a run without the keys is of the first model
// (lattice, monodisperse, the paper's S_t); the measured order follows.
TEST(VerdictPanel, TheStartNamesTheBedsModelAndOrder) {
  RunSummary r = run_at(0.87, "dumpling", Direction::none, Direction::cw, Verdict::no_convection_measured);
  EXPECT_NE(panel_row(r, 3)->start.find("bed: lattice fill, monodisperse, paper S_t"), std::string::npos);
  r.parameters["fill.method"] = "pour";
  r.parameters["light.diameter_spread"] = "0.05";
  r.parameters["heavy.diameter_spread"] = "0.05";
  r.parameters["contact.tangential"] = "mindlin";
  drumseg::analysis::BedStructure b;
  b.gap_layering_contrast.mean = 0.925;
  b.crystalline_fraction.mean = 0.32;
  b.lateral_segregation_index.mean = 0.0717;
  b.lateral_segregation_index.std_error = 0.0055;
  r.structure = b;
  const std::string start = panel_row(r, 3)->start;
  EXPECT_NE(start.find("bed: pour fill, diameters ±5 %, mindlin S_t; layering across the gap 0.925"), std::string::npos)
      << start;
  EXPECT_NE(start.find("crystalline fraction 0.32, I_x = +0.0717 ± 0.0055"), std::string::npos) << start;
  r.parameters["light.diameter_spread"] = "0";
  r.parameters["heavy.diameter_spread"] = "0.1";
  r.parameters["contact.rolling_friction"] = "0.02";
  r.parameters["contact.plate_restitution"] = "0.6";
  r.parameters["contact.wall_restitution"] = "-1";
  const std::string other = panel_row(r, 3)->start;
  EXPECT_NE(other.find("pour fill, diameters light ±0 %, heavy ±10 %, mindlin S_t, rolling friction 0.02, plate "
                       "restitution 0.6;"),
            std::string::npos)
      << other;
}

TEST(VerdictPanel, SectionOrdersRowsByCaseAndSkipsOtherRuns) {
  std::vector<RunSummary> runs{run_at(0.95, "mixed", Direction::none, Direction::cw, Verdict::no_convection_measured),
                               run_at(0.60, "mixed", Direction::none, Direction::cw, Verdict::no_convection_measured),
                               run_at(0.48, "bne", Direction::none, Direction::cw, Verdict::no_convection_measured)};
  Document doc;
  verdict_panel_section(doc, runs, {}, 3);
  const Block* table = nullptr;
  for (const auto& b : doc.blocks())
    if (b.kind == Block::Kind::table) table = &b;
  ASSERT_NE(table, nullptr);
  ASSERT_EQ(table->rows.size(), 2u);
  EXPECT_EQ(table->rows[0][0].text.rfind("A ", 0), 0u);
  EXPECT_EQ(table->rows[1][0].text.rfind("D ", 0), 0u);
  Document none;
  verdict_panel_section(none, {runs[1]}, {}, 3);
  EXPECT_TRUE(none.blocks().empty());
}

}  // namespace
