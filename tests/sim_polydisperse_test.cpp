// Grains of their own size, rolling resistance and the random pour: each
// against a closed form or a conservation law.
#include "sim/initial_fill.h"
#include "sim/simulation.h"

#include <random>

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

namespace drumseg::sim {
namespace {

constexpr double kPi = std::numbers::pi;

double sphere_mass(double density, double r) { return density * 4.0 / 3.0 * kPi * r * r * r; }

// Two grains of radii r1 (light) and r2 (heavy) meet head on at relative
// speed v along x, without gravity or friction; returns the contact time
// (from the interpolated crossings of the gap through 0) and the
// restitution v_out / v_in.
struct Collision {
  double contact_time, restitution;
};
Collision head_on(double r1, double r2, double e, double v, double dt) {
  SimConfig c;
  c.g = 0.0;
  c.friction = 0.0;
  c.restitution = e;
  c.dt = dt;
  c.light.diameter_spread = c.heavy.diameter_spread = 0.3;
  Simulation sim(c);
  sim.add_grains(kLight, {Vec3(-0.0001 - r1, 0.01, 0.05)}, {r1}, {Vec3(0.5 * v, 0, 0)});
  sim.add_grains(kHeavy, {Vec3(0.0001 + r2, 0.01, 0.05)}, {r2}, {Vec3(-0.5 * v, 0, 0)});
  auto gap = [&] { return (sim.positions()[1] - sim.positions()[0]).norm() - r1 - r2; };
  double prev = gap(), t_in = -1.0, t_out = -1.0;
  for (int k = 0; k < 200000 && t_out < 0.0; ++k) {
    sim.step();
    const double g = gap();
    const double t = sim.time() - dt * g / (g - prev);  // where the gap crossed 0 in this step
    if (prev > 0.0 && g <= 0.0) t_in = t;
    if (prev <= 0.0 && g > 0.0) t_out = t;
    prev = g;
  }
  const double v_out = sim.velocities()[1].x() - sim.velocities()[0].x();
  return {t_out - t_in, v_out / v};
}

TEST(Polydisperse, HeadOnContactOfUnequalGrainsLastsTheHertzTime) {
  const SimConfig c;
  const double v = 0.5;
  for (const auto& [r1, r2] : {std::pair{0.0015, 0.0025}, {0.0024, 0.0016}}) {
    const double m_star = reduced(sphere_mass(c.light.density, r1), sphere_mass(c.heavy.density, r2));
    const double r_star = reduced(r1, r2);
    const double e_star = effective_youngs(c.light.material, c.heavy.material);
    const double t_hertz = 2.8683 * std::pow(m_star * m_star / (r_star * e_star * e_star * v), 0.2);
    const Collision elastic = head_on(r1, r2, 1.0, v, 1e-6);
    EXPECT_NEAR(elastic.contact_time, t_hertz, 0.02 * t_hertz) << r1 << " " << r2;
    EXPECT_NEAR(elastic.restitution, 1.0, 1e-3);
    // At the default time step too, and with damping, the restitution is e.
    const Collision damped = head_on(r1, r2, 0.8, v, c.dt);
    EXPECT_NEAR(damped.restitution, 0.8, 0.01 * 0.8) << r1 << " " << r2;
  }
}

// An oblique frictional collision of a small light grain and a large heavy
// one conserves linear and angular momentum (about the origin: orbital +
// spin with each grain's own 2/5 m r^2).
TEST(Polydisperse, BidisperseFrictionalCollisionConservesMomentum) {
  SimConfig c;
  c.g = 0.0;
  c.friction = 0.5;
  c.rolling_friction = 0.05;  // a torque pair of its own: it must cancel too
  c.light.diameter_spread = c.heavy.diameter_spread = 0.3;
  Simulation sim(c);
  sim.add_grains(kLight, {Vec3(-0.003, 0.01, 0.05)}, {0.0015}, {Vec3(0.3, 0.0, 0.1)});
  sim.add_grains(kHeavy, {Vec3(0.0012, 0.0105, 0.0515)}, {0.0025}, {Vec3(-0.2, 0.05, 0.0)});
  auto momenta = [&] {
    Vec3 p = Vec3::Zero(), l = Vec3::Zero();
    for (int i = 0; i < 2; ++i) {
      const double m = sim.mass()[i], r = sim.radius()[i];
      p += m * sim.velocities()[i];
      l += m * sim.positions()[i].cross(sim.velocities()[i]) + 0.4 * m * r * r * sim.angular_velocities()[i];
    }
    return std::pair{p, l};
  };
  const auto [p0, l0] = momenta();
  sim.run(3000);
  ASSERT_GT(sim.angular_velocities()[0].norm(), 1.0) << "the collision happened, with friction";
  const auto [p1, l1] = momenta();
  EXPECT_LT((p1 - p0).norm(), 1e-12 * p0.norm());
  EXPECT_LT((l1 - l0).norm(), 1e-9 * l0.norm());
}

// A dense polydisperse bed with rolling friction: grains of their own
// radius on the sites of a loose lattice, random velocities and spins.
Simulation rolling_bed(const SimConfig& c, int threads) {
  Simulation sim(c, threads);
  const DrumGeometry drum{c.drum_radius, c.drum_thickness};
  const double d = c.largest_diameter();
  auto sites = lattice_sites(drum, d, 1.02 * d);
  sites.resize(2000);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> radii(1000);
  for (double& r : radii) r = c.light.diameter / 2 * (1 + c.light.diameter_spread * u(rng));
  sim.add_grains(kLight, std::vector<Vec3>(sites.begin(), sites.begin() + 1000), radii);
  for (double& r : radii) r = c.heavy.diameter / 2 * (1 + c.heavy.diameter_spread * u(rng));
  sim.add_grains(kHeavy, std::vector<Vec3>(sites.begin() + 1000, sites.end()), radii);
  DynamicState s = sim.save();
  for (auto& v : s.v) v = Vec3(0.3 * u(rng), 0.3 * u(rng), 0.3 * u(rng));
  for (auto& w : s.w) w = Vec3(50 * u(rng), 50 * u(rng), 50 * u(rng));
  sim.restore(s);
  return sim;
}

// Its radii, masses and rolling torques go through the renumbering and a
// restore bit for bit, on one thread and on two.
TEST(Polydisperse, RestoreAfterRenumberingContinuesBitwiseWithRollingFriction) {
  SimConfig c;
  c.light.diameter_spread = c.heavy.diameter_spread = 0.1;
  c.rolling_friction = 0.05;
  for (int threads : {1, 2}) {
    Simulation a = rolling_bed(c, threads);
    a.set_sort_interval(40);
    a.run(130);
    const DynamicState mid = a.save();
    ASSERT_GE(a.sorts(), 1);
    a.run(200);
    Simulation b(c, threads);
    b.set_sort_interval(40);
    b.restore(mid);
    b.run(200);
    EXPECT_EQ(b.radius(), a.radius());
    EXPECT_EQ(b.mass(), a.mass());
    for (int i = 0; i < a.size(); ++i) {
      ASSERT_EQ(a.positions()[i], b.positions()[i]) << "threads " << threads << " grain " << i;
      ASSERT_EQ(a.angular_velocities()[i], b.angular_velocities()[i]);
    }
  }
}

// The rolling-torque law alone.
TEST(RollingFriction, TorqueOpposesTheRollingAndNeverTheTwist) {
  const Triple n{0, 0, 1};
  const double fn = 1e-3, r = 0.002, mu_r = 0.05, inv_i = 1e9, dt = 1e-5;
  EXPECT_EQ(dot(rolling_torque(n, {0, 0, 0}, fn, r, mu_r, inv_i, dt), Triple{1, 1, 1}), 0.0) << "at rest";
  const Triple twist = rolling_torque(n, {0, 0, 50}, fn, r, mu_r, inv_i, dt);
  EXPECT_EQ(dot(twist, twist), 0.0) << "a spin about the normal is not rolling";
  const Triple m = rolling_torque(n, {30, -40, 7}, fn, r, mu_r, inv_i, dt);
  EXPECT_NEAR(m.x, -mu_r * r * fn * 0.6, 1e-18);
  EXPECT_NEAR(m.y, mu_r * r * fn * 0.8, 1e-18);
  EXPECT_EQ(m.z, 0.0);
  EXPECT_EQ(dot(rolling_torque(n, {30, -40, 7}, 0.0, r, mu_r, inv_i, dt), Triple{1, 1, 1}), 0.0) << "no load";
  // A slow roll is slowed by 1/kRollingContacts of itself a step, never reversed.
  const Triple slow = rolling_torque(n, {1e-3, 0, 0}, fn, r, mu_r, inv_i, dt);
  EXPECT_NEAR(slow.x, -1e-3 / (kRollingContacts * dt * inv_i), 1e-22);
}

// A sphere rolling without slipping on the bottom of a wide drum (R = 1 m)
// decelerates under the rolling torque mu_r r m g: (m + I/r^2) a = -mu_r m g,
// a = -5/7 mu_r g, and the bottom's curvature adds g s / R; the energy
// 7/10 v0^2 = mu_r g s + g s^2 / (2R) gives where it stops.
TEST(RollingFriction, RollingSphereStopsAfterTheClosedFormDistance) {
  auto roll = [](double mu_r, double duration) {
    SimConfig c;
    c.drum_radius = 1.0;
    c.light.count = 1;
    c.heavy.count = 0;
    c.rolling_friction = mu_r;
    c.friction = c.wall_friction = 1.0;
    Simulation sim(c);
    const double r = c.light.diameter / 2, m = sphere_mass(c.light.density, r), v0 = 0.1;
    const double e_star = effective_youngs(c.light.material, c.wall);
    const double d0 = std::pow(m * c.g / (4.0 / 3.0 * e_star * std::sqrt(r)), 2.0 / 3.0);  // resting overlap
    sim.add_grains(kLight, {Vec3(0, 0.01, r - d0)});
    DynamicState s = sim.save();
    s.v[0] = Vec3(v0, 0, 0);
    s.w[0] = Vec3(0, v0 / r, 0);  // no slip at the contact point
    sim.restore(s);
    double x_max = 0.0;
    const long steps = std::lround(duration / c.dt);
    for (long k = 0; k < steps; k += 100) {
      sim.run(100);
      x_max = std::max(x_max, sim.positions()[0].x());
    }
    return std::pair{x_max, sim};
  };
  const double mu_r = 0.1, g = 9.81, R = 1.0, v0 = 0.1;
  const double s = R * (-mu_r + std::sqrt(mu_r * mu_r + 1.4 * v0 * v0 / (g * R)));
  auto [x_max, sim] = roll(mu_r, 0.4);  // it stops at 5/7 mu_r g t = v0, t = 0.14 s
  EXPECT_NEAR(x_max, s, 0.02 * s);
  // Then it creeps back down the slope g s / R: below the cap the torque
  // grows with the spin (contact.h), so it holds the weight's torque
  // m g (s/R) r at w = kRollingContacts dt g s / (0.4 R r) instead of at rest.
  const double r = 0.002, w_creep = kRollingContacts * 1e-5 * g * s / (0.4 * R * r);
  EXPECT_NEAR(sim.angular_velocities()[0].norm(), w_creep, 0.2 * w_creep) << "creeps, slowly";
  EXPECT_LT(sim.velocities()[0].norm(), 1e-4);
  // Without rolling friction the sphere rolls on, 4.5 times as far here.
  EXPECT_GT(roll(0.0, 0.4).first, 3.0 * s);
}

// A grain with several contacts: on the floor and against the front plate,
// spinning about x (in both tangent planes, without friction so that
// nothing else acts on the spin). Both contacts resist it; a cap that stops
// each contact's roll in one step would reverse the spin every step (or
// grow it with more contacts). It must decay without changing sign.
TEST(RollingFriction, ASpinResistedAtTwoContactsDecaysWithoutReversing) {
  SimConfig c;
  c.light.count = 1;
  c.heavy.count = 0;
  c.friction = c.wall_friction = c.plate_friction = 0.0;
  c.rolling_friction = 0.1;
  Simulation sim(c);
  const double r = c.light.diameter / 2;
  sim.add_grains(kLight, {Vec3(0, r - 2e-6, r - 2e-6)}, {r});
  DynamicState s = sim.save();
  s.w[0] = Vec3(0.5, 0, 0);
  sim.restore(s);
  int reversals = 0;
  double w_prev = 0.5;
  for (int k = 0; k < 3000; ++k) {
    sim.step();
    const double wx = sim.angular_velocities()[0].x();
    reversals += (wx < 0) != (w_prev < 0);
    w_prev = wx;
  }
  EXPECT_EQ(reversals, 0);
  EXPECT_LT(std::abs(w_prev), 1e-6) << "the spin has stopped";
  EXPECT_GE(w_prev, 0.0);
}

// The settled beds of two seeds share no more positions than independent
// random packings do: under 5 % of one bed's grains within 0.1 d of a grain
// of the other (the lattice fill's beds share about a fifth).
double shared_fraction(const Simulation& a, const Simulation& b, double d) {
  int close = 0;
  for (const Vec3& p : b.positions()) {
    double best = 1e9;
    for (const Vec3& q : a.positions()) best = std::min(best, (p - q).squaredNorm());
    close += best < 0.01 * d * d;
  }
  return static_cast<double>(close) / b.size();
}

TEST(PourSlow, SeedsGiveIndependentBeds) {
  SimConfig c;
  c.light.count = c.heavy.count = 300;
  auto settled = [&](unsigned long seed, FillMethod m) {
    SimConfig s = c;
    s.seed = seed;
    s.fill = m;
    Simulation sim(s);
    EXPECT_TRUE(pour_and_settle(sim).settled);
    return sim;
  };
  const Simulation a = settled(1, FillMethod::pour), b = settled(2, FillMethod::pour);
  const double poured = shared_fraction(a, b, c.light.diameter);
  EXPECT_LT(poured, 0.05);
  const Simulation la = settled(1, FillMethod::lattice), lb = settled(2, FillMethod::lattice);
  const double lattice = shared_fraction(la, lb, c.light.diameter);
  EXPECT_GT(lattice, 2 * poured) << "the measure tells the fills apart";
  // Heavy on top (the paper's initial RBNE) and every radius within the spread.
  double zl = 0, zh = 0;
  for (int i = 0; i < a.size(); ++i) {
    (a.species()[i] == kLight ? zl : zh) += a.positions()[i].z();
    EXPECT_GE(a.radius()[i], c.light.diameter / 2 * (1 - c.light.diameter_spread));
    EXPECT_LE(a.radius()[i], c.light.diameter / 2 * (1 + c.light.diameter_spread));
  }
  EXPECT_GT(zh, zl + 0.005 * c.heavy.count);
  // The packing inside the light bed: the grains' volume whose centres lie
  // in a box away from the walls and the surface, over the box's volume.
  auto packing = [](const Simulation& sim) {
    const double lo = 0.012, hi = 0.022, half_w = 0.02, y0 = 0.004, y1 = 0.016;
    double volume = 0.0;
    for (int i = 0; i < sim.size(); ++i) {
      const Vec3& x = sim.positions()[i];
      if (x.z() > lo && x.z() < hi && std::abs(x.x()) < half_w && x.y() > y0 && x.y() < y1)
        volume += 4.0 / 3.0 * kPi * std::pow(sim.radius()[i], 3);
    }
    return volume / ((hi - lo) * 2 * half_w * (y1 - y0));
  };
  const double poured_packing = packing(a), lattice_packing = packing(la);
  std::cout << "shared sites: poured " << poured << ", lattice " << lattice << "; packing poured " << poured_packing
            << ", lattice " << lattice_packing << "\n";
  // A random packing of frictional spheres settles between random loose
  // (0.55) and random close (0.64) packing.
  EXPECT_GT(poured_packing, 0.55);
  EXPECT_LT(poured_packing, 0.645);
}

}  // namespace
}  // namespace drumseg::sim
