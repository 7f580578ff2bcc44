// The paper's case table: its sign convention (Q̄ < 0 ccw, Q̄ > 0 cw) holds
// for the convecting cases, its fillings order A-D, and a nominal Phi
// matches a case within 0.005 only.
#include <gtest/gtest.h>

#include "analysis/paper_cases.h"

namespace {

using namespace drumseg::analysis;
using drumseg::theory::Direction;

TEST(PaperCases, ConvectingCasesFollowTheSignConvention) {
  for (const auto& c : paper_cases()) {
    if (c.convection == Direction::ccw) {
      EXPECT_LT(c.qbar, 0) << c.letter;
    }
    if (c.convection == Direction::cw) {
      EXPECT_GT(c.qbar, 0) << c.letter;
    }
    EXPECT_EQ(c.n_heavy, c.n_light) << c.letter;  // the paper's binary mixtures are 1:1
  }
}

TEST(PaperCases, LettersFollowIncreasingFilling) {
  const auto& cases = paper_cases();
  ASSERT_EQ(cases.size(), 4u);
  for (size_t k = 0; k < cases.size(); ++k) {
    EXPECT_EQ(cases[k].letter, static_cast<char>('A' + k));
    if (k) {
      EXPECT_GT(cases[k].Phi, cases[k - 1].Phi);
      EXPECT_GT(cases[k].n_heavy, cases[k - 1].n_heavy);
      EXPECT_GE(cases[k].stable_from, cases[k - 1].stable_from);
    }
  }
}

// The as-the-paper rule: the label, and the measured roll sense (none when
// not significant), each against the case's.
TEST(PaperCases, PaperMatchComparesLabelAndRollSense) {
  const PaperCase& b = paper_cases()[1];  // ccw-two-eye, ccw
  const PaperCase& a = paper_cases()[0];  // bne, no roll
  EXPECT_TRUE(paper_match(b, Pattern::ccw_two_eye, Direction::ccw).both());
  const PaperMatch label_only = paper_match(b, Pattern::ccw_two_eye, Direction::cw);
  EXPECT_TRUE(label_only.pattern);
  EXPECT_FALSE(label_only.roll);
  EXPECT_FALSE(label_only.both());
  const PaperMatch roll_only = paper_match(b, Pattern::mixed, Direction::ccw);
  EXPECT_FALSE(roll_only.pattern);
  EXPECT_TRUE(roll_only.roll);
  EXPECT_TRUE(paper_match(a, Pattern::bne, Direction::none).both());  // no significant roll, as the paper
  EXPECT_FALSE(paper_match(a, Pattern::bne, Direction::cw).roll);
}

TEST(PaperCases, NearestCaseWithinTolerance) {
  ASSERT_NE(paper_case_near(0.733), nullptr);
  EXPECT_EQ(paper_case_near(0.733)->letter, 'B');
  EXPECT_EQ(paper_case_near(0.95)->name(), "D");
  EXPECT_EQ(paper_case_near(0.74), nullptr);
  EXPECT_EQ(paper_case_near(0.60), nullptr);
}

}  // namespace
