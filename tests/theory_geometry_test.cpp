// Filling geometry (theory/geometry.h): closed forms, round trips, limits and
// argument checks.
#include "theory/geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace drumseg::theory {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kR = 0.05;

TEST(TheoryGeometry, FillingFractionIsAbsPhiOverPi) {
  EXPECT_DOUBLE_EQ(filling_fraction(0.0), 0.0);
  EXPECT_DOUBLE_EQ(filling_fraction(kPi / 2), 0.5);
  EXPECT_DOUBLE_EQ(filling_fraction(-kPi / 2), 0.5);
  EXPECT_DOUBLE_EQ(filling_fraction(kPi), 1.0);
  EXPECT_DOUBLE_EQ(filling_angle(0.73), 0.73 * kPi);
}

TEST(TheoryGeometry, FillHeightLimits) {
  EXPECT_DOUBLE_EQ(fill_height(0.0, kR), 0.0);
  EXPECT_NEAR(fill_height(kPi / 2, kR), kR, 1e-15);
  EXPECT_DOUBLE_EQ(fill_height(kPi, kR), 2 * kR);
  EXPECT_DOUBLE_EQ(fill_height(-1.0, kR), fill_height(1.0, kR));
  EXPECT_NEAR(filling_angle_from_height(kR, kR), kPi / 2, 1e-15);
  EXPECT_DOUBLE_EQ(filling_angle_from_height(2 * kR, kR), kPi);
}

TEST(TheoryGeometry, RoundTripPhiToHeightAndBack) {
  for (int i = 0; i <= 1000; ++i) {
    const double Phi = i / 1000.0;
    const double phi = filling_angle(Phi);
    const double H = fill_height(phi, kR);
    const double back = filling_fraction(filling_angle_from_height(H, kR));
    // 1 - cos phi and acos lose a few digits near phi = 0 and pi.
    EXPECT_NEAR(back, Phi, 1e-12) << "Phi = " << Phi;
  }
  EXPECT_NEAR(filling_fraction(filling_angle_from_height(fill_height(filling_angle(0.37), kR), kR)),
              0.37, 1e-13);
}

TEST(TheoryGeometry, FilledAreaFraction) {
  EXPECT_DOUBLE_EQ(filled_area_fraction(0.0), 0.0);
  EXPECT_DOUBLE_EQ(filled_area_fraction(kPi / 2), 0.5);
  EXPECT_DOUBLE_EQ(filled_area_fraction(kPi), 1.0);
  // Segment area R^2 (phi - sin phi cos phi) vs. the integral of the chord
  // width 2 sqrt(R^2 - (R - z)^2) over z in [0, H_f], by the midpoint rule.
  const double phi = 1.1;
  const double H = fill_height(phi, kR);
  const int n = 200000;
  double area = 0;
  for (int i = 0; i < n; ++i) {
    const double z = (i + 0.5) * H / n;
    area += 2 * std::sqrt(kR * kR - (kR - z) * (kR - z)) * H / n;
  }
  EXPECT_NEAR(filled_area_fraction(phi), area / (kPi * kR * kR), 1e-8);
  // Symmetric in phi, increasing in |phi|.
  EXPECT_DOUBLE_EQ(filled_area_fraction(-phi), filled_area_fraction(phi));
  EXPECT_LT(filled_area_fraction(1.0), filled_area_fraction(1.01));
}

TEST(TheoryGeometry, InvalidArgumentsThrow) {
  EXPECT_THROW(filling_angle(-0.01), std::invalid_argument);
  EXPECT_THROW(filling_angle(1.01), std::invalid_argument);
  EXPECT_THROW(filling_angle(std::nan("")), std::invalid_argument);
  EXPECT_THROW(filling_fraction(3.2), std::invalid_argument);
  EXPECT_THROW(fill_height(1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(fill_height(1.0, -0.05), std::invalid_argument);
  EXPECT_THROW(fill_height(4.0, kR), std::invalid_argument);
  EXPECT_THROW(filling_angle_from_height(-1e-9, kR), std::invalid_argument);
  EXPECT_THROW(filling_angle_from_height(2 * kR + 1e-9, kR), std::invalid_argument);
  EXPECT_THROW(filled_area_fraction(-4.0), std::invalid_argument);
}

TEST(TheoryGeometry, ErrorMessageNamesArgumentAndRange) {
  try {
    filling_angle(1.5);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("Phi"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("[0, 1]"), std::string::npos) << e.what();
  }
  try {
    filling_angle_from_height(0.2, kR);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("H_f"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("[0, 2R]"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace drumseg::theory
