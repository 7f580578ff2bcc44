// report.json both ways: a run summary written and read back is the same
// run (NaN as null, an infinite error as "inf", enums as their words), and
// an older file's estimator names are read as today's.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "report/run_summary.h"

namespace {

using namespace drumseg::report;
using drumseg::analysis::Verdict;
using drumseg::theory::Direction;

RunSummary sample() {
  RunSummary s;
  s.path = "runs/phi073.h5";
  s.format = "drumseg-hdf5";
  s.name = "phi073_mu028";
  s.heavy = s.light = 850;
  s.Phi = 0.731;
  s.phi = 2.04;
  s.fill_height = std::numeric_limits<double>::quiet_NaN();
  s.mu = 0.28;
  s.gamma = 2.4;
  s.eq4_over_mg = -0.1;
  s.theory_direction = Direction::cw;
  s.qbar = -4.2;
  s.qbar_se = 0.5;
  s.qbar_source = "transport";
  s.qbar_claim = "significant";
  s.estimates.push_back({"transport", -4.2, 0.5, 1.0, -5.2, 40, "frames", std::nan(""), std::nan(""), 2.0, 12.0,
                         "significant"});
  s.estimates.push_back({"eulerian-lab", 0.3, std::numeric_limits<double>::infinity(), 1.0, -0.7, 1, "in-situ", 4.5,
                         0.6, 1.0, 1.0, "not significant"});
  s.label = "ccw-two-eye";
  s.convection = true;
  s.measured_direction = Direction::ccw;
  s.verdict = Verdict::disagree;
  s.parameters = {{"case.name", "phi073_mu028"}};
  s.paper_case = "B";
  return s;
}

TEST(ReportRunSummary, WrittenAndReadBackIsTheSameRun) {
  const RunSummary a = sample();
  const RunSummary b = run_summary_from_json(nlohmann::json::parse(to_json(a).dump()));
  EXPECT_EQ(b.path, a.path);
  EXPECT_EQ(b.name, a.name);
  EXPECT_EQ(b.heavy, 850);
  EXPECT_DOUBLE_EQ(b.Phi, a.Phi);
  EXPECT_TRUE(std::isnan(b.fill_height));
  EXPECT_EQ(b.theory_direction, Direction::cw);
  EXPECT_EQ(b.measured_direction, Direction::ccw);
  EXPECT_EQ(b.verdict, Verdict::disagree);
  ASSERT_EQ(b.estimates.size(), 2u);
  EXPECT_EQ(b.estimates[1].name, "eulerian-lab");
  EXPECT_TRUE(std::isinf(b.estimates[1].se));
  EXPECT_TRUE(std::isnan(b.estimates[0].minus_transport));
  EXPECT_DOUBLE_EQ(b.estimates[1].minus_transport, 4.5);
  EXPECT_EQ(b.label, "ccw-two-eye");
  EXPECT_EQ(b.parameters.at("case.name"), "phi073_mu028");
  EXPECT_EQ(b.paper_case, "B");
}

TEST(ReportRunSummary, NoPredictionIsWrittenAsNa) {
  RunSummary a = sample();
  a.theory_direction.reset();
  a.verdict = Verdict::no_measured_filling;
  const auto j = to_json(a);
  EXPECT_EQ(j["theory"]["direction"], "n/a");
  EXPECT_EQ(j["verdict"], "n/a (no measured filling)");
  const RunSummary b = run_summary_from_json(nlohmann::json::parse(j.dump()));
  EXPECT_FALSE(b.theory_direction);
  EXPECT_EQ(b.verdict, Verdict::no_measured_filling);
}

TEST(ReportRunSummary, OlderEstimatorNamesAreReadAsToday) {
  auto j = nlohmann::json::parse(to_json(sample()).dump());
  j["estimates"][0]["name"] = "stroboscopic";
  j["estimates"][1]["name"] = "in-situ";
  const RunSummary b = run_summary_from_json(j);
  EXPECT_EQ(b.estimates[0].name, "transport");
  EXPECT_EQ(b.estimates[1].name, "in-situ (mixed)");
}

TEST(ReportRunSummary, AnEntryWithoutItsPatternIsRefused) {
  auto j = nlohmann::json::parse(to_json(sample()).dump());
  j.erase("pattern");
  EXPECT_THROW(run_summary_from_json(j), std::invalid_argument);
}

}  // namespace

namespace {

// Each estimate judged alone against Eq. 4 (cw here): a significant
// Q̄ < 0 is ccw and disagrees, a significant Q̄ > 0 agrees, an insignificant
// one measures no convection, a too-short window makes no claim; written
// and read back, and recomputed for a file that lacks them.
TEST(ReportRunSummary, EachEstimateIsJudgedAgainstEq4ByTheLibraryRules) {
  RunSummary s = sample();
  s.estimates.push_back({"eulerian-drum", 6.0, 1.0, 7.0, -1.0, 40, "in-situ", 10.2, 1.1, 2.0, 12.0, "significant"});
  s.estimates.push_back({"x", 6.0, 1.0, 7.0, -1.0, 40, "frames", 0, 0, 2.0, 12.0, "window too short"});
  s.judge_estimates();
  const Direction directions[] = {Direction::ccw, Direction::none, Direction::cw, Direction::none};
  const Verdict verdicts[] = {Verdict::disagree, Verdict::no_convection_measured, Verdict::agree,
                              Verdict::window_too_short};
  nlohmann::json j = nlohmann::json::parse(to_json(s).dump());
  const RunSummary back = run_summary_from_json(j);
  for (auto& e : j["estimates"]) {
    e.erase("direction");
    e.erase("verdict");
  }
  const RunSummary old = run_summary_from_json(j);
  for (size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(s.estimates[k].direction, directions[k]) << k;
    EXPECT_EQ(s.estimates[k].verdict, verdicts[k]) << k;
    EXPECT_EQ(back.estimates[k].verdict, verdicts[k]) << k;
    EXPECT_EQ(old.estimates[k].verdict, verdicts[k]) << k;
  }
  EXPECT_EQ(to_json(s)["estimates"][2]["verdict"], "agree");
  EXPECT_EQ(to_json(s)["estimates"][0]["direction"], "ccw");
}

}  // namespace
