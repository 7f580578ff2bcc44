// How the grains at the wall slip (analysis/wall_slip.h) from a synthetic
// in-situ wall map with known sums.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "analysis/wall_slip.h"

namespace drumseg::analysis {
namespace {

constexpr double kPi = std::numbers::pi;

// 4 theta bins of 90 degrees from -180 (2 and 3: the right half's lower and
// upper wall), 4 phase bins (0 and 3 in the rise). Four contacts in the
// lower wall's first rise bin: two sliding clockwise under 3 m g each, one
// sliding counterclockwise under 2 m g, one sticking under 5 m g (mean slip
// -0.1 m/s); one sticking contact on the upper wall during the descent.
InSituWallMapRecord record() {
  InSituWallMapRecord r;
  r.theta_bins = 4;
  r.phase_bins = 4;
  r.samples = 10;
  for (auto* v : {&r.sum_fn, &r.sum_ftau, &r.count, &r.sum_slip, &r.sliding, &r.sliding_signed_fn, &r.slip_count})
    v->assign(16, 0.0);
  const double m = 0.001, g = 10;
  const size_t lower_rise = 2 * 4 + 0, upper_descent = 3 * 4 + 1;
  r.count[lower_rise] = r.slip_count[lower_rise] = 4;
  r.sliding[lower_rise] = 3;
  r.sum_fn[lower_rise] = (3 + 3 + 2 + 5) * m * g;
  r.sliding_signed_fn[lower_rise] = (-3 - 3 + 2) * m * g;
  r.sum_slip[lower_rise] = -0.4;
  r.count[upper_descent] = r.slip_count[upper_descent] = 1;
  r.sum_fn[upper_descent] = m * g;
  r.sum_slip[upper_descent] = 0.001;
  return r;
}

TEST(WallSlip, SharesAndSlipPerWallAndHalfPeriod) {
  const auto w = wall_slip(record(), kPi, 0.28, 0.001, 10);
  ASSERT_TRUE(w);
  EXPECT_DOUBLE_EQ(w->lower_rise.sliding, 0.75);
  EXPECT_DOUBLE_EQ(w->lower_rise.slip, -0.1);
  EXPECT_DOUBLE_EQ(w->lower_rise.contacts, 4);
  EXPECT_DOUBLE_EQ(w->upper_descent.sliding, 0.0);
  EXPECT_DOUBLE_EQ(w->upper_descent.slip, 0.001);
  EXPECT_TRUE(std::isnan(w->lower_descent.sliding));
  EXPECT_TRUE(std::isnan(w->upper_rise.slip));
  // Friction against each sliding contact's slip, 0.28 (3 + 3 - 2) / 4 m g
  // per contact, over the lower wall's pi/2 during a quarter of the period;
  // the sticking contacts drive nothing.
  EXPECT_NEAR(w->drive_over_mg, 0.28 * 1.0 * (kPi / 2) / 4, 1e-12);
  // Filled to phi = pi/4: half the lower wall's bin.
  EXPECT_NEAR(wall_slip(record(), kPi / 4, 0.28, 0.001, 10)->drive_over_mg, 0.28 * 1.0 * (kPi / 4) / 4, 1e-12);
}

TEST(WallSlip, NothingWithoutSlipSums) {
  InSituWallMapRecord old = record();
  old.sum_slip.clear();
  old.sliding.clear();
  old.slip_count.clear();
  EXPECT_FALSE(wall_slip(old, kPi, 0.28, 0.001, 10));
  InSituWallMapRecord none = record();
  none.slip_count.assign(16, 0.0);
  EXPECT_FALSE(wall_slip(none, kPi, 0.28, 0.001, 10));
}

}  // namespace
}  // namespace drumseg::analysis
