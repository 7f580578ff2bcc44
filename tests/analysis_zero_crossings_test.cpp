// Sign changes of Q̄(Phi) on synthetic runs with a known answer.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/zero_crossings.h"

namespace {

using namespace drumseg::analysis;
const double kNaN = std::nan("");

TEST(ZeroCrossings, OneCcwToCwChangeIsInterpolatedLinearly) {
  // Given out of order: the comparison orders by Phi.
  const std::vector<QbarPoint> p = {{0.8, 0.8, 3.0, true}, {0.6, 0.6, -2.0, true}, {0.4, 0.4, -1.0, true}};
  const auto z = compare_zero_crossings(p, {0.65, 0.9});
  ASSERT_EQ(z.outcome, CrossingOutcome::sign_change);
  EXPECT_EQ(z.order, (std::vector<size_t>{2, 1, 0}));
  ASSERT_EQ(z.changes.size(), 1u);
  const SignChange& c = z.changes[0];
  EXPECT_EQ(c.from, 1u);
  EXPECT_EQ(c.to, 0u);
  EXPECT_TRUE(c.ccw_to_cw);
  EXPECT_NEAR(c.interpolated_Phi, 0.6 + 0.2 * 2.0 / 5.0, 1e-15);  // Q̄ = 0 at 0.68
  ASSERT_EQ(z.offsets[0].size(), 2u);
  EXPECT_TRUE(z.offsets[0][0].inside);
  EXPECT_NEAR(z.offsets[0][0].offset, 0.68 - 0.65, 1e-15);
  EXPECT_FALSE(z.offsets[0][1].inside);
}

TEST(ZeroCrossings, OnlySignificantRunsWithAMeasuredPhiBracket) {
  // The middle run has the other sign but no significant convection; the
  // last has no measured Phi: the bracket is the first to the third.
  const std::vector<QbarPoint> p = {
      {0.5, 0.5, -2.0, true}, {0.6, 0.6, 1.0, false}, {0.7, 0.7, 4.0, true}, {kNaN, 0.9, -5.0, true}};
  const auto z = compare_zero_crossings(p, {});
  EXPECT_EQ(z.significant, 2u);
  ASSERT_EQ(z.changes.size(), 1u);
  EXPECT_EQ(z.changes[0].from, 0u);
  EXPECT_EQ(z.changes[0].to, 2u);
  EXPECT_TRUE(z.offsets[0].empty());
  EXPECT_DOUBLE_EQ(z.Phi_high, 0.9);  // the range uses the nominal Phi
}

TEST(ZeroCrossings, CwToCcwIsFoundAndMarked) {
  const auto z = compare_zero_crossings({{0.5, 0.5, 2.0, true}, {0.7, 0.7, -2.0, true}}, {0.6});
  ASSERT_EQ(z.changes.size(), 1u);
  EXPECT_FALSE(z.changes[0].ccw_to_cw);
  EXPECT_NEAR(z.changes[0].interpolated_Phi, 0.6, 1e-15);
}

TEST(ZeroCrossings, NoChangeWithATheoryCrossingInsideDiffers) {
  const std::vector<QbarPoint> p = {{0.5, 0.5, -2.0, true}, {0.7, 0.7, -1.0, true}};
  EXPECT_EQ(compare_zero_crossings(p, {0.6}).outcome, CrossingOutcome::differ);
  EXPECT_EQ(compare_zero_crossings(p, {0.8}).outcome, CrossingOutcome::not_spanned);
  EXPECT_EQ(compare_zero_crossings(p, {}).outcome, CrossingOutcome::not_spanned);
}

TEST(ZeroCrossings, FewerThanTwoRunsAreTooFew) {
  EXPECT_EQ(compare_zero_crossings({}, {0.6}).outcome, CrossingOutcome::too_few_runs);
  EXPECT_EQ(compare_zero_crossings({{0.6, 0.6, 1.0, true}}, {0.6}).outcome, CrossingOutcome::too_few_runs);
}

}  // namespace
