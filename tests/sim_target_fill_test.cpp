// Filling to a target Phi: the settled bed's measured Phi lands within the
// tolerance, with N chosen 1:1, and an unreachable tolerance fails cleanly.
#include <gtest/gtest.h>

#include "analysis/bed_measures.h"
#include "sim/initial_fill.h"

namespace drumseg::sim {
namespace {

double measured_phi(const Simulation& s) {
  std::vector<double> x, z;
  for (const auto& p : s.positions()) {
    x.push_back(p.x());
    z.push_back(p.z());
  }
  return analysis::measured_filling(x, z, s.radius(), s.config().drum_radius).Phi;
}

TEST(TargetFill, SettledBedIsWithinTolerance) {
  SimConfig c;
  const TargetFill t = fill_to_target(c, 1, 0.35, 0.02, measured_phi);
  EXPECT_NEAR(t.measured_phi, 0.35, 0.02);
  EXPECT_NEAR(measured_phi(t.sim), t.measured_phi, 1e-12);
  EXPECT_EQ(t.sim.size(), 2 * t.count_per_species);
  int heavy = 0;
  for (int s : t.sim.species()) heavy += s == kHeavy;
  EXPECT_EQ(heavy, t.count_per_species);
  EXPECT_GT(t.count_per_species, 100);
  EXPECT_LT(t.count_per_species, 400);
}

TEST(TargetFill, RejectsATargetOutsideTheDrum) {
  SimConfig c;
  EXPECT_THROW(fill_to_target(c, 1, 1.2, 0.02, measured_phi), std::invalid_argument);
  EXPECT_THROW(fill_to_target(c, 1, 0.35, 1e-9, measured_phi, 1), std::runtime_error);
}

}  // namespace
}  // namespace drumseg::sim
