// In-situ averages on states with known answers: a plug flow through one
// subregion, a bed moving rigidly with the drum (lab-frame flow averages to
// zero over uniformly sampled phases), block means, and the wall-map bins.
#include "sim/observables.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace drumseg::sim {
namespace {

SimConfig quiet_config() {
  SimConfig c;
  c.light.count = 10;
  c.heavy.count = 0;
  c.g = 0.0;
  return c;
}

TEST(FlowRate, PlugFlowThroughOneSubregion) {
  SimConfig c = quiet_config();
  Simulation sim(c);
  // 4 grains in subregion 3 (15 mm <= z < 20 mm, |x| < 10 mm) moving up at
  // 0.1 m/s; one outside in x, one above the 25 subregions.
  sim.add_grains(kLight, {Vec3(-0.008, 0.004, 0.016), Vec3(0.0, 0.01, 0.017), Vec3(0.004, 0.016, 0.0185),
                          Vec3(0.009, 0.01, 0.0199), Vec3(0.012, 0.01, 0.017), Vec3(0.0, 0.01, 0.13)});
  DynamicState s = sim.save();
  for (auto& v : s.v) v = Vec3(0, 0, 0.1);
  sim.restore(s);
  const FlowRateAccumulator acc(FlowRateGrid{}, 1.0);
  const auto q = acc.sample(sim);
  ASSERT_EQ(q.size(), 25u);
  for (int j = 0; j < 25; ++j) EXPECT_NEAR(q[j], j == 3 ? 4 * 0.1 / 0.005 : 0.0, 1e-12) << "bin " << j;
}

TEST(FlowRate, RigidBedWithTheDrumAveragesToZeroInTheLabFrame) {
  // Grains at rest in the drum frame: lab v_z = z_vib' = A w cos(w t), whose
  // uniform-phase mean is zero; sampling every 7 steps (coprime to the 5000
  // steps of a period) over 4 periods must give |mean| << amplitude.
  SimConfig c = quiet_config();
  c.g = 9.8;  // sets the amplitude A = Gamma g / w^2
  Simulation sim(c);
  sim.add_grains(kLight, {Vec3(0.0, 0.01, 0.0325)});
  sim.start_vibration();
  FlowRateAccumulator acc(FlowRateGrid{}, 0.05);
  // Pin the grain at rest in the drum frame: restore it every step.
  const DynamicState rest = sim.save();
  const double amp = c.amplitude() * c.omega() / 0.005;  // Q amplitude of one grain
  ASSERT_GT(amp, 1.0);
  for (long k = 1; k <= 20000; ++k) {
    sim.step();
    DynamicState s = sim.save();
    s.x = rest.x;
    s.v = rest.v;
    sim.restore(s);
    if (k % 7 == 0) acc.add(sim);
  }
  const auto m = acc.mean();
  EXPECT_LT(std::abs(m[6]), 2e-3 * amp) << "bin 6 holds the grain";
  EXPECT_EQ(acc.block_means().size(), 3u) << "blocks of 0.05 s over 0.2 s (last one open)";
  // A block is one period seen at ~714 phases; its ends cut a sample
  // interval of 7/5000 of the period, worth up to ~pi * 7/5000 = 4.4e-3.
  for (const auto& b : acc.block_means()) EXPECT_LT(std::abs(b[6]), 5e-3 * amp);
  EXPECT_NEAR(acc.sample(sim)[6], amp * std::cos(c.omega() * sim.time()), 1e-9 * amp);
}

TEST(FlowRate, SaveRestoreRoundTrip) {
  SimConfig c = quiet_config();
  Simulation sim(c);
  sim.add_grains(kLight, {Vec3(0.0, 0.01, 0.002)});
  FlowRateAccumulator a(FlowRateGrid{}, 1e-4), b(FlowRateGrid{}, 1e-4);
  for (int k = 0; k < 50; ++k) {
    sim.step();
    a.add(sim);
  }
  b.restore(a.save());
  EXPECT_EQ(b.mean(), a.mean());
  EXPECT_EQ(b.block_means(), a.block_means());
  EXPECT_GT(a.block_means().size(), 3u);
}

TEST(Averages, BlocksSpanAnEvenNumberOfPeriods) {
  EXPECT_DOUBLE_EQ(block_time_in_double_periods(0.25, 20.0), 0.2);  // 5 periods -> 4
  EXPECT_DOUBLE_EQ(block_time_in_double_periods(1.0, 20.0), 1.0);   // 20 periods stay
  EXPECT_DOUBLE_EQ(block_time_in_double_periods(0.01, 20.0), 0.1);  // at least 2 periods
  SimConfig c;
  c.block_time = 0.25;
  EXPECT_DOUBLE_EQ(Averages(c).flow.block_time(), 0.2);
}

TEST(WallMap, BinsByThetaAndPhase) {
  WallMapAccumulator map(4, 2);  // theta bins of 90 deg from -180; phase halves
  map.add(0.5, {{0, 0.1, 2.0, 0.5}, {1, -2.0, 1.0, -0.25}});
  map.add(4.0, {{0, 0.1, 3.0, 1.0}});
  EXPECT_EQ(map.samples(), 2);
  // theta = 0.1 lies in bin 2 ([0, 90) deg), theta = -2.0 in bin 0.
  EXPECT_EQ(map.sum_fn()[2 * 2 + 0], 2.0);
  EXPECT_EQ(map.sum_fn()[2 * 2 + 1], 3.0);
  EXPECT_EQ(map.sum_ftau()[0 * 2 + 0], -0.25);
  EXPECT_EQ(map.count()[2 * 2 + 0], 1.0);
  EXPECT_EQ(map.phase_samples()[0], 1.0);
  EXPECT_EQ(map.phase_samples()[1], 1.0);
}

}  // namespace
}  // namespace drumseg::sim
