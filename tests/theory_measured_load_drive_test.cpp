// Eq. 4 with a measured wall load: the model's own load gives Eq. 4 back
// term by term; loads with known integrals give their closed forms; a bed
// whose lower wall also carries its weight turns the drive later.
#include "theory/measured_load_drive.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace drumseg::theory {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(MeasuredLoadDrive, TheModelsLoadGivesEq4TermByTerm) {
  const int theta_bins = 72, phase_bins = 40;
  for (const double gamma : {2.4, 1.5}) {
    const WallLoadMap map = eq4_load_map(gamma, theta_bins, phase_bins);
    for (const double mu : {0.28, 0.1, 0.7})
      for (int k = 0; k <= theta_bins; k += 5) {  // phi on bin edges, both branches
        const double phi = kPi * k / theta_bins;
        const DriveTerms m = measured_load_drive_over_mg(map, phi, mu), e = drive_terms_over_mg(phi, mu, gamma);
        EXPECT_NEAR(m.lift, e.lift, 1e-12) << phi;
        EXPECT_NEAR(m.push, e.push, 1e-12) << phi;
        EXPECT_NEAR(m.gravity, e.gravity, 1e-12) << phi;
        EXPECT_NEAR(m.total(), mean_tangential_drive_over_mg(phi, mu, gamma), 1e-12) << phi;
      }
  }
}

// A load c everywhere: the rise is half the period, so lift = mu c
// min(phi, pi/2) / 2 and push = -mu c (phi - pi/2) / 2 above pi/2, at any
// phi (a constant needs no bin edges).
TEST(MeasuredLoadDrive, AConstantLoadHasItsClosedForm) {
  const double c = 3.7, mu = 0.3;
  const WallLoadMap map{36, 24, std::vector<double>(36 * 24, c)};
  for (const double phi : {0.1234, 1.0, kPi / 2, 2.0, 3.0}) {
    const DriveTerms t = measured_load_drive_over_mg(map, phi, mu);
    EXPECT_NEAR(t.lift, 0.5 * mu * c * std::min(phi, kPi / 2), 1e-12) << phi;
    EXPECT_NEAR(t.push, phi > kPi / 2 ? -0.5 * mu * c * (phi - kPi / 2) : 0.0, 1e-12) << phi;
    EXPECT_NEAR(t.gravity, -0.5 * (1 - std::cos(std::min(phi, kPi / 2))), 1e-15);
  }
  // Phase bins that straddle the rise's edges count by their parts: 6 bins
  // of 60 degrees, load only in bin 1 ([60, 120) degrees: 30 of them rising).
  WallLoadMap straddle{1, 6, std::vector<double>(6, 0.0)};
  straddle.load[1] = 1.0;
  EXPECT_NEAR(measured_load_drive_over_mg(straddle, kPi / 2, 1.0).lift, (kPi / 2) * (1.0 / 12.0), 1e-12);
}

// The zero crossing of the model's own map is Eq. 4's, 2 atan(mu Gamma); a
// lower wall that also carries the grain's weight (load cos theta in both
// halves of the period) lifts by 1/2 mu (Gamma + 1) sin phi, and turns the
// drive at 2 atan(mu (Gamma + 1)).
TEST(MeasuredLoadDrive, TheZeroCrossingFollowsTheLoad) {
  const double mu = 0.28, gamma = 2.4;
  const int theta_bins = 720, phase_bins = 40;
  WallLoadMap map = eq4_load_map(gamma, theta_bins, phase_bins);
  auto roots = measured_load_zero_crossings(map, mu);
  ASSERT_EQ(roots.size(), 1u);
  EXPECT_NEAR(roots[0], 2 * std::atan(mu * gamma), 1e-4);
  const double w = kPi / theta_bins;
  for (int p = 0; p < phase_bins; ++p)
    for (int k = 0; k < theta_bins / 2; ++k)
      map.load[static_cast<size_t>(p) * theta_bins + k] += (std::sin((k + 1) * w) - std::sin(k * w)) / w;
  roots = measured_load_zero_crossings(map, mu);
  ASSERT_EQ(roots.size(), 1u);
  EXPECT_NEAR(roots[0], 2 * std::atan(mu * (gamma + 1)), 1e-4);
  EXPECT_GT(roots[0], 2 * std::atan(mu * gamma) + 0.3) << "the weight on the wall turns the drive later";
}

// Over the whole period a constant load c drives mu c min(phi, pi/2) up on
// the lower wall and mu c (phi - pi/2) down on the upper; Eq. 4's own load
// is zero on the lower wall during the descent and on the upper during the
// rise, so counting both walls over the whole period changes nothing.
TEST(MeasuredLoadDrive, TheWholePeriodCountsEachWallAlways) {
  const double c = 1.7, mu = 0.28;
  WallLoadMap constant{8, 8, std::vector<double>(64, c)};
  for (const double phi : {1.0, 2.5}) {
    const DriveTerms t = measured_load_drive_over_mg(constant, phi, mu, DrivePhases::whole_period);
    EXPECT_NEAR(t.lift, mu * c * std::min(phi, kPi / 2), 1e-12) << phi;
    EXPECT_NEAR(t.push, -mu * c * std::max(0.0, phi - kPi / 2), 1e-12) << phi;
  }
  const WallLoadMap eq4 = eq4_load_map(2.4, 16, 8);
  for (const double phi : {kPi / 4, 3 * kPi / 4}) {
    const DriveTerms a = measured_load_drive_over_mg(eq4, phi, mu), b = measured_load_drive_over_mg(eq4, phi, mu, DrivePhases::whole_period);
    EXPECT_NEAR(a.total(), b.total(), 1e-12) << phi;
  }
}

// Friction against the slip where the grains slide: every contact sliding
// clockwise under a load c (n_s = -c) drives mu c phi counterclockwise;
// sliding ccw in half the phases and cw in the other half, nothing; only
// the lower wall's contacts sliding cw, mu c min(phi, pi/2).
TEST(MeasuredLoadDrive, TheSlipWeightedDriveOpposesTheSlip) {
  const double c = 1.3, mu = 0.28, phi = 2.0;  // phi cuts a theta bin
  const WallLoadMap cw{8, 4, std::vector<double>(32, -c)};
  WallLoadMap turning = cw, lower = cw;
  for (int k = 0; k < 16; ++k) turning.load[static_cast<size_t>(k)] = c;  // phase bins 0 and 1 ccw
  for (int p = 0; p < 4; ++p)
    for (int k = 4; k < 8; ++k) lower.load[static_cast<size_t>(p * 8 + k)] = 0.0;  // the upper wall sticks
  EXPECT_NEAR(slip_weighted_drive_over_mg(cw, phi, mu), mu * c * phi, 1e-12);
  EXPECT_NEAR(slip_weighted_drive_over_mg(turning, phi, mu), 0.0, 1e-12);
  EXPECT_NEAR(slip_weighted_drive_over_mg(lower, phi, mu), mu * c * kPi / 2, 1e-12);
  EXPECT_THROW(slip_weighted_drive_over_mg(cw, 4.0, mu), std::invalid_argument);
  EXPECT_THROW(slip_weighted_drive_over_mg(WallLoadMap{8, 4, std::vector<double>(31, 1.0)}, phi, mu),
               std::invalid_argument);
}

TEST(MeasuredLoadDrive, BadInputIsRefused) {
  const WallLoadMap map = eq4_load_map(2.4, 36, 24);
  EXPECT_THROW(measured_load_drive_over_mg(map, -0.1, 0.28), std::invalid_argument);
  EXPECT_THROW(measured_load_drive_over_mg(map, 1.0, -1.0), std::invalid_argument);
  EXPECT_THROW(measured_load_drive_over_mg(WallLoadMap{36, 24, std::vector<double>(10, 0.0)}, 1.0, 0.28),
               std::invalid_argument);
  WallLoadMap bad = map;
  bad.load[3] = NAN;
  EXPECT_THROW(measured_load_drive_over_mg(bad, 1.0, 0.28), std::invalid_argument);
  EXPECT_THROW(eq4_load_map(2.4, 36, 10), std::invalid_argument) << "phase bins not a multiple of 4";
}

}  // namespace
}  // namespace drumseg::theory
