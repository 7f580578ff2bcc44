// Contact law (Eqs. 1-2) against closed forms: Hertz force, restitution and
// contact time of head-on collisions, symmetry, rotation invariance, the
// Coulomb cap and a sphere sliding into rolling on a flat wall.
#include "sim/contact.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace drumseg::sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = std::numbers::pi;

double sphere_mass(double density, double r) { return density * 4.0 / 3.0 * kPi * r * r * r; }

TEST(Contact, BetaFromRestitution) {
  EXPECT_DOUBLE_EQ(beta_from_restitution(1.0), 0.0);
  const double e = 0.9, l = std::log(e);
  EXPECT_NEAR(beta_from_restitution(e), l / std::sqrt(l * l + kPi * kPi), 1e-15);
  EXPECT_NEAR(beta_from_restitution(e), -0.0335184491, 1e-10);  // ln 0.9 / sqrt(ln² 0.9 + pi²)
  EXPECT_LT(beta_from_restitution(0.5), 0.0);
  EXPECT_THROW(beta_from_restitution(0.0), std::invalid_argument);
  EXPECT_THROW(beta_from_restitution(1.01), std::invalid_argument);
}

TEST(Contact, HertzForceMatchesClosedForm) {
  const Material glass{1e7, 0.22}, steel{2e7, 0.3};
  const double ri = 0.002, rj = 0.003;
  const PairConstants c = pair_constants(glass, ri, 1e-4, steel, rj, 2e-4, 0.9, 0.3, TangentialStiffness::paper);
  const double e_star = 1.0 / ((1 - 0.22 * 0.22) / 1e7 + (1 - 0.09) / 2e7);
  const double r_star = ri * rj / (ri + rj);
  for (double d : {1e-6, 1e-5, 4e-5}) {
    Vec3 spring = Vec3::Zero();
    const Vec3 n(0, 0, 1);
    const ContactForce f = hertz_contact(n, d, Vec3::Zero(), c, 1e-5, spring);
    const double expected = 4.0 / 3.0 * e_star * std::sqrt(r_star) * std::pow(d, 1.5);
    EXPECT_NEAR(f.normal, expected, 1e-12 * expected);
    EXPECT_NEAR(f.force.z(), expected, 1e-12 * expected);
    EXPECT_EQ(f.force.x(), 0.0);
  }
}

// Eq. 1's normal damping 2 sqrt(5/6) |beta| sqrt(S_n m*) V_n and Eq. 2's
// tangential one with S_t = 8 G* sqrt(R* d_n) (Mindlin), from the materials.
// With dt = 0 the spring stays zero and mu is large, so F_t is the damping alone.
TEST(Contact, DampingForcesMatchEqs1And2) {
  const Material glass{1e7, 0.22}, steel{2e7, 0.3};
  const double ri = 0.002, rj = 0.003, mi = 1e-4, mj = 3e-4;
  const PairConstants c = pair_constants(glass, ri, mi, steel, rj, mj, 0.9, 10.0, TangentialStiffness::mindlin);
  const double e_star = 1.0 / ((1 - 0.22 * 0.22) / 1e7 + (1 - 0.09) / 2e7);
  const double g_star = 1.0 / (2 * (2 - 0.22) * 1.22 / 1e7 + 2 * (2 - 0.3) * 1.3 / 2e7);
  const double r_star = ri * rj / (ri + rj), m_star = mi * mj / (mi + mj);
  const double beta = std::abs(std::log(0.9)) / std::sqrt(std::log(0.9) * std::log(0.9) + kPi * kPi);
  const double vn = -0.3, vt = 0.2;
  for (double d : {1e-7, 1e-5, 4e-5}) {
    Vec3 spring = Vec3::Zero();
    const ContactForce f = hertz_contact(Vec3(0, 0, 1), d, Vec3(vt, 0, vn), c, 0.0, spring);
    const double s_n = 2 * e_star * std::sqrt(r_star * d), s_t = 8 * g_star * std::sqrt(r_star * d);
    const double fn = 4.0 / 3.0 * e_star * std::sqrt(r_star) * std::pow(d, 1.5) -
                      2 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(s_n * m_star) * vn;
    const double ft = -2 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(s_t * m_star) * vt;
    EXPECT_NEAR(f.normal, fn, 1e-12 * std::abs(fn)) << d;
    EXPECT_NEAR(f.tangential.x(), ft, 1e-12 * std::abs(ft)) << d;
    EXPECT_EQ(spring, Vec3::Zero());
  }
}

TEST(Contact, WallIsInfiniteMassAndRadius) {
  const Material m{1e7, 0.3};
  const double r = 0.002, mass = 8e-5;
  const PairConstants wall = pair_constants(m, r, mass, m, kInf, kInf, 0.9, 0.28, TangentialStiffness::paper);
  const double e_star = 1.0 / (2 * (1 - 0.09) / 1e7);
  EXPECT_NEAR(wall.hertz, 4.0 / 3.0 * e_star * std::sqrt(r), 1e-9);
  // -2 sqrt(5/6) beta sqrt(m*) with beta(0.9) = -0.0335184 and m* = m against the wall's infinite mass.
  EXPECT_NEAR(wall.damping, 5.4735398e-4, 1e-11);
}

TEST(Contact, MindlinUsesShearModulus) {
  const Material m{1e7, 0.3};
  const PairConstants p = pair_constants(m, 0.002, 1e-4, m, 0.002, 1e-4, 0.9, 0.28, TangentialStiffness::paper);
  const PairConstants q = pair_constants(m, 0.002, 1e-4, m, 0.002, 1e-4, 0.9, 0.28, TangentialStiffness::mindlin);
  const double e_star = 1e7 / (2 * (1 - 0.09));
  const double g_star = 1e7 / (4 * (2 - 0.3) * (1 + 0.3));
  EXPECT_NEAR(p.st_coeff / p.sn_coeff, 4.0, 1e-12);
  EXPECT_NEAR(q.st_coeff / q.sn_coeff, 4.0 * g_star / e_star, 1e-12);
}

// Two grains (or a grain and a wall, mass_j = inf) approaching head-on at
// speed v, integrated with velocity Verlet at dt. Returns the restitution
// and the number of steps in contact.
struct Collision {
  double e;
  int steps;
  double min_fn;  // smallest F_n while the surfaces overlap
};
Collision head_on(double density_i, double density_j, bool wall, double e, double v, double dt,
                  bool limit_damping = false) {
  const Material m{1e7, 0.3};
  const double r = 0.002;
  const double mi = sphere_mass(density_i, r);
  const double mj = wall ? kInf : sphere_mass(density_j, r);
  const PairConstants c =
      pair_constants(m, r, mi, m, wall ? kInf : r, mj, e, 0.0, TangentialStiffness::paper, limit_damping);
  // Relative coordinate: gap s = distance - (ri + rj); reduced mass m*.
  const double m_star = wall ? mi : mi * mj / (mi + mj);
  double s = 1e-7, u = -v;  // u = ds/dt
  Vec3 spring = Vec3::Zero();
  auto force = [&](double gap, double rate) {
    if (gap >= 0.0) return 0.0;
    return hertz_contact(Vec3(0, 0, 1), -gap, Vec3(0, 0, rate), c, dt, spring).normal;
  };
  double f = force(s, u);
  int steps = 0;
  double min_fn = kInf;
  for (int k = 0; k < 100000 && !(s > 0.0 && steps > 0); ++k) {
    u += 0.5 * dt * f / m_star;
    s += dt * u;
    f = force(s, u);
    u += 0.5 * dt * f / m_star;
    if (s < 0.0) {
      ++steps;
      min_fn = std::min(min_fn, f);
    }
  }
  return {u / v, steps, min_fn};
}

TEST(Contact, HeadOnRestitutionMatchesE) {
  for (double e : {0.5, 0.8, 0.9, 0.95}) {
    EXPECT_NEAR(head_on(2500, 2500, false, e, 0.5, 1e-6).e, e, 0.01 * e) << "glass-glass e=" << e;
    EXPECT_NEAR(head_on(7900, 7900, false, e, 0.5, 1e-6).e, e, 0.01 * e) << "steel-steel e=" << e;
    EXPECT_NEAR(head_on(2500, 7900, false, e, 0.5, 1e-6).e, e, 0.01 * e) << "glass-steel e=" << e;
    EXPECT_NEAR(head_on(2500, 0, true, e, 0.5, 1e-6).e, e, 0.01 * e) << "glass-wall e=" << e;
  }
}

TEST(Contact, ContactTimeMatchesHertz) {
  // Elastic Hertz duration 2.8683 (m*^2 / (R* E*^2 v))^{1/5}; e -> 1.
  const double v = 0.5, dt = 1e-7, e_star = 1e7 / (2 * (1 - 0.09));
  auto hertz_time = [&](double m_star, double r_star) {
    return 2.8683 * std::pow(m_star * m_star / (r_star * e_star * e_star * v), 0.2);
  };
  const double mg = sphere_mass(2500, 0.002), ms = sphere_mass(7900, 0.002);
  EXPECT_NEAR(head_on(2500, 2500, false, 0.999, v, dt).steps * dt, hertz_time(mg / 2, 0.001), 0.03 * hertz_time(mg / 2, 0.001));
  EXPECT_NEAR(head_on(7900, 7900, false, 0.999, v, dt).steps * dt, hertz_time(ms / 2, 0.001), 0.03 * hertz_time(ms / 2, 0.001));
  const double gw = hertz_time(mg, 0.002);
  EXPECT_NEAR(head_on(2500, 0, true, 0.999, v, dt).steps * dt, gw, 0.03 * gw);
}

TEST(Contact, StepsAgreeWithPeers) {
  // ../shared/reference/peers.md: LIGGGHTS and corrected LAMMPS give 48, 75
  // and 55 steps at dt = 1e-5 s, e = 0.9, v = 0.5 m/s, E = 1e7, nu = 0.3.
  EXPECT_NEAR(head_on(2500, 2500, false, 0.9, 0.5, 1e-5).steps, 48, 1);
  EXPECT_NEAR(head_on(7900, 7900, false, 0.9, 0.5, 1e-5).steps, 75, 1);
  EXPECT_NEAR(head_on(2500, 0, true, 0.9, 0.5, 1e-5).steps, 55, 1);
}

TEST(Contact, LimitDampingRemovesTheAttractionAtTheEndOfAContact) {
  const Material m{1e7, 0.3};
  const double r = 0.002, mass = sphere_mass(2500, r);
  const PairConstants plain = pair_constants(m, r, mass, m, kInf, kInf, 0.9, 0.28, TangentialStiffness::paper);
  const PairConstants limit = pair_constants(m, r, mass, m, kInf, kInf, 0.9, 0.28, TangentialStiffness::paper, true);
  EXPECT_EQ(plain.normal_floor, -kInf) << "off by default";
  // Separating at 0.5 m/s with a small overlap: Eq. 1's damping outweighs the
  // Hertz force and pulls; with limit_damping the normal force is zero.
  const Vec3 n(0, 0, 1), v(0.01, 0, 0.5);
  Vec3 s1 = Vec3::Zero(), s2 = Vec3::Zero();
  const ContactForce a = hertz_contact(n, 1e-7, v, plain, 1e-5, s1);
  const ContactForce b = hertz_contact(n, 1e-7, v, limit, 1e-5, s2);
  EXPECT_LT(a.normal, 0.0);
  EXPECT_EQ(b.normal, 0.0);
  EXPECT_EQ(b.force.dot(n), 0.0);
  EXPECT_EQ(b.tangential, Vec3::Zero()) << "no normal force, no friction";
  // Compressed, limit_damping changes nothing.
  Vec3 s3 = Vec3::Zero(), s4 = Vec3::Zero();
  EXPECT_EQ(hertz_contact(n, 5e-5, v, plain, 1e-5, s3).force, hertz_contact(n, 5e-5, v, limit, 1e-5, s4).force);

  // A head-on impact: F_n goes negative at the end without the limit, never
  // with it, and the grain leaves a little faster (e = 0.9002 -> 0.9019 at
  // dt = 1e-5 s in LAMMPS 29 Sep 2021 for a glass grain onto a plate).
  const Collision without = head_on(2500, 0, true, 0.9, 0.5, 1e-6);
  const Collision with = head_on(2500, 0, true, 0.9, 0.5, 1e-6, true);
  EXPECT_LT(without.min_fn, 0.0);
  EXPECT_GE(with.min_fn, 0.0);
  EXPECT_GT(with.e, without.e);
  EXPECT_LT(with.e - without.e, 0.005);
}

TEST(Contact, ActionEqualsReaction) {
  const Material m{1e7, 0.3};
  const PairConstants c = pair_constants(m, 0.002, 1e-4, m, 0.002, 1e-4, 0.9, 0.28, TangentialStiffness::paper);
  const Vec3 n = Vec3(0.3, -0.5, 0.8).normalized();
  const Vec3 v(0.05, 0.1, -0.2);
  Vec3 s_ij(1e-6, 2e-6, 0.0), s_ji = -s_ij;
  for (int k = 0; k < 5; ++k) {
    const ContactForce fij = hertz_contact(n, 2e-5, v, c, 1e-5, s_ij);
    const ContactForce fji = hertz_contact(-n, 2e-5, -v, c, 1e-5, s_ji);
    EXPECT_NEAR((fij.force + fji.force).norm(), 0.0, 1e-15 * fij.force.norm());
    EXPECT_NEAR((s_ij + s_ji).norm(), 0.0, 1e-20);
  }
}

TEST(Contact, RigidRotationRotatesForce) {
  const Material m{1e7, 0.3};
  const PairConstants c = pair_constants(m, 0.002, 1e-4, m, 0.002, 1e-4, 0.9, 0.28, TangentialStiffness::mindlin);
  const Eigen::Matrix3d rot = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  const Vec3 n = Vec3(0, 0.6, 0.8), v(0.02, -0.01, 0.03);
  Vec3 s1(1e-6, 0.0, 0.0), s2 = rot * s1;
  for (int k = 0; k < 5; ++k) {
    const ContactForce f1 = hertz_contact(n, 1e-5, v, c, 1e-5, s1);
    const ContactForce f2 = hertz_contact(rot * n, 1e-5, rot * v, c, 1e-5, s2);
    EXPECT_NEAR((rot * f1.force - f2.force).norm(), 0.0, 1e-12 * f1.force.norm());
    EXPECT_NEAR(f1.normal, f2.normal, 1e-12 * f1.normal);
  }
}

TEST(Contact, SpringFollowsANormalThatRotatesDuringTheContact) {
  // The pair turns rigidly about `axis` by 0.01 rad per step while in
  // contact: no slip (v_rel = 0), so the spring only turns with it onto each
  // new tangent plane, keeping its length, and the force turns with the pair.
  const Material m{1e7, 0.3};
  const PairConstants c = pair_constants(m, 0.002, 1e-4, m, 0.002, 1e-4, 0.9, 0.5, TangentialStiffness::paper);
  const Vec3 axis = Vec3(1, 2, 3).normalized();
  const Vec3 n0 = axis.cross(Vec3(0, 0, 1)).normalized();
  const Vec3 d_plane = 1e-6 * axis.cross(n0), d_axis = 1e-6 * axis;  // both tangent to n0
  Vec3 s_plane = d_plane, s_axis = d_axis, s_mixed = d_plane + d_axis;
  const ContactForce f0 = hertz_contact(n0, 2e-5, Vec3::Zero(), c, 1e-5, s_plane);
  ASSERT_LT(f0.tangential.norm(), c.mu * f0.normal) << "no sliding in this test";
  for (int k = 0; k <= 100; ++k) {
    const Eigen::Matrix3d rot = Eigen::AngleAxisd(0.01 * k, axis).toRotationMatrix();
    const Vec3 n = rot * n0;
    const ContactForce f = hertz_contact(n, 2e-5, Vec3::Zero(), c, 1e-5, s_plane);
    hertz_contact(n, 2e-5, Vec3::Zero(), c, 1e-5, s_axis);
    hertz_contact(n, 2e-5, Vec3::Zero(), c, 1e-5, s_mixed);
    ASSERT_NEAR((s_plane - rot * d_plane).norm(), 0.0, 1e-12 * d_plane.norm()) << "step " << k;
    ASSERT_NEAR((f.force - rot * f0.force).norm(), 0.0, 1e-12 * f0.force.norm()) << "step " << k;
    ASSERT_NEAR((s_axis - d_axis).norm(), 0.0, 1e-12 * d_axis.norm()) << "the axis is tangent to every normal";
    ASSERT_NEAR(s_mixed.dot(n), 0.0, 1e-12 * d_plane.norm());
    ASSERT_NEAR(s_mixed.norm(), std::sqrt(2.0) * 1e-6, 1e-12 * d_plane.norm());
  }
}

TEST(Contact, TangentialForceNeverExceedsCoulomb) {
  const Material m{1e7, 0.3};
  const double mu = 0.28;
  const PairConstants c = pair_constants(m, 0.002, 1e-4, m, 0.002, 1e-4, 0.9, mu, TangentialStiffness::paper);
  Vec3 spring = Vec3::Zero();
  const Vec3 n(0, 0, 1);
  bool saturated = false;
  for (int k = 0; k < 2000; ++k) {
    const double d = 1e-5 * (1.0 + 0.5 * std::sin(0.01 * k));
    const Vec3 v(0.1 * std::cos(0.003 * k), 0.05, 0.0);
    const ContactForce f = hertz_contact(n, d, v, c, 1e-5, spring);
    const double ft = f.tangential.norm();
    EXPECT_LE(ft, mu * f.normal * (1 + 1e-12));
    EXPECT_NEAR(f.tangential.dot(n), 0.0, 1e-12 * (ft + 1e-30));
    saturated = saturated || ft > 0.999 * mu * f.normal;
  }
  EXPECT_TRUE(saturated) << "the test should reach the Coulomb limit";
}

// A sphere sliding on a flat wall under gravity g: decelerates at mu g and
// rolls without slipping at 5/7 of its initial speed.
TEST(Contact, SlidingSphereDeceleratesAtMuGAndRollsAtFiveSevenths) {
  const Material m{1e7, 0.3};
  const double r = 0.002, mass = sphere_mass(2500, r), inertia = 0.4 * mass * r * r;
  const double mu = 0.28, g = 9.8, dt = 1e-6, v0 = 0.2;
  const PairConstants c = pair_constants(m, r, mass, m, kInf, kInf, 0.5, mu, TangentialStiffness::paper);
  // Grain at z above the wall z = 0, resting at its static overlap.
  const double d0 = std::pow(mass * g / c.hertz, 2.0 / 3.0);
  Vec3 x(0, 0, r - d0), v(v0, 0, 0), w = Vec3::Zero(), spring = Vec3::Zero();
  const Vec3 n(0, 0, 1);
  auto forces = [&](Vec3& f, Vec3& tq) {
    f = Vec3(0, 0, -mass * g);
    tq.setZero();
    const double overlap = r - x.z();
    if (overlap <= 0.0) return;
    const Vec3 v_rel = v - r * w.cross(n);
    const ContactForce cf = hertz_contact(n, overlap, v_rel, c, dt, spring);
    f += cf.force;
    tq -= r * n.cross(cf.tangential);
  };
  Vec3 f, tq;
  forces(f, tq);
  double t = 0.0, t_roll = -1.0;
  double v_at_10ms = 0.0;
  for (int k = 0; k < 200000; ++k) {
    v += 0.5 * dt * f / mass;
    w += 0.5 * dt * tq / inertia;
    x += dt * v;
    forces(f, tq);
    v += 0.5 * dt * f / mass;
    w += 0.5 * dt * tq / inertia;
    t += dt;
    if (std::abs(t - 0.01) < 0.5 * dt) v_at_10ms = v.x();
    if (t_roll < 0 && std::abs(v.x() - r * w.y()) < 1e-4 * v0) t_roll = t;
  }
  const double t_roll_exact = 2.0 * v0 / (7.0 * mu * g);  // v0 - mu g t = 5/2 mu g t
  ASSERT_GT(t_roll_exact, 0.01);
  EXPECT_NEAR(v_at_10ms, v0 - mu * g * 0.01, 0.01 * mu * g * 0.01);
  EXPECT_NEAR(t_roll, t_roll_exact, 0.02 * t_roll_exact);
  EXPECT_NEAR(v.x(), 5.0 / 7.0 * v0, 0.005 * v0);
}

TEST(Contact, RejectsBadParameters) {
  const Material m{1e7, 0.3};
  EXPECT_THROW(pair_constants(m, 0.002, 1e-4, m, 0.002, 1e-4, 1.2, 0.28, TangentialStiffness::paper), std::invalid_argument);
  EXPECT_THROW(pair_constants(m, 0.002, 1e-4, m, 0.002, 1e-4, 0.9, -0.1, TangentialStiffness::paper), std::invalid_argument);
  EXPECT_THROW(pair_constants(m, -0.002, 1e-4, m, 0.002, 1e-4, 0.9, 0.1, TangentialStiffness::paper), std::invalid_argument);
  EXPECT_THROW(pair_constants({0.0, 0.3}, 0.002, 1e-4, m, 0.002, 1e-4, 0.9, 0.1, TangentialStiffness::paper), std::invalid_argument);
  EXPECT_THROW(pair_constants({1e7, 0.6}, 0.002, 1e-4, m, 0.002, 1e-4, 0.9, 0.1, TangentialStiffness::paper), std::invalid_argument);
}

}  // namespace
}  // namespace drumseg::sim
