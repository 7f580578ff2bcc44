// The wall drive per wall grain (analysis/wall_drive_measure.h) on synthetic
// wall-contact records with closed-form answers: J grains on the midpoints
// of the wetted arc [0, phi] of the right half, sampled uniformly in phase,
// with Eq. 4's friction F_tau = mu Gamma cos(theta) m_i g while the drum
// rises and none while it descends, give Eq. 4's friction integral
// 1/2 mu Gamma sin phi and a weight -(1 - cos phi) (all period: twice Eq.
// 4's); grains that leave the wall in the descent give the same from the
// record (no rows) as from the in-situ accumulator (empty steps); block
// errors, the window and the verdict.
#include "analysis/wall_drive_measure.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>

namespace drumseg::analysis {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kG = 9.8, kF = 20.0;

struct Synthetic {
  double phi = 1.2, mu = 0.28, gamma = 2.4;
  int grains = 2000;       // on the right half
  int per_period = 40;     // sampled steps per period
  int periods = 20;
  bool leave_in_descent = false;
  // F_tau / (mu Gamma cos theta m g) during the rise of period k.
  std::function<double(int)> scale = [](int) { return 1.0; };
};

double theta_of(const Synthetic& s, int j) { return (j + 0.5) * s.phi / s.grains; }

std::vector<double> masses(const Synthetic& s) {
  std::vector<double> m;
  for (int j = 0; j < s.grains + 1; ++j) m.push_back(j % 2 ? 2e-4 : 1e-4);
  return m;
}

// Rows of the record, plus the same steps fed to the in-situ accumulator.
io::WallContactBlock record(const Synthetic& s, sim::WallDriveAccumulator* in_situ = nullptr) {
  const auto m = masses(s);
  io::WallContactBlock b;
  for (int k = 0; k < s.periods * s.per_period; ++k) {
    // Half a sample off the bin edges.
    const double t = (k + 0.5) / (kF * s.per_period), psi = std::fmod(2 * kPi * kF * t, 2 * kPi);
    const bool rise = std::cos(psi) > 0;
    std::vector<sim::WallContact> step;
    if (rise || !s.leave_in_descent) {
      for (int j = 0; j < s.grains; ++j) {
        const double th = theta_of(s, j);
        const double ftau = rise ? s.scale(k / s.per_period) * s.mu * s.gamma * std::cos(th) * m[j] * kG : 0.0;
        step.push_back({j, th, 1.0, ftau});
      }
      // A grain on the left half pulled hard: not part of the right half's drive.
      step.push_back({s.grains, -0.5, 1.0, 50.0});
    }
    for (const auto& c : step) {
      b.time.push_back(t);
      b.phase.push_back(psi);
      b.theta.push_back(c.theta);
      b.fn.push_back(c.fn);
      b.ftau.push_back(c.ftau);
      b.grain.push_back(c.grain);
    }
    if (in_situ) in_situ->add(t, psi, step, m);
  }
  return b;
}

WallDriveSeries from_record(const Synthetic& s, int phase_bins, double block_time, double t_from = -1e9) {
  WallDriveRecord r(phase_bins, block_time, kG);
  const auto rows = record(s);
  const auto m = masses(s);
  r.add(rows, t_from, 1e9, m);
  return r.finish(m);
}

// Midpoint rule over J points: relative error ~ (phi / 2J)^2 / 6 ~ 1e-8.
constexpr double kMidpoint = 1e-6;

TEST(WallDriveMeasure, EquationFourBedGivesItsFrictionAndTwiceItsWeight) {
  const Synthetic s;
  const WallDriveSeries series = from_record(s, 8, 5.0 / kF);  // 4 blocks of 5 periods
  EXPECT_EQ(series.source, "wall contacts");
  ASSERT_EQ(series.blocks.size(), 3u) << "the fourth block ends one step short of 5 periods and stays open";
  const WallDriveMeasure m = measure_wall_drive(series, s.phi, s.mu, s.gamma);
  EXPECT_EQ(m.blocks, 3);
  EXPECT_EQ(m.phase_bins_sampled, 8);
  EXPECT_DOUBLE_EQ(m.mean_contacts, s.grains);
  const double eq4_friction = 0.5 * s.mu * s.gamma * std::sin(s.phi);
  EXPECT_NEAR(m.eq4.friction(), eq4_friction, 1e-15);
  EXPECT_EQ(m.eq4.push, 0.0);
  EXPECT_NEAR(m.eq4.gravity, -0.5 * (1 - std::cos(s.phi)), 1e-15);
  EXPECT_NEAR(m.friction.value, eq4_friction, kMidpoint * eq4_friction);
  EXPECT_NEAR(m.gravity.value, -(1 - std::cos(s.phi)), kMidpoint);
  EXPECT_NEAR(m.gravity.value, 2 * m.eq4.gravity, kMidpoint);
  EXPECT_NEAR(m.total.value, eq4_friction - (1 - std::cos(s.phi)), kMidpoint * (1 + eq4_friction));
  // All the friction during the rise, as Eq. 4's lift; the weight evenly,
  // its descent half Eq. 4's weight.
  EXPECT_NEAR(m.friction_rise, m.eq4.lift, kMidpoint * eq4_friction);
  EXPECT_NEAR(m.gravity_descent, m.eq4.gravity, kMidpoint);
  EXPECT_NEAR(m.friction_rise, m.friction.value, 1e-14);
  EXPECT_NEAR(m.friction_descent, 0.0, 1e-14);
  EXPECT_NEAR(m.gravity_rise, 0.5 * m.gravity.value, 1e-14);
  EXPECT_NEAR(m.gravity_descent, 0.5 * m.gravity.value, 1e-14);
  // The phase profile: 2 friction in the rising bins (0, 1, 6, 7), 0 else; the weight flat.
  ASSERT_EQ(m.phase_friction.size(), 8u);
  for (int p = 0; p < 8; ++p) {
    const bool rise = p < 2 || p >= 6;
    EXPECT_NEAR(m.phase_friction[p], rise ? 2 * m.friction.value : 0.0, 1e-12) << p;
    EXPECT_NEAR(m.phase_gravity[p], m.gravity.value, 1e-12) << p;
  }
  // Identical blocks: no spread.
  EXPECT_NEAR(m.total.std_error, 0.0, 1e-12);
}

TEST(WallDriveMeasure, GrainsLeavingTheWallGiveTheSameFromRecordAndInSitu) {
  Synthetic s;
  s.grains = 200;
  s.leave_in_descent = true;
  sim::WallDriveAccumulator in_situ(8, 5.0 / kF, kG);
  record(s, &in_situ);
  WallDriveSeries situ{8, 5.0 / kF, kG, "in-situ", in_situ.blocks()};
  const WallDriveMeasure a = measure_wall_drive(situ, s.phi, s.mu, s.gamma);
  const WallDriveMeasure b = measure_wall_drive(from_record(s, 8, 5.0 / kF), s.phi, s.mu, s.gamma);
  EXPECT_EQ(a.phase_bins_sampled, 8);
  EXPECT_EQ(b.phase_bins_sampled, 4) << "the record has no row in the descent";
  EXPECT_DOUBLE_EQ(a.mean_contacts, 0.5 * s.grains);
  // Per touching grain the friction is no longer halved by the descent:
  // phi x mean of mu Gamma cos(theta) over the arc = mu Gamma sin phi.
  const double exact_sum = std::pow(std::sin(s.phi / 2), 2) / std::sin(s.phi / (2 * s.grains));  // sum sin theta_j
  double cos_sum = 0;
  for (int j = 0; j < s.grains; ++j) cos_sum += std::cos(theta_of(s, j));
  EXPECT_NEAR(a.friction.value, s.phi * s.mu * s.gamma * cos_sum / s.grains, 1e-12);
  EXPECT_NEAR(a.friction.value, s.mu * s.gamma * std::sin(s.phi), 1e-4);
  EXPECT_NEAR(a.gravity.value, -s.phi * exact_sum / s.grains, 1e-12);
  EXPECT_NEAR(b.friction.value, a.friction.value, 1e-12);
  EXPECT_NEAR(b.gravity.value, a.gravity.value, 1e-12);
  EXPECT_NEAR(b.friction_rise, b.friction.value, 1e-12);
}

TEST(WallDriveMeasure, BlockErrorsAndTheWindow) {
  Synthetic s;
  s.grains = 100;
  // Periods 0-4, 5-9, 10-14, 15-19: friction x 1, 2, 3, 4.
  s.scale = [](int period) { return 1.0 + period / 5; };
  const double block = (5 * s.per_period - 1.5) / (kF * s.per_period);  // closes on a period's last step
  const WallDriveSeries series = from_record(s, 8, block);  // 4 whole blocks
  ASSERT_EQ(series.blocks.size(), 4u);
  const WallDriveMeasure m = measure_wall_drive(series, s.phi, s.mu, s.gamma);
  const WallDriveMeasure unit = [&] {
    Synthetic one = s;
    one.scale = [](int) { return 1.0; };
    return measure_wall_drive(from_record(one, 8, block), s.phi, s.mu, s.gamma);
  }();
  const double f1 = unit.friction.value;
  EXPECT_NEAR(m.friction.value, 2.5 * f1, 1e-12);
  // sd of {1, 2, 3, 4} f1 over sqrt(4).
  const double se = std::sqrt(5.0 / 3.0) / 2.0 * f1;
  EXPECT_NEAR(m.friction.std_error, se, 1e-12);
  EXPECT_NEAR(m.total.std_error, se, 1e-12) << "the weight is the same in every block";
  EXPECT_NEAR(m.gravity.std_error, 0.0, 1e-12);
  // Four blocks are fewer than the scan needs at a plateau: no claim.
  EXPECT_TRUE(m.total.window_too_short);
  EXPECT_EQ(wall_drive_verdict(m), DriveVerdict::window_too_short);
  // From t = 0.5 s (period 10): the last two blocks.
  const WallDriveMeasure late = measure_wall_drive(series, s.phi, s.mu, s.gamma, 0.5);
  EXPECT_EQ(late.blocks, 2);
  EXPECT_NEAR(late.friction.value, 3.5 * f1, 1e-12);
  EXPECT_GE(late.t_first, 0.5);
  // A record cut at t = 0.5 s gives the same blocks.
  const WallDriveMeasure cut = measure_wall_drive(from_record(s, 8, block, 0.5), s.phi, s.mu, s.gamma);
  EXPECT_EQ(cut.blocks, 2);
  EXPECT_NEAR(cut.friction.value, late.friction.value, 1e-12);
  // One block: no error bar.
  EXPECT_TRUE(std::isinf(measure_wall_drive(series, s.phi, s.mu, s.gamma, 0.75).total.std_error));
  // No block: NaN values, Eq. 4 still given.
  const WallDriveMeasure none = measure_wall_drive(series, s.phi, s.mu, s.gamma, 10.0);
  EXPECT_EQ(none.blocks, 0);
  EXPECT_TRUE(std::isnan(none.total.value));
  EXPECT_NEAR(none.eq4.total(), theory::mean_tangential_drive_over_mg(s.phi, s.mu, s.gamma), 1e-15);
}

TEST(WallDriveMeasure, Verdict) {
  WallDriveMeasure m;
  m.eq4 = theory::drive_terms_over_mg(0.8, 0.28, 2.4);  // > 0: ccw
  ASSERT_GT(m.eq4.total(), 0);
  m.total.value = 0.3;
  m.total.std_error = 0.05;
  EXPECT_EQ(wall_drive_verdict(m), DriveVerdict::agree);
  m.total.value = -0.3;
  EXPECT_EQ(wall_drive_verdict(m), DriveVerdict::disagree);
  m.total.value = -0.1;  // 2 se
  EXPECT_EQ(wall_drive_verdict(m), DriveVerdict::undecided);
  EXPECT_EQ(wall_drive_verdict(m, 1.5), DriveVerdict::disagree);
  m.total.std_error = std::numeric_limits<double>::infinity();
  EXPECT_EQ(wall_drive_verdict(m), DriveVerdict::undecided);
  m.total.std_error = 0.01;
  m.eq4 = theory::drive_terms_over_mg(2.5, 0.28, 2.4);  // < 0: cw
  EXPECT_EQ(wall_drive_verdict(m), DriveVerdict::agree);
  m.total.window_too_short = true;  // the same numbers, no plateau in the error scan
  EXPECT_EQ(wall_drive_verdict(m), DriveVerdict::window_too_short);
}

// Eq. 4's terms written out: ccw (> 0) at 0.8 rad and cw at 2.5 rad for
// mu 0.28, Gamma 2.4 (its one crossing near 1.18 rad); a measured total by
// its sign.
TEST(WallDriveMeasure, DirectionsOfTheMeasuredAndEquationFourTotals) {
  WallDriveMeasure m;
  EXPECT_EQ(measured_drive_direction(m), theory::Direction::none);  // NaN total
  EXPECT_EQ(eq4_drive_direction(m), theory::Direction::none);       // zero terms
  m.total.value = 0.02;
  m.total.std_error = 1.0;  // not significant: the sign still is the sign
  EXPECT_EQ(measured_drive_direction(m), theory::Direction::ccw);
  m.total.value = -0.02;
  EXPECT_EQ(measured_drive_direction(m), theory::Direction::cw);
  m.eq4 = {0.5 * 0.28 * 2.4 * std::sin(0.8), 0.0, -0.5 * (1 - std::cos(0.8))};
  EXPECT_EQ(eq4_drive_direction(m), theory::Direction::ccw);
  m.eq4 = {0.5 * 0.28 * 2.4, -0.5 * 0.28 * 2.4 * (1 - std::sin(2.5)), -0.5};
  EXPECT_EQ(eq4_drive_direction(m), theory::Direction::cw);
  m.eq4.lift = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(eq4_drive_direction(m), theory::Direction::none);
}

TEST(WallDriveMeasure, VerdictWordsReadBackAndOthersAreRejected) {
  for (const DriveVerdict v :
       {DriveVerdict::agree, DriveVerdict::disagree, DriveVerdict::undecided, DriveVerdict::window_too_short})
    EXPECT_EQ(drive_verdict_from(to_string(v)), v);
  EXPECT_STREQ(to_string(DriveVerdict::window_too_short), "window too short");
  EXPECT_FALSE(drive_verdict_from("agrees").has_value());
}

TEST(WallDriveMeasure, CorrelatedBlocksGetTheBlockingError) {
  // Per-block friction following an AR(1) series (a = 0.9) over 2048
  // blocks: the error within 20 % of se(mean) = sd / sqrt(n) sqrt((1+a)/(1-a))
  // (large n), where the blocks taken as independent give 4.4 times less.
  const double a = 0.9;
  const int n = 2048, np = 4;
  std::mt19937_64 rng(5);
  std::normal_distribution<double> eps(0.0, 1.0);
  WallDriveSeries series{np, 0.1, kG, "in-situ", {}};
  double v = eps(rng) / std::sqrt(1 - a * a);
  for (int k = 0; k < n; ++k) {
    sim::WallDriveBlock b(np);
    b.t_start = 0.1 * k;
    b.t_end = 0.1 * (k + 1);
    for (int p = 0; p < np; ++p) {
      b.steps[p] = 10;
      b.contacts[p] = 10;  // one wall grain per step
      b.friction[p] = 10 * (1.0 + 0.01 * v);
      b.gravity[p] = -10 * 0.5;
    }
    series.blocks.push_back(std::move(b));
    v = a * v + eps(rng);
  }
  const double phi = 1.0;
  const WallDriveMeasure m = measure_wall_drive(series, phi, 0.28, 2.4);
  const double sd = phi * 0.01 / std::sqrt(1 - a * a);
  const double exact = sd / std::sqrt(n) * std::sqrt((1 + a) / (1 - a));
  EXPECT_NEAR(m.total.std_error / exact, 1.0, 0.2);
  EXPECT_FALSE(m.total.window_too_short);
  // n_eff ~ n (1-a)/(1+a) = 107.8 blocks; the 20 % on the error allows 1/1.2² .. 1/0.8².
  const double n_eff = n * (1 - a) / (1 + a);
  EXPECT_GT(m.total.effective_samples, n_eff / 1.44);
  EXPECT_LT(m.total.effective_samples, n_eff / 0.64);
}

TEST(WallDriveMeasure, BadInput) {
  WallDriveRecord r(4, 1.0, kG);
  io::WallContactBlock b{{0.1}, {0.2}, {0.3}, {1.0}, {0.5}, {7}};
  r.add(b, 0, 1, {1e-4});
  EXPECT_THROW(r.finish({1e-4}), std::runtime_error);
  WallDriveSeries s{4, 1.0, kG, "in-situ", {sim::WallDriveBlock(3)}};
  EXPECT_THROW(measure_wall_drive(s, 1.0, 0.28, 2.4), std::invalid_argument);
  EXPECT_THROW(measure_wall_drive(WallDriveSeries{4, 1.0, kG, "", {}}, 4.0, 0.28, 2.4), std::invalid_argument);
}

}  // namespace
}  // namespace drumseg::analysis
