// The report's ensembles: runs grouped by paper case and model, their shares
// against the paper's structure and roll, and report.json's form of them.
#include <gtest/gtest.h>

#include <cmath>

#include "report/ensembles.h"

namespace {

using namespace drumseg::report;

RunSummary run(double nominal_Phi, const std::string& structure, const std::string& roll, double q,
               const std::string& fill = "pour") {
  RunSummary r;
  r.path = "r.h5";
  r.filling.nominal_Phi = nominal_Phi;
  r.classification.structure.label = drumseg::analysis::structure_from(structure).value();
  r.classification.roll.direction = roll == "none" ? (q < 0 ? "ccw" : "cw") : roll;
  r.classification.roll.claimed = roll != "none";
  drumseg::analysis::FlowEntry used;
  used.estimate.q_bar.value = q;
  used.estimate.q_bar.std_error = 2;
  r.flow = {used};
  r.flow_used = drumseg::analysis::FlowEstimator::transport;
  r.parameters = {{"fill.method", fill}, {"run.seed", std::to_string(static_cast<int>(q))}};
  return r;
}

TEST(ReportEnsembles, GroupsByCaseAndModelAndCountsAgainstThePaper) {
  // Case D (cw two-eye): three pours, two as the paper; one lattice run
  // apart (its own model, a group of one: no ensemble); one run at no case.
  const std::vector<RunSummary> runs = {run(0.95, "two-eye", "cw", 30), run(0.95, "mixed", "cw", 20),
                                        run(0.95, "two-eye", "cw", 40), run(0.95, "two-eye", "ccw", -5, "lattice"),
                                        run(0.60, "bne", "none", 1)};
  const auto e = case_ensembles(runs);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].paper->name(), "D");
  EXPECT_EQ(e[0].runs.size(), 3u);
  EXPECT_NE(e[0].model.find("fill.method = pour"), std::string::npos) << "D has two models: named";
  EXPECT_EQ(e[0].paper_structure.count, 2);
  EXPECT_EQ(e[0].paper_roll.count, 3);
  EXPECT_EQ(e[0].paper_both.count, 2);
  EXPECT_DOUBLE_EQ(e[0].summary.q_bar.mean, 30.0);
  EXPECT_NEAR(e[0].summary.q_bar.std_error, 10.0 / std::sqrt(3.0), 1e-12);
  EXPECT_DOUBLE_EQ(e[0].summary.q_bar.within_error, 2.0);
  EXPECT_TRUE(std::isnan(e[0].summary.lateral.mean)) << "no bed structure measured";

  const auto j = ensembles_json(e);
  ASSERT_EQ(j.size(), 1u);
  EXPECT_EQ(j[0]["paper"]["structure"], "two-eye");
  EXPECT_EQ(j[0]["paper"]["roll"], "cw");
  EXPECT_EQ(j[0]["roll_sense"]["cw"]["count"], 3);
  EXPECT_EQ(j[0]["roll_sense"]["cw"]["wilson95_high"], 1.0);
  EXPECT_LT(j[0]["roll_sense"]["cw"]["wilson95_low"].get<double>(), 0.5) << "3 of 3 is not certainty";
  EXPECT_EQ(j[0]["structure"]["bne"]["count"], 0);
  EXPECT_EQ(j[0]["files"].size(), 3u);

  Document doc;
  ensembles_section(doc, e);
  ASSERT_FALSE(doc.blocks().empty());
  const std::string md = doc.markdown();
  EXPECT_NE(md.find("cw 3/3 [0.44, 1.00]"), std::string::npos) << md;
  EXPECT_NE(md.find("30 ± 5.8 (2)"), std::string::npos) << md;
}

TEST(ReportEnsembles, OneRunPerCaseIsNoEnsembleAndThePapersStructuresAreNamed) {
  Document doc;
  ensembles_section(doc, case_ensembles({run(0.73, "two-eye", "ccw", -4)}));
  EXPECT_TRUE(doc.blocks().empty());
  const auto& cases = drumseg::analysis::paper_cases();
  EXPECT_EQ(paper_structure(cases[0]), "bne");
  EXPECT_EQ(paper_structure(cases[1]), "two-eye");
  EXPECT_EQ(paper_structure(cases[2]), "dumpling");
  EXPECT_EQ(paper_structure(cases[3]), "two-eye");
}

}  // namespace
