// Filling to a target Phi: the settled bed's measured Phi lands within the
// tolerance, with N chosen 1:1; an unreachable tolerance fails cleanly; a
// target inside a jump of Phi(N) keeps the closer of the two beds.
#include <gtest/gtest.h>

#include <string>

#include "analysis/bed_measures.h"
#include "sim/initial_fill.h"

namespace drumseg::sim {
namespace {

double measured_Phi(const Simulation& s) {
  std::vector<double> x, z;
  for (const auto& p : s.positions()) {
    x.push_back(p.x());
    z.push_back(p.z());
  }
  return analysis::measured_filling(x, z, s.radius(), s.config().drum_radius).Phi;
}

TEST(TargetFill, SettledBedIsWithinTolerance) {
  SimConfig c;
  const TargetFill t = fill_to_target(c, 1, 0.35, 0.02, measured_Phi);
  EXPECT_NEAR(t.measured_Phi, 0.35, 0.02);
  EXPECT_NEAR(measured_Phi(t.sim), t.measured_Phi, 1e-12);
  EXPECT_EQ(t.sim.size(), 2 * t.count_per_species);
  int heavy = 0;
  for (int s : t.sim.species()) heavy += s == kHeavy;
  EXPECT_EQ(heavy, t.count_per_species);
  EXPECT_GT(t.count_per_species, 100);
  EXPECT_LT(t.count_per_species, 400);
}

TEST(TargetFill, RejectsATargetOutsideTheDrum) {
  SimConfig c;
  EXPECT_THROW(fill_to_target(c, 1, 1.2, 0.02, measured_Phi), std::invalid_argument);
  c.drum_radius = 0.02;      // the unreachable tolerance fails whatever the bed: a small, quick one
  c.settle_max_time = 0.05;
  EXPECT_THROW(fill_to_target(c, 1, 0.35, 1e-9, measured_Phi, 1), std::runtime_error);
}

// A measure that jumps from 0.30 to 0.50 between 20 and 21 pairs (the real
// Phi(N) does so near the top of the drum): a target of 0.42 cannot be met;
// the search brackets the jump and returns a bed from its upper side (0.08
// away, closer than 0.12), marked as not reached.
TEST(TargetFill, TargetInAJumpKeepsTheCloserBed) {
  SimConfig c;
  c.drum_radius = 0.02;      // small beds: quick pours
  c.settle_max_time = 0.05;  // the beds themselves do not matter here
  const auto jump = [](const Simulation& s) { return s.size() >= 42 ? 0.50 : 0.30; };
  const TargetFill t = fill_to_target(c, 1, 0.42, 0.02, jump, 30);
  EXPECT_FALSE(t.reached);
  EXPECT_GE(t.count_per_species, 21);
  EXPECT_DOUBLE_EQ(t.measured_Phi, 0.50);
  EXPECT_EQ(t.sim.size(), 2u * static_cast<size_t>(t.count_per_species));
  EXPECT_LE(t.attempts, 30);
}

// 196 + 196 grains fill a 20 mm drum up to its top: the last few go in one
// a batch or fewer (52 batches of 80 ms in all). A pour that fits under 1 %
// of the grains per batch 25 times is refused as overfull, not trickled on;
// 180 + 180 fit in a handful of batches. The skin is pinned at the one this
// edge case was found with: at the drum's capacity, whether the last grains
// trickle in depends on the last bits of the pour (with a 1 mm skin the same
// 392 grains go in, in 35 batches).
TEST(PourAndSettleSlow, ATrickleUpToTheTopIsRefusedAsOverfull) {
  SimConfig c;
  c.fill = FillMethod::lattice;  // the edge case is the lattice fill's
  c.light.diameter_spread = c.heavy.diameter_spread = 0.0;
  c.skin = 0.0004;
  c.drum_radius = 0.02;
  c.settle_max_time = 0.05;
  c.light.count = c.heavy.count = 196;
  int batches = 0;
  const auto count = [&](const std::string& line) { batches += line.rfind("pouring", 0) == 0; };
  Simulation full(c, 1);
  try {
    pour_and_settle(full, count);
    ADD_FAILURE() << "196 + 196 grains poured in " << batches << " batches";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("cannot fit"), std::string::npos) << e.what();
  }
  EXPECT_LE(batches, 40);
  c.light.count = c.heavy.count = 180;
  Simulation fits(c, 1);
  const FillReport report = pour_and_settle(fits, {});
  EXPECT_EQ(fits.size(), 360u);
  EXPECT_LE(report.batches, 10);
}

// The random pour packs the same small drum more densely than the lattice
// (392 grains in 14 batches), but a count beyond its capacity is refused too.
TEST(PourAndSettleSlow, ARandomPourBeyondTheDrumsCapacityIsRefused) {
  SimConfig c;
  c.drum_radius = 0.02;
  c.settle_max_time = 0.05;
  c.light.count = c.heavy.count = 225;  // a packing of 0.60 over the whole drum
  Simulation full(c, 1);
  try {
    pour_and_settle(full);
    ADD_FAILURE() << "225 + 225 grains poured into the drum";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("cannot fit"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace drumseg::sim
