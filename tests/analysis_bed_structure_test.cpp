// The lateral segregation index of a frame with known species means, and
// the window means of the bed's order and I_x: frame by frame, the bond
// order on its share of the frames (a grid from the window's first frame),
// the options refused.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/bed_structure.h"

namespace {

using namespace drumseg::analysis;
using namespace drumseg::io;
constexpr double kR = 0.05, kT = 0.02;

TEST(LateralSegregation, KnownSpeciesMeans) {
  // Heavy at x = 10, 30 mm (mean 20), light at -10, -20, 0, 30 mm (mean 0).
  const std::vector<int> s{kHeavy, kLight, kLight, kHeavy, kLight, kLight};
  const std::vector<double> x{0.01, -0.01, -0.02, 0.03, 0.0, 0.03};
  EXPECT_DOUBLE_EQ(lateral_segregation_index(s, x, kR), 0.02 / kR);
  // Mirrored: the sign flips.
  std::vector<double> mirrored;
  for (const double v : x) mirrored.push_back(-v);
  EXPECT_DOUBLE_EQ(lateral_segregation_index(s, mirrored, kR), -0.02 / kR);
  EXPECT_TRUE(std::isnan(lateral_segregation_index({kLight, kLight}, {0.0, 0.01}, kR)));
  EXPECT_THROW(lateral_segregation_index(s, {0.0}, kR), std::invalid_argument);
}

// A bed of 2 x 2 x 2 grains, heavy ones at x = +-shift + 5 mm, light at
// -5 mm; y on two planes at 8 and 12 mm.
Frame frame_at(double t, double shift, GrainTable& grains) {
  grains = {};
  Frame f;
  f.time = t;
  for (int k = 0; k < 8; ++k) {
    const bool heavy = k % 2 == 0;
    grains.id.push_back(k);
    grains.species.push_back(heavy ? kHeavy : kLight);
    grains.radius.push_back(0.002);
    grains.mass.push_back(1e-4);
    f.x.push_back(heavy ? 0.005 + shift : -0.005);
    f.y.push_back(k < 4 ? 0.008 : 0.012);
    f.z.push_back(0.02 + 0.004 * (k % 4));
  }
  const size_t n = f.x.size();
  for (auto* v : {&f.vx, &f.vy, &f.vz, &f.vz_lab}) v->assign(n, 0.0);
  return f;
}

TEST(BedStructureAverage, WindowMeansOfEveryFrameAndTheBondOrderOnItsShare) {
  BedStructureOptions o;
  o.bond_order_frames = 3;
  // Ten frames at t = 0..9 s; the bond order on t = 0, 4.5+ (5) and 9.
  BedStructureAverage avg(o, kR, kT, 9.0);
  GrainTable grains;
  for (int k = 0; k < 10; ++k) avg.add(frame_at(k, k % 2 ? 0.004 : -0.004, grains), grains);
  const BedStructure s = avg.result(2, 1);
  // I_x alternates (0.006 or 0.014) / R: mean 0.01 / R.
  EXPECT_NEAR(s.lateral_segregation_index.mean, 0.01 / kR, 1e-15);
  EXPECT_EQ(s.lateral_segregation_index.samples, 10);
  EXPECT_NEAR(s.lateral_segregation_index.block_time, 1.0, 1e-12);
  // Two planes in two of 52 bins, equal counts: sqrt(52/2 - 1) = 5 every frame.
  EXPECT_NEAR(s.gap_layering_contrast.mean, 5.0, 1e-12);
  EXPECT_EQ(s.gap_layering_contrast.std_error, 0.0);
  EXPECT_EQ(s.layering_bins, 52);
  EXPECT_EQ(s.mean_q6.samples, 3);
  EXPECT_EQ(s.crystalline_fraction.samples, 3);
  EXPECT_NEAR(s.crystalline_fraction.block_time, 4.5, 1e-12);
  // Every grain is counted: centres at 20 <= z <= 32 mm, |x| <= 9 mm and
  // y = 8 or 12 mm lie at least a diameter (4 mm) from plates and cylinder.
  EXPECT_EQ(s.bond_order_grains, 8.0);
  EXPECT_DOUBLE_EQ(s.crystalline_fraction.mean, 0.0);  // a few neighbours each: no crystal
}

TEST(BedStructureAverage, TheBondOrderGridStartsAtTheFirstFrame) {
  // A window given from t = 0 over frames from t = 5 to 9 s every 0.5 s:
  // the bond order at 5, 7 and 9 s, not on a grid from 0.
  BedStructureOptions o;
  o.bond_order_frames = 3;
  BedStructureAverage avg(o, kR, kT, 9.0);
  GrainTable grains;
  for (int k = 0; k <= 8; ++k) avg.add(frame_at(5 + 0.5 * k, 0.0, grains), grains);
  const BedStructure s = avg.result(2, 1);
  EXPECT_EQ(s.mean_q6.samples, 3);
  EXPECT_NEAR(s.mean_q6.block_time, 2.0, 1e-12);
  EXPECT_EQ(s.gap_layering_contrast.samples, 9);
}

TEST(BedStructureAverage, OneBondOrderFrameAndBadOptions) {
  BedStructureOptions o;
  o.bond_order_frames = 1;
  BedStructureAverage avg(o, kR, kT, 9.0);
  GrainTable grains;
  for (int k = 0; k < 4; ++k) avg.add(frame_at(k, 0.0, grains), grains);
  EXPECT_EQ(avg.result(2, 1).mean_q6.samples, 1);
  o.bond_order_frames = 0;
  EXPECT_THROW(BedStructureAverage(o, kR, kT, 1.0), std::invalid_argument);
  o = {};
  o.layering.bin_width = 0;
  EXPECT_THROW(BedStructureAverage(o, kR, kT, 1.0), std::invalid_argument);
  o = {};
  o.bond_order.cutoff = -1;
  EXPECT_THROW(BedStructureAverage(o, kR, kT, 1.0), std::invalid_argument);
}

}  // namespace
