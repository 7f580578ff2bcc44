// SimConfig (sim/config.h): the plates' own material and friction default to
// the rim's; sentinel values and bad values; and the time-step check of both
// contact modes, where the tangential mode (kappa = sqrt(14) with the paper's
// S_t) sets the limit, each refusal naming run.dt, its maximum and the mode.
#include "sim/config.h"
#include "sim/state.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "theory/table.h"

namespace drumseg::sim {
namespace {

// The message validate() throws for c ("" if it accepts c).
std::string refusal(const SimConfig& c) {
  try {
    validate(c);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

// The paper's drum and grains are theory's (theory/paper_parameters.h): the
// simulation's defaults and `drumseg theory`'s are the same numbers.
// The paper's drum and vibration (its Section 2: 2R = 100 mm, T_c = 20 mm,
// f = 20 Hz, Gamma = 2.4, g = 9.8 m/s^2) and the grains of
// reference/parameters.md (steel 7900 and glass 2500 kg/m^3, d = 4 mm),
// written here as numbers: a constant that drifts from them fails; the
// paper's mu = 0.28. Theory's table defaults to the same.
TEST(Config, DefaultsAreThePapersDrumAndGrainsAsTheory) {
  const drumseg::sim::SimConfig c;
  EXPECT_EQ(c.drum_radius, 0.05);
  EXPECT_EQ(c.drum_thickness, 0.02);
  EXPECT_EQ(c.frequency, 20.0);
  EXPECT_EQ(c.gamma, 2.4);
  EXPECT_EQ(c.g, 9.8);
  EXPECT_EQ(c.heavy.density, 7900.0);
  EXPECT_EQ(c.light.density, 2500.0);
  EXPECT_EQ(c.heavy.diameter, 0.004);
  EXPECT_EQ(c.light.diameter, 0.004);
  EXPECT_EQ(c.friction, 0.28);  // the paper's four cases
  const drumseg::theory::TableSpec t;
  EXPECT_EQ(t.rho_heavy, 7900.0);
  EXPECT_EQ(t.rho_light, 2500.0);
  EXPECT_EQ(t.diameter, 0.004);
  EXPECT_EQ(t.R, 0.05);
  EXPECT_EQ(t.g, 9.8);
  EXPECT_EQ(t.gamma, 2.4);
  EXPECT_EQ(t.mu, 0.28);
}

TEST(Config, PlatesDefaultToTheRimAndCanDiffer) {
  SimConfig c;
  c.wall = {3e7, 0.25};
  c.wall_friction = 0.4;
  EXPECT_EQ(c.plate_material().youngs_modulus, 3e7);
  EXPECT_EQ(c.plate_material().poisson_ratio, 0.25);
  EXPECT_EQ(c.grain_plate_friction(), 0.4);
  c.wall_friction = -1.0;
  EXPECT_EQ(c.grain_plate_friction(), c.friction) << "both fall back to contact.friction";
  c.plate = {2e6, 0.4};
  c.plate_friction = 0.1;
  EXPECT_EQ(c.plate_material().youngs_modulus, 2e6);
  EXPECT_EQ(c.plate_material().poisson_ratio, 0.4);
  EXPECT_EQ(c.grain_plate_friction(), 0.1);
  c.plate_friction = 0.0;
  EXPECT_EQ(c.grain_plate_friction(), 0.0) << "frictionless plates are allowed";
  EXPECT_EQ(refusal(c), "");
}

TEST(Config, PlateAndLimitDampingKeysRoundTrip) {
  SimConfig c;
  c.plate = {2e6, 0.4};
  c.plate_friction = 0.1;
  c.limit_damping = 1;
  const auto kv = to_key_values(c);
  EXPECT_EQ(std::stod(kv.at("plate.youngs")), 2e6);
  EXPECT_EQ(kv.at("contact.limit_damping"), "1");
  const SimConfig d = from_key_values(kv);
  EXPECT_EQ(d.plate.youngs_modulus, 2e6);
  EXPECT_EQ(d.plate.poisson_ratio, 0.4);
  EXPECT_EQ(d.plate_friction, 0.1);
  EXPECT_EQ(d.limit_damping, 1);
  const SimConfig defaults = from_key_values(to_key_values(SimConfig{}));
  EXPECT_EQ(defaults.limit_damping, 0) << "off by default, as Eq. 1";
  EXPECT_EQ(defaults.plate.youngs_modulus, -1.0);
}

TEST(Config, BadPlateAndLimitDampingValuesNameTheKey) {
  const auto refused = [](auto edit, const std::string& key) {
    SimConfig c;
    edit(c);
    const std::string m = refusal(c);
    EXPECT_EQ(m.rfind(key + " = ", 0), 0u) << m;
    EXPECT_NE(m.find("allowed"), std::string::npos) << m;
  };
  refused([](SimConfig& c) { c.plate.youngs_modulus = 0.0; }, "plate.youngs");
  refused([](SimConfig& c) { c.plate.youngs_modulus = -2.0; }, "plate.youngs");
  refused([](SimConfig& c) { c.plate.poisson_ratio = 0.5; }, "plate.poisson");
  refused([](SimConfig& c) { c.plate.poisson_ratio = -1.5; }, "plate.poisson");
  refused([](SimConfig& c) { c.plate_friction = -0.5; }, "contact.plate_friction");
  refused([](SimConfig& c) { c.limit_damping = 2; }, "contact.limit_damping");
}

// The number in "allowed: (0, X]" of a run.dt refusal.
double allowed_max(const std::string& m) {
  const auto p = m.find("allowed: (0, ");
  return p == std::string::npos ? NAN : std::stod(m.substr(p + 13));
}

TEST(Config, TimeStepCheckCoversTheTangentialMode) {
  SimConfig c;
  c.tangential = TangentialStiffness::paper;  // kappa = sqrt(7/2 * 4) = 3.74
  c.light.diameter_spread = c.heavy.diameter_spread = 0.0;  // grains of the species' diameter
  const TimeStepLimit lim = max_time_step(c);
  EXPECT_TRUE(lim.tangential);
  EXPECT_EQ(lim.what, "light-light") << "the lightest, softest pair is the fastest";
  EXPECT_NEAR(lim.kappa, std::sqrt(14.0), 1e-12);
  EXPECT_GE(lim.dt_max, c.dt) << "the paper's dt = 1e-5 s passes";
  // A dt between the two modes' limits: the normal mode alone would allow it.
  const double t_c = hertz_contact_time(c.light, nullptr, c.impact_speed);
  c.dt = 1.5e-5;
  ASSERT_LT(c.dt, t_c / 20.0);
  std::string m = refusal(c);
  EXPECT_EQ(m.rfind("run.dt = 1.5e-05 is out of range", 0), 0u) << m;
  EXPECT_NE(m.find("tangential mode of a light-light contact"), std::string::npos) << m;
  EXPECT_DOUBLE_EQ(allowed_max(m), lim.dt_max) << m;
  // Mindlin's S_t = 8 G* a: S_t/S_n = 2(1 - nu)/(2 - nu) for one material,
  // kappa = 1.71 (nu = 0.22), so the normal mode sets the limit and 1.5e-5 passes.
  c.tangential = TangentialStiffness::mindlin;
  const TimeStepLimit mind = max_time_step(c);
  EXPECT_FALSE(mind.tangential);
  EXPECT_NEAR(mind.kappa, std::sqrt(3.5 * 2 * (1 - 0.22) / (2 - 0.22)), 1e-12);
  EXPECT_EQ(refusal(c), "");
  c.dt = 3e-5;
  m = refusal(c);
  EXPECT_NE(m.find("normal mode: a light-light Hertz contact"), std::string::npos) << m;
  EXPECT_NEAR(allowed_max(m), t_c / 20.0, 1e-9 * t_c);
}

// The Hertz contact time goes as the grain size (m*^2/R* ~ r^5 under the
// fifth root), so the smallest grains of a spread set the limit.
TEST(Config, TimeStepLimitFollowsTheSmallestGrains) {
  SimConfig c;
  c.light.diameter_spread = c.heavy.diameter_spread = 0.0;
  const double alike = max_time_step(c).dt_max;
  c.light.diameter_spread = c.heavy.diameter_spread = 0.2;
  EXPECT_NEAR(max_time_step(c).dt_max, 0.8 * alike, 1e-9 * alike);
}

// A file without the keys of the poured, polydisperse model was written by
// a run of the first model: reading it back must give that model.
TEST(Config, KeysAbsentFromOldFilesMeanTheOldModel) {
  const SimConfig fresh;
  EXPECT_EQ(fresh.fill, FillMethod::pour);
  EXPECT_EQ(fresh.tangential, TangentialStiffness::mindlin);
  EXPECT_GT(fresh.light.diameter_spread, 0.0);
  auto kv = to_key_values(fresh);
  const SimConfig same = from_key_values(kv);
  EXPECT_EQ(same.fill, FillMethod::pour);
  EXPECT_EQ(same.tangential, TangentialStiffness::mindlin);
  EXPECT_EQ(same.heavy.diameter_spread, fresh.heavy.diameter_spread);
  for (const char* key : {"fill.method", "contact.tangential", "light.diameter_spread", "heavy.diameter_spread"})
    kv.erase(key);
  const SimConfig old = from_key_values(kv);
  EXPECT_EQ(old.fill, FillMethod::lattice);
  EXPECT_EQ(old.tangential, TangentialStiffness::paper);
  EXPECT_EQ(old.light.diameter_spread, 0.0);
  EXPECT_EQ(old.heavy.diameter_spread, 0.0);
}

// A name is written line by line into decks and INI files: a newline in it
// would make a line of its own there (a LAMMPS `shell` command, say).
TEST(Config, NamesWithControlCharactersAreRefused) {
  SimConfig c;
  c.name = "x\nshell touch PWN\n#";
  EXPECT_NE(refusal(c).find("case.name has a control character (code 10)"), std::string::npos) << refusal(c);
  c.name = "tab\there";
  EXPECT_NE(refusal(c).find("code 9"), std::string::npos);
  c.name = "phi073 μ=0.28 (seed 2)";  // UTF-8 and punctuation are fine
  EXPECT_EQ(refusal(c), "");
}

// A time step so small that a contact takes more than 1e5 steps is refused:
// it would run for ever, or "settle" a bed in steps where nothing happens.
TEST(Config, TimeStepsFarBelowTheContactsAreRefused) {
  SimConfig c;
  c.dt = 1e-300;
  EXPECT_NE(refusal(c).find("run.dt = 1e-300 is out of range; allowed: ["), std::string::npos) << refusal(c);
  EXPECT_NE(refusal(c).find("more than 1e5 steps"), std::string::npos);
  c.dt = 1e-8;  // 45 000 steps per light-light contact: slow, but a choice
  EXPECT_EQ(refusal(c), "");
}

TEST(Config, UnknownModelNamesInAFileAreRefusedNotReadAsTheOldModel) {
  auto kv = to_key_values(SimConfig{});
  kv["fill.method"] = "Pour";
  EXPECT_THROW(from_key_values(kv), std::invalid_argument);
  kv["fill.method"] = "pour";
  kv["contact.tangential"] = "Mindlin";
  EXPECT_THROW(from_key_values(kv), std::invalid_argument);
}

TEST(Config, AStateIsContinuedOnlyOnItsOwnFill) {
  SimConfig state;
  state.fill = FillMethod::lattice;
  SimConfig run = state;
  EXPECT_EQ(state_mismatch(state, run), "");
  run.fill = FillMethod::pour;
  EXPECT_EQ(state_mismatch(state, run).rfind("fill.method = pour in the config, lattice in the state", 0), 0u)
      << state_mismatch(state, run);
  run.fill = FillMethod::lattice;
  run.heavy.diameter_spread = 0.1;
  EXPECT_EQ(state_mismatch(state, run).rfind("heavy.diameter_spread", 0), 0u) << state_mismatch(state, run);
}

TEST(Config, RestitutionsPerContactTypeFallBackToTheGrainsOne) {
  SimConfig c;
  c.restitution = 0.8;
  EXPECT_EQ(c.grain_wall_restitution(), 0.8);
  EXPECT_EQ(c.grain_plate_restitution(), 0.8);
  c.wall_restitution = 0.5;
  c.plate_restitution = 0.6;
  EXPECT_EQ(c.grain_wall_restitution(), 0.5);
  EXPECT_EQ(c.grain_plate_restitution(), 0.6);
  c.plate_restitution = 0.0;
  EXPECT_NE(refusal(c).find("contact.plate_restitution = 0 is out of range"), std::string::npos) << refusal(c);
  c.plate_restitution = -1;
  c.light.diameter_spread = 0.31;
  EXPECT_NE(refusal(c).find("light.diameter_spread = 0.31 is out of range; allowed: [0, 0.3]"), std::string::npos)
      << refusal(c);
}

TEST(Config, StiffPlatesShortenTheirContacts) {
  // The plates' contact time enters the check: with a plate much stiffer than
  // the grains, the grain-plate contact is the shortest one.
  SimConfig c;
  const TimeStepLimit soft = max_time_step(c);
  c.plate = {1e10, 0.3};
  const TimeStepLimit stiff = max_time_step(c);
  EXPECT_EQ(stiff.what, "light-plate");
  EXPECT_LT(stiff.dt_max, soft.dt_max);
  c.dt = 0.5 * (stiff.dt_max + soft.dt_max);
  EXPECT_NE(refusal(c).find("light-plate"), std::string::npos) << refusal(c);
}

}  // namespace
}  // namespace drumseg::sim
