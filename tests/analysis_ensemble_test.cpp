// Ensemble statistics: the Wilson interval against the published examples of
// Newcombe (1998, Stat. Med. 17, 857, Table I, method 3), the between-run
// error against a hand-worked case, and the tallies of an ensemble.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "analysis/ensemble.h"

namespace {

using namespace drumseg::analysis;

TEST(WilsonInterval, MatchesNewcombesExamples) {
  struct Case {
    long k, n;
    double low, high;
  };
  for (const Case c : {Case{81, 263, 0.2553, 0.3662}, Case{15, 148, 0.0624, 0.1605}, Case{0, 20, 0.0, 0.1611},
                       Case{1, 29, 0.0061, 0.1718}}) {
    const Proportion p = wilson_interval(c.k, c.n);
    EXPECT_NEAR(p.low, c.low, 5e-5) << c.k << "/" << c.n;
    EXPECT_NEAR(p.high, c.high, 5e-5) << c.k << "/" << c.n;
    EXPECT_DOUBLE_EQ(p.p, static_cast<double>(c.k) / c.n);
  }
}

TEST(WilsonInterval, EdgesAndBadCounts) {
  // All or none of five: the interval still has width (the normal one has none).
  const Proportion all = wilson_interval(5, 5), none = wilson_interval(0, 5);
  EXPECT_EQ(all.high, 1.0);
  EXPECT_NEAR(all.low, 1.0 - none.high, 1e-12) << "symmetric in k <-> n - k";
  EXPECT_GT(none.high, 0.4);
  EXPECT_LT(none.high, 0.45);
  // One of two says almost nothing.
  const Proportion half = wilson_interval(1, 2);
  EXPECT_LT(half.low, 0.1);
  EXPECT_GT(half.high, 0.9);
  const Proportion nothing = wilson_interval(0, 0);
  EXPECT_EQ(nothing.low, 0.0);
  EXPECT_EQ(nothing.high, 1.0);
  EXPECT_THROW(wilson_interval(3, 2), std::invalid_argument);
  EXPECT_THROW(wilson_interval(-1, 2), std::invalid_argument);
}

TEST(BetweenRuns, MeanStandardErrorAndWithinErrors) {
  // 1, 2, 3, 6: mean 3, sd sqrt(14/3), se sqrt(14/3)/2.
  const BetweenRuns b = between_runs({1, 2, 3, 6}, {1, 1, 1, 3});
  EXPECT_EQ(b.runs, 4);
  EXPECT_DOUBLE_EQ(b.mean, 3.0);
  EXPECT_NEAR(b.std_error, std::sqrt(14.0 / 3.0) / 2.0, 1e-12);
  EXPECT_NEAR(b.within_error, std::sqrt(12.0 / 4.0), 1e-12);  // rms of 1, 1, 1, 3
  const BetweenRuns one = between_runs({2.0, NAN});
  EXPECT_EQ(one.runs, 1);
  EXPECT_DOUBLE_EQ(one.mean, 2.0);
  EXPECT_TRUE(std::isinf(one.std_error));
  EXPECT_TRUE(std::isnan(one.within_error));
}

TEST(SummarizeEnsemble, CountsEveryLabelAndRefusesUnknownOnes) {
  std::vector<EnsembleMember> m = {{"two-eye", "cw", {10, 1}, {0.1, 0.01}},
                                   {"two-eye", "cw", {12, 1}, {-0.1, 0.01}},
                                   {"mixed", "none", {2, 1}, {0.0, 0.01}},
                                   {"two-eye", "ccw", {-4, 1}, {0.0, 0.01}}};
  const Ensemble e = summarize_ensemble(m);
  EXPECT_EQ(e.runs, 4);
  ASSERT_EQ(e.structures.size(), kStructures.size());
  EXPECT_EQ(share_of(e.structures, "two-eye").count, 3);
  EXPECT_EQ(share_of(e.structures, "bne").count, 0);
  EXPECT_EQ(share_of(e.structures, "bne").total, 4);
  EXPECT_EQ(share_of(e.rolls, "cw").count, 2);
  EXPECT_EQ(share_of(e.rolls, "ccw").count, 1);
  EXPECT_EQ(share_of(e.rolls, "none").count, 1);
  long total = 0;
  for (const auto& s : e.rolls) total += s.share.count;
  EXPECT_EQ(total, 4);
  EXPECT_DOUBLE_EQ(e.q_bar.mean, 5.0);
  EXPECT_DOUBLE_EQ(e.lateral.mean, 0.0);
  EXPECT_EQ(e.q_volume_flux.runs, 0);  // not measured: left out, not averaged as 0
  m[0].q_volume_flux.value = 0.1;
  m[1].q_volume_flux.value = 0.3;
  m[0].q_box_mean.value = 1.0;
  const Ensemble paper_units = summarize_ensemble(m);
  EXPECT_EQ(paper_units.q_volume_flux.runs, 2);
  EXPECT_DOUBLE_EQ(paper_units.q_volume_flux.mean, 0.2);
  EXPECT_NEAR(paper_units.q_volume_flux.std_error, 0.1, 1e-15);  // sd sqrt(0.02) over sqrt(2)
  EXPECT_EQ(paper_units.q_box_mean.runs, 1);
  m.push_back({"dumplin", "cw", {1, 1}, {0, 0}});
  EXPECT_THROW(summarize_ensemble(m), std::invalid_argument);
  m.back() = {"dumpling", "clockwise", {1, 1}, {0, 0}};
  EXPECT_THROW(summarize_ensemble(m), std::invalid_argument);
}

}  // namespace
