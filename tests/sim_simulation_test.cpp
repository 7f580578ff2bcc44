// The integrator and the drum against exact motion: free fall, energy
// conservation of an undamped frictionless gas, collisions with the plates
// and the curved wall, lift-off from the vibrating floor at sin psi = 1/Gamma,
// bitwise determinism and checkpoint/resume.
#include "sim/simulation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <algorithm>
#include <map>
#include <random>
#include <string>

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

// Total angular momentum about the centre of mass X (orbital + spin) [kg m^2/s].
Vec3 angular_momentum(const Simulation& sim, const Vec3& X) {
  Vec3 l = Vec3::Zero();
  for (int i = 0; i < sim.size(); ++i) {
    const double m = sim.mass()[i], r = sim.radius()[i];
    l += m * (sim.positions()[i] - X).cross(sim.velocities()[i]) + 0.4 * m * r * r * sim.angular_velocities()[i];
  }
  return l;
}
Vec3 centre_of_mass(const Simulation& sim) {
  Vec3 x = Vec3::Zero();
  double m = 0.0;
  for (int i = 0; i < sim.size(); ++i) {
    x += sim.mass()[i] * sim.positions()[i];
    m += sim.mass()[i];
  }
  return x / m;
}

TEST(Simulation, ObliqueFrictionalCollisionConservesAngularMomentum) {
  // A light and a heavy grain of different sizes meet off-centre, spinning,
  // far from every wall and without gravity: friction exchanges spin and
  // orbital angular momentum, whose sum about the centre of mass is conserved
  // exactly by the velocity Verlet step when the torques act at the contact point.
  SimConfig c = one_grain_config();
  c.g = 0.0;
  c.heavy.diameter = 0.005;
  c.friction = 0.5;
  Simulation sim(c);
  sim.add_grains(kLight, {Vec3(-0.003, 0.0095, 0.05)});
  sim.add_grains(kHeavy, {Vec3(0.0015, 0.0105, 0.0515)});
  DynamicState s = sim.save();
  s.v = {Vec3(0.3, 0.02, 0.4), Vec3(-0.2, -0.01, -0.3)};
  s.w = {Vec3(20, -40, 60), Vec3(-10, 30, 5)};
  sim.restore(s);
  // Momentum is conserved; the frame is any: take the centre of mass at t = 0
  // and let it move with the total momentum.
  const double m_total = sim.mass()[0] + sim.mass()[1];
  const Vec3 p0 = sim.mass()[0] * sim.velocities()[0] + sim.mass()[1] * sim.velocities()[1];
  const Vec3 x0 = centre_of_mass(sim);
  const Vec3 l0 = angular_momentum(sim, x0);
  const Vec3 w0 = sim.angular_velocities()[0];
  bool touched = false;
  double worst = 0.0;
  for (int k = 0; k < 3000; ++k) {
    sim.step();
    touched = touched || (sim.positions()[0] - sim.positions()[1]).norm() < 0.0045;
    const Vec3 x = x0 + sim.time() * p0 / m_total;
    worst = std::max(worst, (angular_momentum(sim, x) - l0).norm() / l0.norm());
  }
  ASSERT_TRUE(touched) << "the grains should collide";
  EXPECT_GT((sim.positions()[0] - sim.positions()[1]).norm(), 0.0045) << "and part again";
  EXPECT_GT((sim.angular_velocities()[0] - w0).norm(), 20.0) << "friction should change the spins";
  EXPECT_LT(worst, 1e-10);
  EXPECT_NEAR((centre_of_mass(sim) - x0 - sim.time() * p0 / m_total).norm(), 0.0, 1e-13);
}

// A grain slides obliquely onto the front plate (g = 0, limit_damping on, so
// F_n >= 0 and the friction is mu F_n on every step of the contact). It
// slides throughout, so the friction impulse is mu J_n against the slip
// direction u^ and the slip speed falls linearly with the normal impulse J,
// u(J) = u0 - k J, k = mu (1/m + r^2/I) = 7/2 mu/m. Energy balance over the
// collision: the kinetic energy lost equals the work of the normal damping
// (all the normal kinetic energy lost: the Hertz force returns what it
// stores) plus the work of friction mu Int u dJ = mu J_n (u0 - k J_n / 2).
TEST(Simulation, FrictionalCollisionBalancesEnergy) {
  SimConfig c = one_grain_config();
  c.g = 0.0;
  c.limit_damping = 1;
  c.plate_friction = 0.2;
  c.wall_friction = 0.9;  // the rim's, not used here: the plate's own applies
  Simulation sim(c);
  sim.add_grains(kLight, {Vec3(0.0, 0.0025, 0.05)});
  DynamicState s = sim.save();
  const Vec3 v0(0.6, -0.3, 0.8);  // slip along (0.6, 0, 0.8), normal speed 0.3 into the plate y = 0
  s.v = {v0};
  sim.restore(s);
  sim.run(3000);
  const double m = sim.mass()[0], r = sim.radius()[0], inertia = 0.4 * m * r * r, mu = 0.2;
  const Vec3 v = sim.velocities()[0], w = sim.angular_velocities()[0];
  ASSERT_GT(v.y(), 0.2) << "the grain should have bounced off the plate";
  const double j_n = m * (v.y() - v0.y());
  const Vec3 n(0, 1, 0), u_hat = Vec3(0.6, 0, 0.8).normalized();
  const double u0 = 1.0, k = mu * (1 / m + r * r / inertia);
  ASSERT_GT(u0 - k * j_n, 0.0) << "the premise: sliding throughout";
  // The impulses: friction mu J_n against u^, its moment about the centre r mu J_n n x u^.
  EXPECT_NEAR((v - (v0 - mu * j_n / m * u_hat + (v.y() - v0.y()) * n)).norm(), 0.0, 1e-9 * u0);
  EXPECT_NEAR((w - r * mu * j_n / inertia * n.cross(u_hat)).norm(), 0.0, 1e-9 * u0 / r);
  const double ke0 = 0.5 * m * v0.squaredNorm();
  const double lost = ke0 - sim.kinetic_energy();
  const double damping = 0.5 * m * (v0.y() * v0.y() - v.y() * v.y());
  const double friction = mu * j_n * (u0 - 0.5 * k * j_n);
  EXPECT_GT(friction, damping) << "a frictional collision";
  EXPECT_NEAR(lost, damping + friction, 1e-6 * lost);
  EXPECT_EQ(sim.elastic_energy(), 0.0) << "the contact is over";
}

// The tangential mode of a contact oscillates sqrt(7/2 S_t/S_n) = sqrt(14)
// times faster than the normal one with the paper's S_t (the time-step check
// of config.h relies on it): a grain resting on the floor, undamped and
// without sliding, perturbed in each direction.
TEST(Simulation, TangentialModeIsSqrt14TimesFasterThanTheNormalOne) {
  auto period = [](const Vec3& v0, bool tangential) {
    SimConfig c = one_grain_config();
    c.tangential = TangentialStiffness::paper;
    c.restitution = 1.0;
    c.friction = c.wall_friction = 10.0;
    c.dt = 1e-6;
    Simulation sim(c);
    const double r = 0.002, m = c.light.density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
    const double e_star = effective_youngs(c.light.material, c.wall);
    const double d0 = std::pow(m * c.g / (4.0 / 3.0 * e_star * std::sqrt(r)), 2.0 / 3.0);  // static overlap
    sim.add_grains(kLight, {Vec3(0, 0.01, r - d0)});
    DynamicState s = sim.save();
    s.v = {v0};
    sim.restore(s);
    // Slip of the contact point (tangential) or the normal velocity: zero crossings.
    std::vector<double> crossings;
    double prev = 0.0;
    for (int k = 0; k < 20000 && crossings.size() < 11; ++k) {
      sim.step();
      const double q = tangential ? sim.velocities()[0].x() - r * sim.angular_velocities()[0].y()
                                  : sim.velocities()[0].z();
      if (k > 0 && (q > 0) != (prev > 0)) crossings.push_back(sim.time() - c.dt * q / (q - prev));
      prev = q;
    }
    EXPECT_EQ(crossings.size(), 11u);
    return (crossings.back() - crossings.front()) / 5.0;
  };
  const double t_n = period(Vec3(0, 0, 1e-4), false);
  const double t_t = period(Vec3(1e-4, 0, 0), true);
  EXPECT_NEAR(t_n / t_t, std::sqrt(14.0), 0.01 * std::sqrt(14.0));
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

TEST(Simulation, AGrainThrownAlongTheBottomSlidesThenRolls) {
  // Thrown at +x (counterclockwise at the bottom) without spin, a sphere
  // slides with friction mu m g against its slip until it rolls, after
  // 2 v0 / (7 mu g) (0.015 s here); then its contact point is still.
  SimConfig c = one_grain_config();
  c.restitution = 0.5;
  c.rolling_friction = 0.0;
  Simulation sim(c);
  const double v0 = 0.2, mu = c.grain_wall_friction();
  sim.add_grains(kLight, {Vec3(0.0, 0.01, 0.002 - 1e-6)}, {}, {Vec3(v0, 0.0, 0.0)});
  sim.set_record_wall_contacts(true);
  sim.run(300);  // 3 ms: the tangential spring has reached its cap
  auto contacts = sim.wall_contacts();
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_TRUE(contacts[0].sliding);
  EXPECT_GT(contacts[0].slip, 0.5 * v0);
  EXPECT_NEAR(contacts[0].ftau, -mu * contacts[0].fn, 1e-9 * contacts[0].fn);
  sim.run(3000);  // 33 ms: rolling
  contacts = sim.wall_contacts();
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_FALSE(contacts[0].sliding);
  EXPECT_LT(std::abs(contacts[0].slip), 0.01 * v0);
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

// n grains on the lowest sites of a tight lattice (gaps of 5 % of d), with
// random velocities: a dense bed where most grains collide at once.
Simulation dense_bed(const SimConfig& c, int n, unsigned seed, int threads) {
  Simulation sim(c, threads);
  const DrumGeometry drum{c.drum_radius, c.drum_thickness};
  auto sites = lattice_sites(drum, c.light.diameter, 1.05 * c.light.diameter);
  sites.resize(n);
  sim.add_grains(kLight, std::vector<Vec3>(sites.begin(), sites.begin() + n / 2));
  sim.add_grains(kHeavy, std::vector<Vec3>(sites.begin() + n / 2, sites.end()));
  DynamicState s = sim.save();
  std::mt19937 rng(seed);
  std::normal_distribution<double> gauss(0.0, 0.3);
  for (auto& v : s.v) v = Vec3(gauss(rng), gauss(rng), gauss(rng));
  sim.restore(s);
  return sim;
}

TEST(Simulation, ThreadsChangeOnlyTheSummationOrder) {
  // Two and three threads split the pairs into slabs and add in another
  // order: over 300 steps of a dense bed the grains stay within rounding of
  // the serial run (a lost or doubled pair force would move a grain by
  // ~1e-7 m within one contact).
  SimConfig c;
  Simulation one = dense_bed(c, 2000, 11, 1);
  one.run(300);
  long contacts = 0;
  for (int i = 0; i < one.size(); ++i)
    for (int k = one.neighbors().row_begin(i); k < one.neighbors().row_end(i); ++k)
      contacts += one.neighbors().spring(k) != Vec3::Zero();
  ASSERT_GT(contacts, 1000) << "the bed should be colliding";
  for (int threads : {2, 3}) {
    Simulation many = dense_bed(c, 2000, 11, threads);
    many.run(300);
    ASSERT_GT(many.neighbors().builds(), 1);
    double worst = 0.0;
    for (int i = 0; i < one.size(); ++i)
      worst = std::max(worst, (one.positions()[i] - many.positions()[i]).norm());
    EXPECT_LT(worst, 1e-12) << threads << " threads";
    EXPECT_NE(worst, 0.0) << threads << " threads: no reordering at all? (then this test checks nothing)";
  }
}

// The team that runs a chunk changes nothing: a two-thread simulation run
// by one thread throughout, by two, or by either chunk by chunk (as the
// chooser does beside a busy process) gives the same bits, walls, list
// rebuilds and renumberings included; so does a split of the grain passes
// far from even.
TEST(Simulation, TheTeamOfAChunkChangesNoBit) {
  SimConfig c;
  c.light.count = c.heavy.count = 1000;
  Simulation two = dense_bed(c, 2000, 11, 2), one = dense_bed(c, 2000, 11, 2), mixed = dense_bed(c, 2000, 11, 2);
  two.set_team(2);
  one.set_team(1);
  one.restore(one.save());  // the setting outlives a restore
  for (Simulation* s : {&two, &one}) s->run(300);
  EXPECT_EQ(one.team_chooser().full_seconds_per_step(), 0.0) << "a fixed team is not timed";
  EXPECT_EQ(one.team_chooser().single_seconds_per_step(), 0.0);
  for (int k = 0; k < 10; ++k) {
    mixed.set_team(1 + k % 2);
    mixed.run(30);
  }
  ASSERT_GT(two.neighbors().builds(), 1);
  // The grain passes split two to one instead of evenly: the same bits.
  Simulation skewed = dense_bed(c, 2000, 11, 2);
  PassSplit split;
  for (int k = 0; k < 30; ++k) split.add(2, {1.0, 100.0}, {PassSplit::kRebalanceGrainSteps, PassSplit::kRebalanceGrainSteps});
  ASSERT_NEAR(split.share(0, 2), 2.0 / 3.0, 1e-6);
  skewed.set_pass_split(split);
  skewed.set_team(2);
  skewed.run(300);
  ASSERT_NEAR(skewed.pass_split().share(0, 2), 2.0 / 3.0, 0.2) << "the run went on a split off even";
  for (int i = 0; i < two.size(); ++i) {
    ASSERT_EQ(two.positions()[i], skewed.positions()[i]) << "grain " << i;
    ASSERT_EQ(two.velocities()[i], skewed.velocities()[i]) << "grain " << i;
    ASSERT_EQ(two.positions()[i], one.positions()[i]) << "grain " << i;
    ASSERT_EQ(two.velocities()[i], one.velocities()[i]) << "grain " << i;
    ASSERT_EQ(two.angular_velocities()[i], one.angular_velocities()[i]) << "grain " << i;
    ASSERT_EQ(two.positions()[i], mixed.positions()[i]) << "grain " << i;
    ASSERT_EQ(two.angular_velocities()[i], mixed.angular_velocities()[i]) << "grain " << i;
  }
}

// The pair loop against a direct sum over all pairs. A jittered lattice at
// the contact distance (about half of the listed pairs touch) in a random
// order, with random velocities and spins; the set-up evaluation of
// start_vibration (springs zero, no time step) gives each grain gravity and
// the contact law over every touching pair, its torque -l n x F_t. On one
// thread (one slab, the rows in one run of batches) and on two (four slabs,
// the rows of a slab scattered over the numbering).
// The batch's gather, law and scatter against the direct sum of the contact
// law over every touching pair, with and without rolling friction (its
// torque pair from contact.h's rolling_torque, capped for one step).
class PairForces : public ::testing::TestWithParam<double> {};

TEST_P(PairForces, EqualTheContactLawOverEveryTouchingPair) {
  SimConfig c;
  c.rolling_friction = GetParam();
  c.drum_radius = 0.08;  // every grain far from the walls
  const double a = c.light.diameter;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> jitter(-0.04 * a, 0.04 * a), speed(-0.2, 0.2), spin(-20.0, 20.0);
  std::vector<Vec3> sites;
  for (int ix = 0; ix < 20; ++ix)
    for (int iy = 0; iy < 4; ++iy)
      for (int iz = 0; iz < 16; ++iz)
        sites.emplace_back((ix - 9.5) * a + jitter(rng), 0.5 * c.drum_thickness + (iy - 1.5) * a + jitter(rng),
                           c.drum_radius + (iz - 7.5) * a + jitter(rng));
  std::shuffle(sites.begin(), sites.end(), rng);
  const int n = static_cast<int>(sites.size());
  std::vector<Vec3> v(n), w(n);
  for (int i = 0; i < n; ++i) v[i] = Vec3(speed(rng), speed(rng), speed(rng)), w[i] = Vec3(spin(rng), spin(rng), spin(rng));

  // The direct sum.
  const std::array<const SpeciesConfig*, 2> sp{&c.light, &c.heavy};
  auto species_of = [&](int i) { return i < n / 2 ? 0 : 1; };
  auto mass = [](const SpeciesConfig& s) {
    const double r = s.diameter / 2.0;
    return s.density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  };
  std::vector<Vec3> f(n), torque(n, Vec3::Zero());
  for (int i = 0; i < n; ++i) f[i] = Vec3(0.0, 0.0, -c.g * mass(*sp[species_of(i)]));
  int touching = 0;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const SpeciesConfig &si = *sp[species_of(i)], &sj = *sp[species_of(j)];
      const double ri = si.diameter / 2.0, rj = sj.diameter / 2.0;
      const Vec3 d = sites[i] - sites[j];
      const double dist = d.norm(), overlap = ri + rj - dist;
      if (overlap <= 0.0) continue;
      ++touching;
      const Vec3 nrm = d / dist;
      const double li = ri - overlap / 2.0, lj = rj - overlap / 2.0;
      const Vec3 v_rel = v[i] - v[j] - (li * w[i] + lj * w[j]).cross(nrm);
      const PairConstants pc = pair_constants(si.material, ri, mass(si), sj.material, rj, mass(sj),
                                              c.restitution, c.friction, c.tangential, c.limit_damping != 0);
      Vec3 spring = Vec3::Zero();
      const ContactForce cf = hertz_contact(nrm, overlap, v_rel, pc, 0.0, spring);
      f[i] += cf.force;
      f[j] -= cf.force;
      torque[i] -= li * nrm.cross(cf.tangential);
      torque[j] -= lj * nrm.cross(cf.tangential);
      const Vec3 w_rel = w[i] - w[j];
      const double inv_inertia = 1.0 / (0.4 * mass(si) * ri * ri) + 1.0 / (0.4 * mass(sj) * rj * rj);
      const Triple roll = rolling_torque({nrm.x(), nrm.y(), nrm.z()}, {w_rel.x(), w_rel.y(), w_rel.z()}, cf.normal,
                                         ri * rj / (ri + rj), c.rolling_friction, inv_inertia, c.dt);
      torque[i] += Vec3(roll.x, roll.y, roll.z);
      torque[j] -= Vec3(roll.x, roll.y, roll.z);
    }
  ASSERT_GT(touching, 1000);

  for (int threads : {1, 2}) {
    Simulation sim(c, threads);
    sim.add_grains(kLight, std::vector<Vec3>(sites.begin(), sites.begin() + n / 2));
    sim.add_grains(kHeavy, std::vector<Vec3>(sites.begin() + n / 2, sites.end()));
    DynamicState s = sim.save();
    s.v = v;
    s.w = w;
    sim.restore(s);
    sim.start_vibration();
    EXPECT_GT(sim.neighbors().size(), 3 * touching / 2) << "too few listed pairs that do not touch";
    const DynamicState e = sim.save();
    double f_max = 0.0, t_max = 0.0, f_err = 0.0, t_err = 0.0;
    for (int i = 0; i < n; ++i) {
      f_max = std::max(f_max, f[i].norm()), t_max = std::max(t_max, torque[i].norm());
      f_err = std::max(f_err, (e.f[i] - f[i]).norm()), t_err = std::max(t_err, (e.torque[i] - torque[i]).norm());
    }
    EXPECT_LT(f_err, 1e-12 * f_max) << threads << " threads";
    EXPECT_LT(t_err, 1e-12 * t_max) << threads << " threads";
  }
}
INSTANTIATE_TEST_SUITE_P(Simulation, PairForces, ::testing::Values(0.0, 0.05));

// run(k) takes its k steps in one parallel region; it must be the same as k
// single steps to the last bit: in the clock (at rest it is a sum of dt's),
// the list rebuilds and renumberings inside the run, and on any thread count.
TEST(Simulation, ARunOfStepsEqualsAsManySingleSteps) {
  SimConfig c;
  for (const bool vibrating : {false, true})
    for (int threads : {1, 2, 3}) {
      Simulation runs = dense_bed(c, 2000, 31, threads), steps = dense_bed(c, 2000, 31, threads);
      for (Simulation* s : {&runs, &steps}) {
        s->set_sort_interval(40);
        if (vibrating) s->start_vibration();
      }
      for (long k : {1, 7, 93, 199}) runs.run(k);
      for (int k = 0; k < 300; ++k) steps.step();
      const std::string what = (vibrating ? "vibrating, " : "at rest, ") + std::to_string(threads) + " threads";
      ASSERT_GT(runs.neighbors().builds(), 2) << what;
      ASSERT_GT(runs.sorts(), 2) << what;
      EXPECT_EQ(runs.neighbors().builds(), steps.neighbors().builds()) << what;
      EXPECT_EQ(runs.sorts(), steps.sorts()) << what;
      EXPECT_EQ(runs.step_count(), steps.step_count()) << what;
      EXPECT_EQ(runs.time(), steps.time()) << what;
      for (int i = 0; i < runs.size(); ++i) {
        ASSERT_EQ(runs.positions()[i], steps.positions()[i]) << what << ", grain " << i;
        ASSERT_EQ(runs.velocities()[i], steps.velocities()[i]) << what << ", grain " << i;
        ASSERT_EQ(runs.angular_velocities()[i], steps.angular_velocities()[i]) << what << ", grain " << i;
        ASSERT_EQ(runs.forces()[i], steps.forces()[i]) << what << ", grain " << i;
      }
    }
}

TEST(Simulation, RestoreOnAnotherThreadCountRebuildsTheList) {
  SimConfig c;
  Simulation a = random_gas(c, 1200, 4, 2);
  a.run(200);
  Simulation b(c, 1), ref(c, 1);
  b.restore(a.save());
  ref.restore(a.save());
  b.run(100);
  ref.run(100);
  for (int i = 0; i < b.size(); ++i) ASSERT_EQ(b.positions()[i], ref.positions()[i]);
  EXPECT_GE(b.neighbors().builds(), 1);
  Simulation c2(c, 2);
  c2.restore(a.save());
  a.run(100);
  c2.run(100);
  for (int i = 0; i < a.size(); ++i) ASSERT_EQ(a.positions()[i], c2.positions()[i]) << "grain " << i;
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

// The inner renumbering of the grains changes only the summation order: over
// 300 steps of a dense bed renumbered every 50 steps, every grain (by its
// own index) stays within rounding of the run that is never renumbered, and
// the per-grain arrays and wall contacts come out in the grains' order.
TEST(Simulation, RenumberingIsInvisibleOutside) {
  SimConfig c;
  for (int threads : {1, 2}) {
    Simulation plain = dense_bed(c, 2000, 21, threads), sorted = dense_bed(c, 2000, 21, threads);
    plain.set_sort_interval(0);
    sorted.set_sort_interval(50);
    plain.set_record_wall_contacts(true);
    sorted.set_record_wall_contacts(true);
    plain.run(300);
    sorted.run(300);
    EXPECT_EQ(plain.sorts(), 0);
    ASSERT_GE(sorted.sorts(), 2) << "renumbered at rebuilds 50 steps apart";
    EXPECT_EQ(sorted.species(), plain.species());
    EXPECT_EQ(sorted.mass(), plain.mass());
    double worst = 0.0, worst_v = 0.0;
    for (int i = 0; i < plain.size(); ++i) {
      worst = std::max(worst, (plain.positions()[i] - sorted.positions()[i]).norm());
      worst_v = std::max(worst_v, (plain.velocities()[i] - sorted.velocities()[i]).norm());
    }
    EXPECT_LT(worst, 1e-12) << threads << " threads";
    EXPECT_LT(worst_v, 1e-9) << threads << " threads";
    EXPECT_NEAR(sorted.kinetic_energy(), plain.kinetic_energy(), 1e-9 * plain.kinetic_energy());
    const auto wp = plain.wall_contacts(), ws = sorted.wall_contacts();
    ASSERT_EQ(ws.size(), wp.size());
    ASSERT_GT(ws.size(), 10u);
    for (size_t q = 0; q < ws.size(); ++q) {
      EXPECT_EQ(ws[q].grain, wp[q].grain);
      EXPECT_NEAR(ws[q].fn, wp[q].fn, 1e-9 * std::abs(wp[q].fn) + 1e-12);
    }
    // The saved state is in the grains' order too; its neighbour list in the same numbering.
    const DynamicState s = sorted.save(), p = plain.save();
    EXPECT_FALSE(s.order.empty());
    EXPECT_TRUE(p.order.empty());
    EXPECT_EQ(s.species, p.species);
    for (size_t i = 0; i < s.x.size(); ++i) ASSERT_LT((s.x[i] - p.x[i]).norm(), 1e-12);
  }
}

// The steps restart at zero with the vibration; the renumbering counts from
// there too, and from a state whose last renumbering lies "after" its step
// (saved by a build that did not restart it).
TEST(Simulation, RenumberingGoesOnAfterTheVibrationStarts) {
  SimConfig c;
  Simulation a = dense_bed(c, 2000, 24, 1);
  a.set_sort_interval(40);
  a.run(400);  // the settling: renumbered near step 400
  const long settled = a.sorts();
  ASSERT_GE(settled, 1);
  a.start_vibration();
  a.run(300);
  EXPECT_GE(a.sorts(), settled + 1) << "renumbered in the first 300 steps of the vibration";

  DynamicState s = a.save();
  s.sorted_step = s.step + 1000000;
  Simulation b(c, 1);
  b.set_sort_interval(40);
  b.restore(s);
  b.run(300);
  EXPECT_GE(b.sorts(), 1) << "a renumbering recorded after the state's step does not stop it";
}

TEST(Simulation, RestoreAfterRenumberingContinuesBitwise) {
  SimConfig c;
  for (int threads : {1, 2}) {
    Simulation a = dense_bed(c, 2000, 22, threads);
    a.set_sort_interval(40);
    a.run(130);
    const DynamicState mid = a.save();
    ASSERT_GE(a.sorts(), 1);
    ASSERT_FALSE(mid.order.empty());
    a.run(200);
    Simulation b(c, threads);
    b.set_sort_interval(40);
    b.restore(mid);
    b.run(200);
    EXPECT_GE(b.sorts(), 1) << "renumbered again after the restore";
    for (int i = 0; i < a.size(); ++i) {
      ASSERT_EQ(a.positions()[i], b.positions()[i]) << "threads " << threads << " grain " << i;
      ASSERT_EQ(a.velocities()[i], b.velocities()[i]);
      ASSERT_EQ(a.angular_velocities()[i], b.angular_velocities()[i]);
    }
  }
  // A state whose order is not a permutation is refused.
  Simulation a = dense_bed(c, 1200, 23, 1);
  DynamicState s = a.save();
  s.order.assign(s.x.size(), 0);
  EXPECT_THROW(a.restore(s), std::invalid_argument);
}

// Every non-zero tangential spring of a state, by contact: (i, j) for a grain
// pair, (i, -1 - wall) for a grain on a wall.
std::map<std::pair<int, int>, Vec3> springs_of(const DynamicState& s) {
  std::map<std::pair<int, int>, Vec3> out;
  const auto& nb = s.neighbors;
  for (int i = 0; i + 1 < static_cast<int>(nb.offset.size()); ++i)
    for (int k = nb.offset[i]; k < nb.offset[i + 1]; ++k)
      if (nb.spring[k] != Vec3::Zero()) out[{i, nb.partner[k]}] = nb.spring[k];
  for (size_t q = 0; q < s.wall_spring.size(); ++q)
    if (s.wall_spring[q] != Vec3::Zero()) out[{static_cast<int>(q / 3), -1 - static_cast<int>(q % 3)}] = s.wall_spring[q];
  return out;
}

TEST(Simulation, SetUpEvaluationsLeaveTheTangentialSpringsAsTheyAre) {
  // Grain 0 slides on the floor, grain 1 leans on it obliquely, grain 2
  // slides down the front plate: three springs loaded by tangential motion.
  SimConfig c = one_grain_config();
  const double r = 0.002;
  Simulation sim(c);
  const Vec3 a(0.0, 0.01, r - 1e-6);
  const Vec3 b = a + (2 * r - 1e-6) * Vec3(std::sin(1.0), 0, std::cos(1.0));
  sim.add_grains(kLight, {a, b, Vec3(0.02, r - 1e-6, 0.012)});
  DynamicState s = sim.save();
  s.v = {Vec3(0.05, 0.02, 0), Vec3(-0.05, 0, 0), Vec3(0, 0, -0.1)};
  s.w = {Vec3(0, 10, 0), Vec3(0, 0, 5), Vec3(3, 0, 0)};
  sim.restore(s);
  sim.run(5);
  const auto before = springs_of(sim.save());
  ASSERT_EQ(before.size(), 3u) << "grain-floor, grain-grain, grain-plate";
  ASSERT_TRUE(before.count({0, 1}) && before.count({0, -1 - kCylinder}) && before.count({2, -1 - kFrontPlate}));

  // No time passes in start_vibration or add_grains: no spring may move.
  sim.start_vibration();
  EXPECT_EQ(springs_of(sim.save()), before) << "start_vibration";
  sim.add_grains(kHeavy, {Vec3(-0.02, 0.01, 0.05)});  // far from the others
  EXPECT_EQ(springs_of(sim.save()), before) << "add_grains";
  // The next step does advance them.
  sim.step();
  EXPECT_NE(springs_of(sim.save()).at({0, 1}), before.at({0, 1}));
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
  for (int i = 0; i < sim.size(); ++i) {  // inside the walls, up to 0.1 mm of overlap
    const Vec3& x = sim.positions()[i];
    const double r = sim.radius()[i] - 1e-4;
    EXPECT_LT(std::hypot(x.x(), x.z() - c.drum_radius), c.drum_radius - r);
    EXPECT_GT(x.y(), r);
    EXPECT_LT(x.y(), c.drum_thickness - r);
  }
}

}  // namespace
}  // namespace drumseg::sim
