// Eq. 5 (theory/buoyancy.h): buoyant force, net force per species and the
// drive-to-buoyancy ratio.
#include "theory/buoyancy.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "theory/geometry.h"

namespace drumseg::theory {
namespace {

constexpr double kRhoH = 7900, kRhoL = 2500, kD = 0.004, kG = 9.8;

TEST(TheoryBuoyancy, SphereVolumeAndEffectiveDensity) {
  EXPECT_DOUBLE_EQ(sphere_volume(0.004), std::numbers::pi * 6.4e-8 / 6);
  EXPECT_DOUBLE_EQ(sphere_volume(2.0), 4.0 / 3.0 * std::numbers::pi);
  EXPECT_DOUBLE_EQ(effective_density(kRhoH, kRhoL), 5200.0);
}

TEST(TheoryBuoyancy, BuoyantForceIsRhoEffGV0) {
  const double V0 = sphere_volume(kD);
  // 5200 kg/m^3 x 9.8 m/s^2 x pi (4 mm)^3 / 6.
  EXPECT_NEAR(buoyant_force(5200.0, V0, kG), 1.7076860e-3, 1e-9);
  EXPECT_NEAR(buoyant_force(5200.0, V0), 1.7076860e-3, 1e-9);
  EXPECT_NEAR(buoyant_force(5200.0, V0, 1.62), 2.8229095e-4, 1e-11);  // g on the Moon
}

TEST(TheoryBuoyancy, HeavySinksLightRisesWithEqualMagnitude) {
  const double V0 = sphere_volume(kD);
  const double heavy = net_vertical_force(Species::heavy, kRhoH, kRhoL, kD, kG);
  const double light = net_vertical_force(Species::light, kRhoH, kRhoL, kD, kG);
  EXPECT_LT(heavy, 0.0);
  EXPECT_GT(light, 0.0);
  EXPECT_NEAR(heavy, -light, 1e-18);
  EXPECT_NEAR(light, 0.5 * (kRhoH - kRhoL) * kG * V0, 1e-15);
}

TEST(TheoryBuoyancy, RatioWithMeanMassIsDriveTimesDensityFactor) {
  for (const double Phi : {0.1, 0.3767, 0.5, 0.73, 0.95}) {
    const double drive = std::abs(mean_tangential_drive_over_mg(filling_angle(Phi), 0.28, 2.4));
    const double ratio = drive_to_buoyancy_ratio(Phi, 0.28, 2.4, kRhoH, kRhoL);
    EXPECT_NEAR(ratio, drive * (kRhoH + kRhoL) / (kRhoH - kRhoL), 1e-14) << "Phi = " << Phi;
    // Same number from the forces in newtons, m = rho_eff V0.
    const double m = effective_density(kRhoH, kRhoL) * sphere_volume(kD);
    const double fbar = mean_tangential_drive(filling_angle(Phi), 0.28, 2.4, m, kG);
    const double fnet = net_vertical_force(Species::light, kRhoH, kRhoL, kD, kG);
    EXPECT_NEAR(ratio, std::abs(fbar) / std::abs(fnet), 1e-12) << "Phi = " << Phi;
  }
  EXPECT_NEAR(drive_to_buoyancy_ratio(0.73, 0.28, 2.4, kRhoH, kRhoL), 0.248 * 10400.0 / 5400.0, 2e-3);
}

// At Phi = 0.9 Eq. 4b gives |F/mg| = (1 - 0.672 sin 0.9 pi) / 2 = 0.3961703;
// with m = rho V0 of one species over (rho_h - rho_l) g V0 / 2:
// x 2 (7900) / 5400 and x 2 (2500) / 5400.
TEST(TheoryBuoyancy, RatioPerSpeciesMass) {
  EXPECT_NEAR(drive_to_buoyancy_ratio(0.9, 0.28, 2.4, kRhoH, kRhoL, DriveMass::heavy), 1.1591649, 1e-6);
  EXPECT_NEAR(drive_to_buoyancy_ratio(0.9, 0.28, 2.4, kRhoH, kRhoL, DriveMass::light), 0.3668243, 1e-6);
}

TEST(TheoryBuoyancy, RatioVanishesAtDriveZero) {
  EXPECT_NEAR(drive_to_buoyancy_ratio(2 * std::atan(0.28 * 2.4) / std::numbers::pi, 0.28, 2.4,
                                      kRhoH, kRhoL),
              0.0, 1e-14);
  EXPECT_EQ(drive_to_buoyancy_ratio(0.0, 0.28, 2.4, kRhoH, kRhoL), 0.0);
}

TEST(TheoryBuoyancy, InvalidArgumentsThrow) {
  EXPECT_THROW(sphere_volume(0.0), std::invalid_argument);
  EXPECT_THROW(sphere_volume(-0.004), std::invalid_argument);
  EXPECT_THROW(effective_density(-1.0, kRhoL), std::invalid_argument);
  EXPECT_THROW(buoyant_force(5200.0, sphere_volume(kD), 0.0), std::invalid_argument);
  EXPECT_THROW(net_vertical_force(Species::heavy, kRhoL, kRhoH, kD), std::invalid_argument);
  EXPECT_THROW(net_vertical_force(Species::heavy, kRhoH, kRhoH, kD), std::invalid_argument);
  EXPECT_THROW(drive_to_buoyancy_ratio(1.5, 0.28, 2.4, kRhoH, kRhoL), std::invalid_argument);
  EXPECT_THROW(drive_to_buoyancy_ratio(0.5, 0.28, 2.4, kRhoL, kRhoH), std::invalid_argument);
  try {
    sphere_volume(-1.0);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("diameter"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace drumseg::theory
