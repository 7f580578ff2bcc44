// Snapshots as the paper's camera sees the drum: through the front plate.
#include <gtest/gtest.h>

#include "report/plate_view.h"

namespace {

using drumseg::report::front_plate_view;

// A Brazil-nut bed: heavy grains at the bottom and light on top at the
// plate, but behind them (deeper in the gap) a column of heavy grains up
// to the surface, listed last, as a projection would draw them over the
// light ones. At the plate the light grains are on top.
TEST(FrontPlateView, ShowsTheGrainsAtThePlateAndLightOnTop) {
  const double r = 0.002;
  std::vector<double> x, y, z, radius;
  std::vector<bool> heavy;
  auto add = [&](double xi, double yi, double zi, bool h) {
    x.push_back(xi), y.push_back(yi), z.push_back(zi), heavy.push_back(h), radius.push_back(r);
  };
  for (int k = 0; k < 10; ++k) {
    add(0.004 * k - 0.02, 0.002, 0.01, true);   // heavy at the bottom, touching the plate
    add(0.004 * k - 0.02, 0.005, 0.03, false);  // light on top, within one diameter
  }
  for (int k = 0; k < 10; ++k) add(0.004 * k - 0.02, 0.014, 0.03, true);  // the heavy column behind
  const auto s = front_plate_view("t", x, y, z, heavy, radius);
  ASSERT_EQ(s.x.size(), 20u) << "the 10 grains 14 mm deep are not at the plate";
  double zh = 0, zl = 0;
  int nh = 0, nl = 0;
  for (size_t k = 0; k < s.x.size(); ++k) (s.heavy[k] ? zh : zl) += s.z[k], ++(s.heavy[k] ? nh : nl);
  EXPECT_EQ(nh, 10);
  EXPECT_EQ(nl, 10);
  EXPECT_GT(zl / nl, zh / nh) << "light on top at the plate";
  EXPECT_EQ(s.title, "t");
}

// "Within one diameter": the grain whose surface is 2 r from the plate is
// in, one a little farther is out; the largest grain sets the diameter.
TEST(FrontPlateView, TheLayerIsOneLargestDiameterDeep) {
  const std::vector<double> x{0, 0, 0}, z{0.01, 0.01, 0.01}, radius{0.002, 0.002, 0.0025};
  const std::vector<bool> heavy{false, true, false};
  const auto s = front_plate_view("", x, {0.002 + 0.005, 0.002 + 0.0051, 0.0025}, z, heavy, radius);
  ASSERT_EQ(s.x.size(), 2u);
  EXPECT_FALSE(s.heavy[0]);
  EXPECT_DOUBLE_EQ(s.radius[1], 0.0025);
}

}  // namespace
