// run.dt = auto: the largest time step the contacts allow, and what a
// collision looks like at it: for every contact type, a head-on impact at
// contact.impact_speed keeps its restitution within 1 % of e and its
// duration within 2 % of Hertz's.
#include "head_on_impact.h"
#include "sim/config.h"
#include "sim/simulation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

namespace drumseg::sim {
namespace {

TEST(AutoTimeStep, IsTheLimitRoundedDownAndSamplesEveryPhase) {
  for (const auto& extra : {std::vector<std::string>{}, {"--contact.tangential", "paper"},
                            {"--light.youngs", "1e8", "--heavy.youngs", "1e8", "--wall.youngs", "1e8"},
                            {"--output.average_every", "11"}}) {
    std::vector<std::string> args{"--run.dt", "auto"};
    args.insert(args.end(), extra.begin(), extra.end());
    const SimConfig c = config_from_options(args);
    EXPECT_TRUE(c.dt_auto);
    const double limit = max_time_step(c).dt_max;
    EXPECT_LE(c.dt, limit);
    EXPECT_GT(c.dt, 0.995 * limit) << "close to the limit";
    const long per_period = std::lround(1.0 / (c.frequency * c.dt));
    EXPECT_EQ(std::gcd(static_cast<long>(c.average_every), per_period), 1L) << per_period;
    EXPECT_NO_THROW(validate(c));
  }
  // Contacts that allow no time step in (0, 1] s are refused in one line.
  EXPECT_THROW(config_from_options({"--run.dt", "auto", "--contact.impact_speed", "1e-300"}), std::exception);
  // A sampling stride validate refuses (0 has no coprime period) leaves the
  // limit to validate at once; so does a period too long to count in steps.
  for (const auto* every : {"0", "-6"}) {
    const SimConfig c = config_from_options({"--run.dt", "auto", "--output.average_every", every});
    EXPECT_EQ(c.dt, max_time_step(c).dt_max) << every;
    EXPECT_THROW(validate(c), std::exception) << every;
  }
  const SimConfig slow = config_from_options({"--run.dt", "auto", "--vibration.frequency", "1e-300"});
  EXPECT_EQ(slow.dt, max_time_step(slow).dt_max);
  // A new run without run.dt takes the auto step; a given one is kept.
  const SimConfig fresh = config_from_options({});
  EXPECT_TRUE(fresh.dt_auto);
  EXPECT_EQ(fresh.dt, auto_time_step(fresh));
  EXPECT_GT(fresh.dt, 2e-5) << "the default bed's contacts allow more than 2e-5 s";
  const SimConfig given = config_from_options({"--run.dt", "1e-5"});
  EXPECT_FALSE(given.dt_auto);
  EXPECT_EQ(given.dt, 1e-5);
}

TEST(AutoTimeStep, EveryContactTypeKeepsItsRestitutionAndHertzTime) {
  const SimConfig c = config_from_options({"--run.dt", "auto"});
  const double v = c.impact_speed;
  // Down to e = 0.7 (every restitution the calibration considers): within
  // 1 %. Stronger damping is resolved less well by 20 steps a contact:
  // e = 0.6 comes out 0.591-0.593 and e = 0.5 0.490-0.494 (1-2 % low), so
  // those are held to 2.5 %, which says so rather than hides it.
  for (const double e : {0.95, 0.9, 0.8, 0.7, 0.5}) {
    SimConfig ce = c;
    ce.restitution = e;
    SimConfig elastic = c;
    elastic.restitution = 1.0;
    // The smallest grains have the shortest contacts: both ends of the spread.
    for (const int end : {-1, 1}) {
      for (const ContactType& k : contact_types(c, end)) {
        const double t_hertz = k.hertz_time(v);
        const Impact a = head_on_impact(elastic, k.s, k.r, k.t, k.rt, v);
        EXPECT_NEAR(a.contact_time, t_hertz, 0.02 * t_hertz) << k.name << " at dt " << c.dt;
        const Impact b = head_on_impact(ce, k.s, k.r, k.t, k.rt, v);
        EXPECT_NEAR(b.restitution, e, (e >= 0.7 ? 0.01 : 0.025) * e) << k.name << " e = " << e << " at dt " << c.dt;
      }
    }
  }
}

// Each contact type's own restitution: plates and rim apart from the grains'.
TEST(RestitutionPerContactType, PlatesAndRimBounceWithTheirOwn) {
  SimConfig c;
  c.restitution = 0.9;
  c.plate_restitution = 0.5;
  const double r = c.light.diameter / 2;
  EXPECT_NEAR(head_on_impact(c, kLight, r, kLight, 0.0, 0.5).restitution, 0.5, 0.005);
  EXPECT_NEAR(head_on_impact(c, kLight, r, kLight, r, 0.5).restitution, 0.9, 0.009) << "grains keep contact.restitution";
  c.plate_restitution = -1;
  EXPECT_NEAR(head_on_impact(c, kLight, r, kLight, 0.0, 0.5).restitution, 0.9, 0.009) << "-1: contact.restitution";
}

// Oblique impacts at the auto dt against Coulomb's closed forms (a solid
// sphere, I = 2/5 m r^2, so a tangential impulse J changes the contact
// point's speed 7/2 times as much as the centre's): without friction the
// tangential speed is kept and no spin made; at a grazing angle the grain
// slides through the whole contact, so J is mu times the normal impulse,
// m (1 + e) v_n: the centre loses mu (1 + e) v_n, the contact point 7/2 of
// that. Within 1 % of it: the tangential spring first loads before the grain
// slides (and unloads as the normal force falls): the impulse is 0.75 %
// short with mindlin's soft spring, within 0.12 % with the paper's stiff one.
// At steep angles the grain sticks, and a passive contact point can at most
// reverse its tangential speed (|beta| <= 1): J lies between 0 and 2/7 of
// m (2 v_t), so the centre keeps between 3/7 and all of v_t.
TEST(AutoTimeStep, ObliqueImpactsKeepCoulombsImpulse) {
  for (const char* tangential : {"mindlin", "paper"}) {
    SimConfig c = config_from_options({"--run.dt", "auto", "--contact.tangential", tangential});
    const double r = c.light.diameter / 2, v = c.impact_speed;
    const double tan_slide = 3.0, vn = v / std::sqrt(1.0 + tan_slide * tan_slide), vt = vn * tan_slide;
    c.plate_friction = 0.0;
    const ObliqueRebound frictionless = oblique_plate_impact(c, kLight, r, v, tan_slide);
    EXPECT_NEAR(frictionless.centre, vt / v, 1e-12) << tangential;
    EXPECT_NEAR(frictionless.contact_point, vt / v, 1e-12) << tangential;
    c.plate_friction = 0.1;  // slides throughout: tan_slide > 7/2 mu (1 + e)
    const double e = head_on_impact(c, kLight, r, kLight, 0.0, vn).restitution;
    const ObliqueRebound slid = oblique_plate_impact(c, kLight, r, v, tan_slide);
    const double loss = 0.1 * (1.0 + e) * vn / v;
    EXPECT_NEAR(slid.centre, vt / v - loss, 1e-2 * loss) << tangential;
    EXPECT_NEAR(slid.contact_point, vt / v - 3.5 * loss, 3.5e-2 * loss) << tangential;
    c.plate_friction = 0.5;
    for (const double tan_stick : {0.1, 0.3}) {  // sticks: tan_stick < 7/2 mu (1 + e)
      const double t = tan_stick / std::sqrt(1.0 + tan_stick * tan_stick);  // v_t / v
      const ObliqueRebound stuck = oblique_plate_impact(c, kLight, r, v, tan_stick);
      EXPECT_GE(stuck.centre, 3.0 / 7.0 * t * (1.0 - 1e-9)) << tangential << " tan " << tan_stick;
      EXPECT_LE(stuck.centre, t) << tangential << " tan " << tan_stick;
      EXPECT_LE(std::abs(stuck.contact_point), t * (1.0 + 1e-9)) << tangential << " tan " << tan_stick;
    }
  }
}

}  // namespace
}  // namespace drumseg::sim
