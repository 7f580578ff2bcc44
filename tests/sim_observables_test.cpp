// In-situ averages on states with known answers: a plug flow through one
// subregion, the two Eulerian flow rates (boxes and v_z in the lab, or in
// the drum) on kinematic states sampled uniformly over whole periods — a
// bed moving rigidly with the drum, grains moving sideways across the
// column's sides in phase with the drum velocity, grains looping once a
// period across the column's edge, a steady conveyor, a bed shifted by less
// than a box — block means, and the wall-map bins.
#include "sim/averages.h"
#include "sim/observables.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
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
  // The drum at rest (t = 0): both frames agree.
  for (const FlowFrame frame : {FlowFrame::lab, FlowFrame::drum}) {
    const FlowRateAccumulator acc(FlowRateGrid{}, frame, 1.0);
    const auto q = flow_rates_now(acc, sim);
    ASSERT_EQ(q.size(), 25u);
    for (int j = 0; j < 25; ++j) EXPECT_NEAR(q[j], j == 3 ? 4 * 0.1 / 0.005 : 0.0, 1e-12) << "bin " << j;
  }
}

// Kinematic states sampled at `per_period` (even) uniform phases of each of
// `periods` periods at 20 Hz, Gamma = 2.4: state(t, x, v) fills drum-frame
// positions and velocities; returns the mean Q_z,j of both frames.
struct BothMeans {
  std::vector<double> lab, drum;
  double total(const std::vector<double>& q) const {
    double s = 0;
    for (const double v : q) s += v;
    return s;
  }
};
constexpr double kF = 20.0, kW = 2 * std::numbers::pi * kF, kA = 2.4 * 9.8 / (kW * kW), kLz = 0.005;

BothMeans sample_uniformly(const std::function<void(double, std::vector<Vec3>&, std::vector<Vec3>&)>& state,
                           int per_period = 1000, int periods = 2) {
  FlowRateAccumulator lab(FlowRateGrid{}, FlowFrame::lab, 1.0), drum(FlowRateGrid{}, FlowFrame::drum, 1.0);
  std::vector<Vec3> x, v;
  for (int k = 0; k < per_period * periods; ++k) {
    const double t = k / (kF * per_period);
    state(t, x, v);
    const double z = kA * std::sin(kW * t), zdot = kA * kW * std::cos(kW * t);
    lab.add(t, flow_rates(lab.grid(), FlowFrame::lab, x, v, z, zdot));
    drum.add(t, flow_rates(drum.grid(), FlowFrame::drum, x, v, z, zdot));
  }
  return {lab.mean(), drum.mean()};
}

TEST(EulerianFlowRates, RigidBedMovingWithTheDrumGivesZeroInEveryBox) {
  // Grains at rest in the drum, several within A of a box boundary, so that
  // the drum's motion carries them across lab boxes: each lab box sees
  // z_vib' only over phases symmetric about the top of the stroke, where
  // its mean vanishes.
  const std::vector<double> heights{0.0031, 0.0049, 0.0052, 0.0101, 0.0148, 0.0203, 0.0377, 0.0611};
  const auto m = sample_uniformly([&](double, std::vector<Vec3>& x, std::vector<Vec3>& v) {
    x.clear();
    for (size_t i = 0; i < heights.size(); ++i) x.emplace_back(-0.008 + 0.002 * i, 0.01, heights[i]);
    v.assign(x.size(), Vec3::Zero());
  });
  const double one_grain = kA * kW / kLz;  // amplitude of one grain's lab Q
  for (int j = 0; j < 25; ++j) {
    EXPECT_EQ(m.drum[j], 0.0) << "bin " << j;
    EXPECT_NEAR(m.lab[j], 0.0, 1e-12 * one_grain) << "bin " << j;
  }
}

TEST(EulerianFlowRates, SidewaysGrainsCrossingTheColumnInPhaseWithTheDrum) {
  // x = L_x/2 - B cos(w t), no vertical motion in the drum: inside the
  // column while cos(w t) > 0, i.e. while the drum moves up. Eulerian-drum
  // sees nothing; eulerian-lab = <N_col z_vib'> / L_z = n A w / (pi L_z).
  const double B = 0.003;
  const std::vector<int> boxes{2, 2, 7, 11};  // grains at mid-height of these boxes
  const auto m = sample_uniformly([&](double t, std::vector<Vec3>& x, std::vector<Vec3>& v) {
    x.clear();
    v.clear();
    for (const int j : boxes) {
      x.emplace_back(0.010 - B * std::cos(kW * t), 0.01, kLz * (j + 0.5));
      v.emplace_back(B * kW * std::sin(kW * t), 0.0, 0.0);
    }
  });
  const double per_grain = kA * kW / (std::numbers::pi * kLz);
  for (int j = 0; j < 25; ++j) {
    const double n = static_cast<double>(std::count(boxes.begin(), boxes.end(), j));
    EXPECT_EQ(m.drum[j], 0.0) << "bin " << j;
    EXPECT_NEAR(m.lab[j], n * per_grain, 1e-5 * per_grain) << "bin " << j;
  }
  EXPECT_NEAR(m.total(m.lab), 4 * per_grain, 4e-5 * per_grain);
}

TEST(EulerianFlowRates, LoopsOncePerPeriodAcrossTheColumnEdge) {
  // x = L_x/2 + rho cos(w t), z = z_j + rho sin(w t): inside the column
  // (cos < 0) on the way down. Eulerian-drum = -n rho w / (pi L_z); the lab
  // adds <N_col z_vib'> / L_z = -n A w / (pi L_z) (inside while the drum
  // moves down). rho + A < L_z / 2 keeps each grain in its box in both frames.
  const double rho = 0.0005;
  const std::vector<int> boxes{4, 9, 9};
  const auto m = sample_uniformly([&](double t, std::vector<Vec3>& x, std::vector<Vec3>& v) {
    x.clear();
    v.clear();
    for (const int j : boxes) {
      x.emplace_back(0.010 + rho * std::cos(kW * t), 0.01, kLz * (j + 0.5) + rho * std::sin(kW * t));
      v.emplace_back(-rho * kW * std::sin(kW * t), 0.0, rho * kW * std::cos(kW * t));
    }
  });
  const double drum_one = -rho * kW / (std::numbers::pi * kLz), lab_one = -(rho + kA) * kW / (std::numbers::pi * kLz);
  for (int j = 0; j < 25; ++j) {
    const double n = static_cast<double>(std::count(boxes.begin(), boxes.end(), j));
    EXPECT_NEAR(m.drum[j], n * drum_one, 1e-5 * std::abs(drum_one)) << "bin " << j;
    EXPECT_NEAR(m.lab[j], n * lab_one, 1e-5 * std::abs(lab_one)) << "bin " << j;
  }
}

TEST(EulerianFlowRates, SteadyConveyorGivesItsFluxInBothFrames) {
  // A lattice of grains 1 mm apart on the centre line, from below the
  // column to above it, moving up at u: 5 grains in every box of either
  // frame at every instant, so Q_z,j = 5 u / L_z in both (the lab velocity
  // u + z_vib' averages to u over whole periods).
  const double u = 0.0123;
  const auto m = sample_uniformly([&](double t, std::vector<Vec3>& x, std::vector<Vec3>& v) {
    x.clear();
    for (int k = 0; k < 165; ++k) x.emplace_back(0.0, 0.01, -0.0205 + 0.001 * k + u * t);
    v.assign(x.size(), Vec3(0.0, 0.0, u));
  });
  for (int j = 0; j < 25; ++j) {
    EXPECT_NEAR(m.drum[j], 5 * u / kLz, 1e-9) << "bin " << j;
    EXPECT_NEAR(m.lab[j], 5 * u / kLz, 1e-9) << "bin " << j;
  }
}

TEST(EulerianFlowRates, BedShiftedByLessThanABoxMovesBetweenLabBoxesOnly) {
  // Ten grains at drum heights 15.25 ... 19.75 mm (drum box 3) moving up at
  // u, the drum displaced by 2 mm: in the lab six stay in box 3 and four
  // are in box 4; the drum boxes do not see the shift.
  const double u = 0.05, shift = 0.002;
  std::vector<Vec3> x, v(10, Vec3(0.0, 0.0, u));
  for (int i = 0; i < 10; ++i) x.emplace_back(0.0, 0.01, 0.01525 + 0.0005 * i);
  const auto lab = flow_rates(FlowRateGrid{}, FlowFrame::lab, x, v, shift, 0.0);
  const auto drum = flow_rates(FlowRateGrid{}, FlowFrame::drum, x, v, shift, 0.0);
  for (int j = 0; j < 25; ++j) {
    EXPECT_NEAR(drum[j], j == 3 ? 10 * u / kLz : 0.0, 1e-12) << "bin " << j;
    EXPECT_NEAR(lab[j], j == 3 ? 6 * u / kLz : j == 4 ? 4 * u / kLz : 0.0, 1e-12) << "bin " << j;
  }
}

TEST(FlowRate, RigidBedWithTheDrumAveragesToZeroInTheSimulation) {
  // Grains at rest in the drum frame: lab v_z = z_vib' = A w cos(w t), whose
  // uniform-phase mean is zero; sampling every 7 steps (coprime to the 5000
  // steps of a period) over 4 periods must give |mean| << amplitude in the
  // lab boxes and exactly zero in the drum boxes.
  SimConfig c = quiet_config();
  c.g = 9.8;  // sets the amplitude A = Gamma g / w^2
  Simulation sim(c);
  sim.add_grains(kLight, {Vec3(0.0, 0.01, 0.0325)});
  sim.start_vibration();
  FlowRateAccumulator acc(FlowRateGrid{}, FlowFrame::lab, 0.05), drum(FlowRateGrid{}, FlowFrame::drum, 0.05);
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
    if (k % 7 == 0) {
      acc.add(sim.time(), flow_rates_now(acc, sim));
      drum.add(sim.time(), flow_rates_now(drum, sim));
    }
  }
  const auto m = acc.mean();
  EXPECT_EQ(drum.mean()[6], 0.0);
  EXPECT_LT(std::abs(m[6]), 2e-3 * amp) << "bin 6 holds the grain";
  EXPECT_EQ(acc.block_means().size(), 3u) << "blocks of 0.05 s over 0.2 s (last one open)";
  // A block is one period seen at ~714 phases; its ends cut a sample
  // interval of 7/5000 of the period, worth up to ~pi * 7/5000 = 4.4e-3.
  for (const auto& b : acc.block_means()) EXPECT_LT(std::abs(b[6]), 5e-3 * amp);
  EXPECT_NEAR(flow_rates_now(acc, sim)[6], amp * std::cos(c.omega() * sim.time()), 1e-9 * amp);
}

TEST(FlowRate, SaveRestoreRoundTrip) {
  SimConfig c = quiet_config();
  Simulation sim(c);
  sim.add_grains(kLight, {Vec3(0.0, 0.01, 0.002)});
  FlowRateAccumulator a(FlowRateGrid{}, FlowFrame::lab, 1e-4), b(FlowRateGrid{}, FlowFrame::lab, 1e-4);
  for (int k = 0; k < 50; ++k) {
    sim.step();
    a.add(sim.time(), flow_rates_now(a, sim));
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
  EXPECT_DOUBLE_EQ(Averages(c).flow_lab.block_time(), 0.2);
  EXPECT_DOUBLE_EQ(Averages(c).flow_drum.block_time(), 0.2);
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

TEST(WallMap, SumsTheSlipAndTheSlidingContacts) {
  WallMapAccumulator map(4, 2);
  map.add(0.5, {{0, 0.1, 2.0, -0.5, 0.3, true}, {1, 0.2, 1.0, 0.1, -0.1, false}});
  map.add(0.6, {{0, 0.1, 3.0, -0.5, -0.2, true}});
  const size_t k = 2 * 2 + 0;
  EXPECT_NEAR(map.sum_slip()[k], 0.3 - 0.1 - 0.2, 1e-15);
  EXPECT_EQ(map.sliding()[k], 2.0);
  EXPECT_EQ(map.sliding_signed_fn()[k], 2.0 - 3.0);  // the sticking contact's 1 N left out
  EXPECT_EQ(map.slip_count()[k], 3.0);
  // A restore without slip sums (an older checkpoint) starts them at zero;
  // with the wrong number of bins it is refused.
  WallMapAccumulator resumed(4, 2);
  resumed.restore(map.samples(), map.sum_fn(), map.sum_ftau(), map.count(), map.phase_samples());
  EXPECT_EQ(resumed.slip_count()[k], 0.0);
  EXPECT_EQ(resumed.count()[k], 3.0);
  EXPECT_THROW(resumed.restore(map.samples(), map.sum_fn(), map.sum_ftau(), map.count(), map.phase_samples(),
                               {{1.0}, {1.0}, {1.0}, {1.0}}),
               std::invalid_argument);
  resumed.restore(map.samples(), map.sum_fn(), map.sum_ftau(), map.count(), map.phase_samples(),
                  {map.sum_slip(), map.sliding(), map.sliding_signed_fn(), map.slip_count()});
  EXPECT_EQ(resumed.sliding()[k], 2.0);
  EXPECT_EQ(resumed.sliding_signed_fn()[k], -1.0);
}

// Two phase bins; grains of mass 1 and 2 kg under g = 10: the right-half
// contacts give F_tau/(m g) and -sin(theta), the left-half one is left out;
// the block closes on the first step at least 0.2 s after its first, and a restore goes on
// from the open block.
TEST(WallDrive, SumsPerPhaseBinOverTheRightHalf) {
  const std::vector<double> mass{1.0, 2.0};
  WallDriveAccumulator d(2, 0.2, 10.0);
  EXPECT_EQ(d.block_time(), 0.2);
  d.add(1.0, 0.5, {{0, 0.5, 3.0, 5.0}, {1, 1.2, 1.0, -4.0}, {0, -0.7, 1.0, 9.0}}, mass);
  d.add(1.1, 4.0, {{1, 2.0, 1.0, 20.0}}, mass);
  EXPECT_TRUE(d.blocks().empty());
  const WallDriveBlock& open = d.open_block();
  EXPECT_EQ(open.t_start, 1.0);
  EXPECT_EQ(open.t_end, 1.1);
  EXPECT_EQ(open.steps, (std::vector<double>{1.0, 1.0}));
  EXPECT_EQ(open.contacts, (std::vector<double>{2.0, 1.0}));
  EXPECT_DOUBLE_EQ(open.friction[0], 5.0 / 10.0 - 4.0 / 20.0);
  EXPECT_DOUBLE_EQ(open.friction[1], 20.0 / 20.0);
  EXPECT_DOUBLE_EQ(open.gravity[0], -std::sin(0.5) - std::sin(1.2));
  EXPECT_DOUBLE_EQ(open.gravity[1], -std::sin(2.0));

  WallDriveAccumulator copy(2, 0.2, 10.0);
  copy.restore(d.blocks(), d.open_block());
  for (auto* acc : {&d, &copy}) {
    acc->add(1.25, 0.1, {}, mass);  // >= 0.2 s after the first step: the block closes
    ASSERT_EQ(acc->blocks().size(), 1u);
    EXPECT_EQ(acc->blocks()[0].steps, (std::vector<double>{2.0, 1.0}));
    EXPECT_EQ(acc->blocks()[0].t_end, 1.25);
    EXPECT_TRUE(acc->open_block().empty());
    acc->add(1.3, 0.1, {}, mass);
    EXPECT_EQ(acc->open_block().t_start, 1.3);
  }
  EXPECT_THROW(copy.restore({}, WallDriveBlock(3)), std::invalid_argument);
  EXPECT_THROW(WallDriveAccumulator(2, 0.0, 9.8), std::invalid_argument);
  EXPECT_THROW(WallDriveAccumulator(0, 1.0, 9.8), std::invalid_argument);
}

}  // namespace
}  // namespace drumseg::sim
