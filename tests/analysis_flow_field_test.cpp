// The flow field and its rolls (analysis/flow_field.h) on synthetic beds
// with known drift: rigid rotations whose stroboscopic chords give a known
// rate, a uniform rise, and the roll rule on its own.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "analysis/flow_field.h"

namespace drumseg::analysis {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kR = 0.06, kF = 20.0;

// Rings of grains turning rigidly about (-R/2, R) at omega_left and about
// (R/2, R) at omega_right, frames every quarter period, positions jittered
// by `jitter` m per frame.
FlowField turning_rings(double omega_left, double omega_right, double jitter, int frames = 400) {
  const int per_ring = 24;
  std::vector<bool> heavy(2 * per_ring);
  for (size_t i = 0; i < heavy.size(); ++i) heavy[i] = i % 2 == 0;
  FlowFieldAverage avg(heavy, kR, kF);
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, jitter);
  for (int k = 0; k < frames; ++k) {
    io::Frame fr;
    fr.time = k * 0.25 / kF;
    fr.phase = std::fmod(2 * kPi * kF * fr.time, 2 * kPi);
    fr.resize(heavy.size());
    for (int ring = 0; ring < 2; ++ring) {
      const double cx = ring == 0 ? -kR / 2 : kR / 2, omega = ring == 0 ? omega_left : omega_right;
      for (int i = 0; i < per_ring; ++i) {
        const double a = 2 * kPi * i / per_ring + omega * fr.time;
        const size_t g = static_cast<size_t>(ring * per_ring + i);
        fr.x[g] = cx + 0.015 * std::cos(a) + (jitter > 0 ? noise(rng) : 0.0);
        fr.z[g] = kR + 0.015 * std::sin(a) + (jitter > 0 ? noise(rng) : 0.0);
        fr.y[g] = 0.01;
      }
    }
    avg.add(fr);
  }
  return avg.result(3.0, 10);
}

// A rigid turn by theta over the pair's dt: the chord about the midpoint
// fits omega = 2 tan(theta / 2) / dt (-> omega as dt -> 0).
TEST(FlowField, MirroredRigidRollsAreTwoSymmetricClockwiseRolls) {
  const double omega = 0.5, dt = 2 / kF;  // pairs two periods apart
  const FlowField f = turning_rings(omega, -omega, 0.0);
  EXPECT_EQ(f.pairs, 400 - 8);
  const double fit = 2 * std::tan(omega * dt / 2) / dt;
  EXPECT_NEAR(f.rolls.left.omega, fit, 1e-9);
  EXPECT_NEAR(f.rolls.right.omega, -fit, 1e-9);
  EXPECT_EQ(f.rolls.count, 2);
  EXPECT_TRUE(f.rolls.mirrored);
  EXPECT_EQ(f.rolls.sense, "cw");  // upward at the centre, as the paper names it
}

TEST(FlowField, JitteredMirrorImagesAreSymmetricAndUnequalRatesAreNot) {
  const FlowField same = turning_rings(-0.4, 0.4, 2e-5);
  EXPECT_EQ(same.rolls.count, 2);
  EXPECT_EQ(same.rolls.sense, "ccw");
  EXPECT_TRUE(same.rolls.symmetric);
  EXPECT_TRUE(std::isfinite(same.rolls.right.std_error) && same.rolls.right.std_error > 0.0);
  const FlowField unequal = turning_rings(-0.2, 0.6, 2e-5);
  EXPECT_EQ(unequal.rolls.count, 2);
  EXPECT_FALSE(unequal.rolls.symmetric);
}

TEST(FlowField, ABedTurningAsOneIsOneRollAsSeen) {
  const FlowField f = turning_rings(0.5, 0.5, 2e-5);
  EXPECT_EQ(f.rolls.count, 1);
  EXPECT_FALSE(f.rolls.mirrored);
  EXPECT_EQ(f.rolls.sense, "ccw");
  const FlowField still = turning_rings(0.0, 0.0, 2e-5);
  EXPECT_EQ(still.rolls.count, 0);
  EXPECT_EQ(still.rolls.sense, "none");
}

// Every grain rises at u: each occupied cell drifts (0, u), for both
// species; the heavy share of a cell of heavy grains only is 1.
TEST(FlowField, AUniformRiseFillsTheCellsItCrosses) {
  const double u = 0.004;
  std::vector<bool> heavy = {true, true, false};
  FlowFieldAverage avg(heavy, kR, kF, 0.01);
  for (int k = 0; k < 40; ++k) {
    io::Frame fr;
    fr.time = k * 0.5 / kF;
    fr.phase = std::fmod(2 * kPi * kF * fr.time, 2 * kPi);
    fr.resize(3);
    const double xs[] = {-0.025, -0.024, 0.035};
    for (int i = 0; i < 3; ++i) {
      fr.x[i] = xs[i];
      fr.z[i] = 0.02 + u * fr.time;
    }
    avg.add(fr);
  }
  const FlowField f = avg.result(3.0, 10);
  ASSERT_EQ(f.nx, 12);
  const size_t heavy_cell = 2 * 12 + 3, light_cell = 2 * 12 + 9;  // z in [0.02, 0.03), x cells of -0.025 and 0.035
  EXPECT_NEAR(f.uz[heavy_cell], u, 1e-12);
  EXPECT_NEAR(f.ux[heavy_cell], 0.0, 1e-12);
  EXPECT_NEAR(f.uz_heavy[heavy_cell], u, 1e-12);
  EXPECT_TRUE(std::isnan(f.uz_light[heavy_cell]));
  EXPECT_DOUBLE_EQ(f.heavy_share[heavy_cell], 1.0);
  EXPECT_DOUBLE_EQ(f.heavy_share[light_cell], 0.0);
  EXPECT_NEAR(f.uz_light[light_cell], u, 1e-12);
  EXPECT_TRUE(std::isnan(f.uz[0]));
}

TEST(FlowField, OneTurningHalfIsOneRoll) {
  HalfRotation turning{0.3, 0.05, SignificanceClaim::significant}, still{0.01, 0.05, SignificanceClaim::not_significant};
  // The left half turning ccw goes up the centre: cw as the paper names it;
  // the right half turning ccw goes down the centre: ccw.
  FlowFieldRolls r = rolls_of(turning, still, 3.0);
  EXPECT_EQ(r.count, 1);
  EXPECT_EQ(r.sense, "cw");
  r = rolls_of(still, turning, 3.0);
  EXPECT_EQ(r.count, 1);
  EXPECT_EQ(r.sense, "ccw");
  r = rolls_of(still, still, 3.0);
  EXPECT_EQ(r.count, 0);
  EXPECT_EQ(r.sense, "none");
  const HalfRotation unsure{0.3, 0.05, SignificanceClaim::window_too_short};
  r = rolls_of(unsure, still, 3.0);
  EXPECT_EQ(r.count, 0);
  EXPECT_EQ(r.sense, "undecided");
  // Mirror images within kRollSymmetry of their mean rate are symmetric
  // whatever their errors; 35 % of their mean apart they are not.
  const HalfRotation left{0.50, 1e-4, SignificanceClaim::significant}, near{-0.45, 1e-4, SignificanceClaim::significant},
      far{-0.35, 1e-4, SignificanceClaim::significant};
  EXPECT_TRUE(rolls_of(left, near, 3.0).symmetric);
  EXPECT_FALSE(rolls_of(left, far, 3.0).symmetric);
}

TEST(FlowField, RefusesABadGrid) {
  EXPECT_THROW(FlowFieldAverage({true}, 0.0, kF), std::invalid_argument);
  EXPECT_THROW(FlowFieldAverage({true}, kR, kF, 0.0), std::invalid_argument);
  EXPECT_THROW(FlowFieldAverage({true}, kR, 0.0), std::invalid_argument);
  FlowFieldAverage avg({true}, kR, kF);
  io::Frame two;
  two.resize(2);
  EXPECT_THROW(avg.add(two), std::invalid_argument);
}

}  // namespace
}  // namespace drumseg::analysis
