// The measured-load drive of a wall-force map: a map whose loads are the
// model's gives Eq. 4; masses per theta bin weigh the loads; maps it cannot
// read are refused.
#include "analysis/wall_load_drive.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace drumseg::analysis {
namespace {

constexpr double kPi = std::numbers::pi;

// A map of theta_bins over [-pi, pi) with Eq. 4's load on the right half
// (bin means times m g, two rows per bin) and grains of mass m.
WallForceMap eq4_map(int theta_bins, int phase_bins, double gamma, double m) {
  WallForceMap map = make_wall_force_map(theta_bins, phase_bins, 20.0);
  const theory::WallLoadMap model = theory::eq4_load_map(gamma, theta_bins / 2, phase_bins);
  for (int k = 0; k < theta_bins / 2; ++k) {
    const size_t i = static_cast<size_t>(theta_bins / 2 + k);
    map.theta_mass[i] = 2 * m;
    map.theta_count[i] = 2;
    for (int p = 0; p < phase_bins; ++p) {
      const size_t b = i * phase_bins + p;
      map.sum_fn[b] = 2 * model.at(p, k) * m * map.g;
      map.count[b] = 2;
    }
  }
  map.rows = 2L * theta_bins / 2 * phase_bins;
  return map;
}

TEST(WallLoadDrive, TheModelsLoadGivesEq4AndItsCrossing) {
  const double gamma = 2.4, mu = 0.28, m = 8.4e-5;
  const WallForceMap map = eq4_map(144, 40, gamma, m);
  for (const double phi : {kPi / 4, kPi / 2, 3 * kPi / 4}) {  // on bin edges
    const auto d = wall_load_drive(map, phi, mu, 1.0);  // the bins' masses, not this one, weigh the loads
    ASSERT_TRUE(d);
    EXPECT_NEAR(d->terms.total(), theory::mean_tangential_drive_over_mg(phi, mu, gamma), 1e-9) << phi;
    ASSERT_EQ(d->zero_crossings.size(), 1u);
    EXPECT_NEAR(d->zero_crossings[0], 2 * std::atan(mu * gamma), 2e-3);
  }
}

TEST(WallLoadDrive, AMapItCannotReadIsEmpty) {
  WallForceMap odd = make_wall_force_map(71, 40, 20.0);
  odd.rows = 5;
  EXPECT_FALSE(wall_load_drive(odd, 1.0, 0.28, 1e-4)) << "no bin edge at theta = 0";
  const WallForceMap empty = make_wall_force_map(72, 40, 20.0);
  EXPECT_FALSE(wall_load_drive(empty, 1.0, 0.28, 1e-4)) << "no rows";
  EXPECT_THROW(wall_load_drive(eq4_map(72, 40, 2.4, 1e-4), -1.0, 0.28, 1e-4), std::invalid_argument);
}

}  // namespace
}  // namespace drumseg::analysis
