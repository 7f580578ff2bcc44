// The integrator and the drum against exact motion: free fall, energy
// conservation of an undamped frictionless gas, collisions with the plates
// and the curved wall, lift-off from the vibrating floor at sin psi = 1/Gamma,
// bitwise determinism and checkpoint/resume.
#include "sim/simulation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <algorithm>
#include <random>

#include "sim/initial_fill.h"

namespace drumseg::sim {
namespace {

SimConfig one_grain_config() {
  SimConfig c;
  c.light.count = 1;
  c.heavy.count = 0;
  c.light.material = {1e7, 0.3};
  c.wall = {1e7, 0.3};
  return c;
}

TEST(Simulation, FreeFallIsExact) {
  SimConfig c = one_grain_config();
  Simulation sim(c);
  const Vec3 x0(0.0, 0.01, 0.05);
  sim.add_grains(kLight, {x0});
  for (int k = 1; k <= 2000; ++k) {
    sim.step();
    const double t = k * c.dt;
    ASSERT_NEAR(sim.positions()[0].z(), x0.z() - 0.5 * c.g * t * t, 1e-12) << "step " << k;
    ASSERT_NEAR(sim.velocities()[0].z(), -c.g * t, 1e-12);
  }
  EXPECT_EQ(sim.positions()[0].x(), 0.0);
}

// A grain hits a wall head-on at speed v (gravity off); returns v_out / v_in.
double wall_restitution(const Vec3& x0, const Vec3& v0, double e) {
  SimConfig c = one_grain_config();
  c.g = 0.0;
  c.restitution = e;
  c.friction = 0.0;
  Simulation sim(c);
  sim.add_grains(kLight, {x0});
  DynamicState s = sim.save();
  s.v[0] = v0;
  sim.restore(s);
  sim.run(4000);  // 40 ms: one impact at 0.5 m/s from <= 5 mm away
  return -sim.velocities()[0].dot(v0) / v0.squaredNorm();
}

TEST(Simulation, PlateAndCylinderRestitution) {
  for (double e : {0.9, 0.7}) {
    EXPECT_NEAR(wall_restitution(Vec3(0, 0.005, 0.05), Vec3(0, -0.5, 0), e), e, 0.01 * e) << "front plate";
    EXPECT_NEAR(wall_restitution(Vec3(0, 0.015, 0.05), Vec3(0, 0.5, 0), e), e, 0.01 * e) << "back plate";
    // Curved wall: radial impact at 30 degrees from the bottom.
    const double th = std::numbers::pi / 6;
    const Vec3 dir(std::sin(th), 0, -std::cos(th));
    const Vec3 x0 = Vec3(0, 0.01, 0.05) + 0.044 * dir;
    EXPECT_NEAR(wall_restitution(x0, 0.5 * dir, e), e, 0.01 * e) << "cylinder";
  }
}

TEST(Simulation, GrainGrainRestitutionInTheDrum) {
  SimConfig c = one_grain_config();
  c.g = 0.0;
  c.friction = 0.0;
  for (const auto& [sa, sb] : {std::pair{kLight, kLight}, {kHeavy, kHeavy}, {kLight, kHeavy}}) {
    Simulation sim(c);
    sim.add_grains(sa, {Vec3(-0.003, 0.01, 0.05)});
    sim.add_grains(sb, {Vec3(0.003, 0.01, 0.05)});
    DynamicState s = sim.save();
    s.v[0] = Vec3(0.25, 0, 0);
    s.v[1] = Vec3(-0.25, 0, 0);
    sim.restore(s);
    sim.run(1500);
    const double v_rel_out = sim.velocities()[1].x() - sim.velocities()[0].x();
    EXPECT_NEAR(v_rel_out / 0.5, c.restitution, 0.01 * c.restitution);
    // Momentum is conserved.
    const double p = sim.mass()[0] * sim.velocities()[0].x() + sim.mass()[1] * sim.velocities()[1].x();
    const double p0 = (sim.mass()[0] - sim.mass()[1]) * 0.25;
    EXPECT_NEAR(p, p0, 1e-12);
  }
}

// Random loose gas of n grains inside the drum with random velocities.
Simulation random_gas(SimConfig c, int n, unsigned seed, int threads = 1) {
  c.light.count = n / 2;
  c.heavy.count = n - n / 2;
  Simulation sim(c, threads);
  const DrumGeometry drum{c.drum_radius, c.drum_thickness};
  auto sites = lattice_sites(drum, c.light.diameter, 1.6 * c.light.diameter);
  std::mt19937 rng(seed);
  if (static_cast<int>(sites.size()) < n) throw std::logic_error("random_gas: not enough lattice sites");
  std::shuffle(sites.begin(), sites.end(), rng);
  sites.resize(n);
  sim.add_grains(kLight, std::vector<Vec3>(sites.begin(), sites.begin() + n / 2));
  sim.add_grains(kHeavy, std::vector<Vec3>(sites.begin() + n / 2, sites.end()));
  DynamicState s = sim.save();
  std::normal_distribution<double> gauss(0.0, 0.3);
  for (auto& v : s.v) v = Vec3(gauss(rng), gauss(rng), gauss(rng));
  for (auto& w : s.w) w = Vec3(gauss(rng), gauss(rng), gauss(rng)) * 100.0;
  sim.restore(s);
  return sim;
}

TEST(SimulationSlow, UndampedFrictionlessGasConservesEnergy) {
  SimConfig c;
  c.restitution = 1.0;
  c.friction = 0.0;
  c.light.material = c.heavy.material = c.wall = {1e7, 0.3};
  Simulation sim = random_gas(c, 200, 7);
  auto energy = [&] { return sim.kinetic_energy() + sim.elastic_energy() + sim.gravitational_energy(); };
  const double e0 = energy();
  double worst = 0.0;
  for (int k = 0; k < 100; ++k) {
    sim.run(1000);
    worst = std::max(worst, std::abs(energy() - e0) / e0);
  }
  EXPECT_LT(worst, 1e-3) << "after 1e5 steps";
  EXPECT_GT(sim.neighbors().builds(), 10) << "the gas should have moved";
}

TEST(Simulation, GrainLiftsOffTheVibratingFloorAtSinPsiEqualsOneOverGamma) {
  SimConfig c = one_grain_config();
  c.restitution = 0.5;  // settle fast
  Simulation sim(c);
  sim.add_grains(kLight, {Vec3(0, 0.01, 0.0021)});
  sim.run(20000);  // 0.2 s at rest on the bottom
  ASSERT_LT(sim.rms_speed(), 1e-4);
  sim.start_vibration();
  sim.set_record_wall_contacts(true);
  double lift_phase = -1.0;
  for (int k = 0; k < 5000 && lift_phase < 0; ++k) {
    sim.step();
    const auto contacts = sim.wall_contacts();
    // Lift-off: the floor no longer pushes (F_n <= 0 once the damping pulls).
    if (contacts.empty() || contacts[0].fn <= 0.0) lift_phase = sim.phase();
  }
  const double expected = std::asin(1.0 / c.gamma);
  ASSERT_GT(lift_phase, 0.0) << "no lift-off within 5000 steps";
  EXPECT_NEAR(lift_phase * 180 / std::numbers::pi, expected * 180 / std::numbers::pi, 2.0);
}

TEST(Simulation, WallContactSignsOnTheRightOfTheBottom) {
  // A grain pressed onto the wall at theta = 30 deg slides down towards the
  // bottom (clockwise on the right): friction on it acts counterclockwise.
  SimConfig c = one_grain_config();
  Simulation sim(c);
  const double th = std::numbers::pi / 6, rho = c.drum_radius - 0.002 + 1e-6;
  sim.add_grains(kLight, {Vec3(rho * std::sin(th), 0.01, c.drum_radius - rho * std::cos(th))});
  sim.set_record_wall_contacts(true);
  sim.run(200);
  const auto contacts = sim.wall_contacts();
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_NEAR(contacts[0].theta, th, 1e-3);
  EXPECT_GT(contacts[0].fn, 0.0);
  EXPECT_GT(contacts[0].ftau, 0.0);
}

TEST(Simulation, SameInputsGiveBitwiseIdenticalRuns) {
  SimConfig c;
  // 1200 grains: fewer than 1000 would run on one thread whatever is asked.
  for (int threads : {1, 2}) {
    Simulation a = random_gas(c, 1200, 3, threads), b = random_gas(c, 1200, 3, threads);
    a.run(1000);
    b.run(1000);
    for (int i = 0; i < a.size(); ++i) {
      ASSERT_EQ(a.positions()[i], b.positions()[i]) << "threads " << threads << " grain " << i;
      ASSERT_EQ(a.angular_velocities()[i], b.angular_velocities()[i]);
    }
  }
}

TEST(Simulation, RestoreContinuesBitwiseIdentically) {
  SimConfig c;
  Simulation a = random_gas(c, 300, 5);
  a.start_vibration();
  a.run(1500);
  const DynamicState mid = a.save();
  a.run(1500);
  Simulation b(c);
  b.restore(mid);
  b.run(1500);
  EXPECT_EQ(b.step_count(), a.step_count());
  EXPECT_EQ(b.time(), a.time());
  for (int i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.positions()[i], b.positions()[i]) << "grain " << i;
    ASSERT_EQ(a.velocities()[i], b.velocities()[i]);
  }
}

TEST(Simulation, PourAndSettleBuildsReverseBrazilNut) {
  SimConfig c;
  c.light.count = 150;
  c.heavy.count = 150;
  Simulation sim(c);
  const FillReport r = pour_and_settle(sim);
  EXPECT_EQ(sim.size(), 300);
  EXPECT_TRUE(r.settled);
  double zl = 0, zh = 0;
  for (int i = 0; i < sim.size(); ++i) (sim.species()[i] == kLight ? zl : zh) += sim.positions()[i].z();
  EXPECT_GT(zh / 150, zl / 150 + 0.005) << "heavy on top (RBNE)";
  for (const auto& x : sim.positions()) {
    EXPECT_LT(std::hypot(x.x(), x.z() - c.drum_radius), c.drum_radius - 0.0019);
    EXPECT_GT(x.y(), 0.0019);
    EXPECT_LT(x.y(), c.drum_thickness - 0.0019);
  }
}

}  // namespace
}  // namespace drumseg::sim
