// Eq. 4 (theory/wall_drive.h): the closed forms against GSL quadrature of the
// un-averaged double integrals over wall angle theta and time t, continuity
// at phi = pi/2, the zero crossings, directions and the paper's numbers.
#include "theory/wall_drive.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <stdexcept>

#include "theory/geometry.h"

namespace drumseg::theory {
namespace {

constexpr double kPi = std::numbers::pi;

// Adaptive GSL quadrature (QAGS) of f over [a, b] to 1e-13 absolute/relative.
double integrate(const std::function<double(double)>& f, double a, double b) {
  if (a == b) return 0.0;
  gsl_integration_workspace* ws = gsl_integration_workspace_alloc(1000);
  gsl_function gf;
  gf.function = [](double x, void* p) { return (*static_cast<const std::function<double(double)>*>(p))(x); };
  gf.params = const_cast<std::function<double(double)>*>(&f);
  double result = 0, error = 0;
  const int status = gsl_integration_qags(&gf, a, b, 1e-13, 1e-13, 1000, ws, &result, &error);
  gsl_integration_workspace_free(ws);
  EXPECT_EQ(status, GSL_SUCCESS) << gsl_strerror(status);
  return result;
}

// (1/T) [ int_0^T_U dt int_0^min(phi,pi/2) mu m g Gamma cos(theta) dtheta
//       - int_0^T_D dt int_0^min(phi,pi/2) m g sin(theta) dtheta
//       - int_0^T_D dt int_pi/2^phi mu m g Gamma |cos(theta)| dtheta ] / (m g),
// T_U = T_D = T/2, the integrands of Eq. 4a/4b before averaging.
// upper_wall_abs = false takes the upper-wall friction with cos(theta) instead.
struct QuadratureTerms {
  double lift, fall, push;  // the three integrals / (T m g)
};
QuadratureTerms quadrature_terms_over_mg(double phi, double mu, double gamma, bool upper_wall_abs = true) {
  const double T = 1.0 / 20.0;  // f = 20 Hz; the average does not depend on T
  const double t_up = T / 2, t_down = T / 2;
  const double m = 1.3e-4, g = 9.8;
  const double lower_end = std::min(phi, kPi / 2);

  auto over_time = [&](double duration, const std::function<double(double)>& force_at_t) {
    return integrate(force_at_t, 0.0, duration);
  };
  const double lift = over_time(t_up, [&](double) {
    return integrate([&](double th) { return mu * m * g * gamma * std::cos(th); }, 0.0, lower_end);
  });
  const double fall = over_time(t_down, [&](double) {
    return integrate([&](double th) { return m * g * std::sin(th); }, 0.0, lower_end);
  });
  double push = 0;
  if (phi > kPi / 2) {
    push = over_time(t_down, [&](double) {
      return integrate(
          [&](double th) {
            const double c = upper_wall_abs ? std::abs(std::cos(th)) : std::cos(th);
            return mu * m * g * gamma * c;
          },
          kPi / 2, phi);
    });
  }
  return {lift / T / (m * g), fall / T / (m * g), push / T / (m * g)};
}

double quadrature_drive_over_mg(double phi, double mu, double gamma, bool upper_wall_abs = true) {
  const QuadratureTerms q = quadrature_terms_over_mg(phi, mu, gamma, upper_wall_abs);
  return q.lift - q.fall - q.push;
}

TEST(TheoryWallDrive, ClosedFormMatchesQuadratureOfIntegrand) {
  for (const double mu : {0.0, 0.1, 0.28, 0.5, 1.0}) {
    for (const double gamma : {0.5, 2.4, 5.0}) {
      for (int i = 0; i <= 36; ++i) {
        const double phi = kPi * i / 36.0;
        const double closed = mean_tangential_drive_over_mg(phi, mu, gamma);
        const double numeric = quadrature_drive_over_mg(phi, mu, gamma);
        EXPECT_NEAR(closed, numeric, 1e-10 * std::max(1.0, std::abs(numeric)))
            << "phi = " << phi << ", mu = " << mu << ", gamma = " << gamma;
      }
    }
  }
}

TEST(TheoryWallDrive, FrictionAndGravityTermsMatchTheirIntegrals) {
  for (const double mu : {0.0, 0.1, 0.28, 1.0}) {
    for (const double gamma : {0.5, 2.4}) {
      for (int i = 0; i <= 36; ++i) {
        const double phi = kPi * i / 36.0;
        const DriveTerms t = drive_terms_over_mg(phi, mu, gamma);
        const QuadratureTerms q = quadrature_terms_over_mg(phi, mu, gamma);
        EXPECT_NEAR(t.lift, q.lift, 1e-10) << "phi = " << phi << ", mu = " << mu;
        EXPECT_NEAR(t.push, -q.push, 1e-10) << "phi = " << phi << ", mu = " << mu;
        EXPECT_NEAR(t.friction(), 0.5 * mu * gamma * std::sin(phi), 1e-15) << "phi = " << phi;
        EXPECT_NEAR(t.gravity, -q.fall, 1e-10) << "phi = " << phi;
        EXPECT_NEAR(t.total(), mean_tangential_drive_over_mg(phi, mu, gamma), 1e-15);
      }
    }
  }
  // Above pi/2 gravity stays at its value at pi/2: Eq. 4b counts no weight on the upper wall.
  EXPECT_DOUBLE_EQ(drive_terms_over_mg(2.5, 0.28, 2.4).gravity, -0.5);
  EXPECT_EQ(drive_terms_over_mg(1.0, 0.28, 2.4).push, 0.0);
  EXPECT_THROW(drive_terms_over_mg(-0.1, 0.28, 2.4), std::invalid_argument);
  EXPECT_THROW(drive_terms_over_mg(1.0, -0.1, 2.4), std::invalid_argument);
}

TEST(TheoryWallDrive, UpperWallNeedsAbsCosToReachEq4b) {
  // With a signed cos(theta) the quadrature differs from the printed 4b by
  // mu Gamma (1 - sin phi), which is > 0 on (pi/2, pi].
  const double mu = 0.28, gamma = 2.4, phi = 2.5;
  const double signed_cos = quadrature_drive_over_mg(phi, mu, gamma, /*upper_wall_abs=*/false);
  const double closed = mean_tangential_drive_over_mg(phi, mu, gamma);
  EXPECT_NEAR(signed_cos - closed, mu * gamma * (1 - std::sin(phi)), 1e-10);
  EXPECT_GT(std::abs(signed_cos - closed), 0.1);
}

// Eq. 4 in newtons: m g (0.672 sin 1 + cos 1 - 1) / 2 (4a, phi = 1 rad) and
// m g (0.24 sin 2 - 1) / 2 (4b, phi = 2 rad, mu = 0.1), m = 0.2 g.
TEST(TheoryWallDrive, NewtonVersionScalesByMassAndGravity) {
  const double m = 2.0e-4;
  EXPECT_NEAR(mean_tangential_drive(1.0, 0.28, 2.4, m), 1.0365539e-4, 1e-10);
  EXPECT_NEAR(mean_tangential_drive(2.0, 0.1, 2.4, m, 9.81), -7.6691501e-4, 1e-10);
}

TEST(TheoryWallDrive, ContinuousAtHalfPi) {
  for (const double mu : {0.0, 0.1, 0.28, 1.0}) {
    const double gamma = 2.4;
    const double at = mean_tangential_drive_over_mg(kPi / 2, mu, gamma);
    const double above = mean_tangential_drive_over_mg(std::nextafter(kPi / 2, 4.0), mu, gamma);
    EXPECT_NEAR(at, 0.5 * (mu * gamma - 1), 1e-15);
    EXPECT_NEAR(at, above, 1e-14) << "mu = " << mu;
  }
}

TEST(TheoryWallDrive, LimitingValues) {
  EXPECT_EQ(mean_tangential_drive_over_mg(0.0, 0.28, 2.4), 0.0);  // no wetted wall
  // At phi = pi the lift term vanishes (sin pi = 0): -1/2 whatever mu Gamma.
  EXPECT_NEAR(mean_tangential_drive_over_mg(kPi, 0.28, 2.4), -0.5, 1e-15);
  EXPECT_NEAR(mean_tangential_drive_over_mg(kPi, 3.0, 2.4), -0.5, 1e-14);
}

TEST(TheoryWallDrive, LowerBranchZeroAtTwiceAtanMuGamma) {
  for (const double mu : {0.05, 0.1, 0.28, 0.4}) {
    const double gamma = 2.4;
    const double phi_star = 2 * std::atan(mu * gamma);
    ASSERT_LE(phi_star, kPi / 2);
    EXPECT_NEAR(mean_tangential_drive_over_mg(phi_star, mu, gamma), 0.0, 1e-15);
    EXPECT_GT(mean_tangential_drive_over_mg(phi_star - 1e-6, mu, gamma), 0.0);
    EXPECT_LT(mean_tangential_drive_over_mg(phi_star + 1e-6, mu, gamma), 0.0);
    const auto roots = zero_crossing_angles(mu, gamma);
    ASSERT_EQ(roots.size(), 1u);
    EXPECT_DOUBLE_EQ(roots[0], phi_star);
  }
}

TEST(TheoryWallDrive, UpperBranchZeroWhenMuGammaAboveOne) {
  const double mu = 0.5, gamma = 2.4;  // mu Gamma = 1.2
  const auto roots = zero_crossing_angles(mu, gamma);
  ASSERT_EQ(roots.size(), 1u);
  EXPECT_GT(roots[0], kPi / 2);
  EXPECT_NEAR(std::sin(roots[0]), 1 / (mu * gamma), 1e-15);
  EXPECT_NEAR(mean_tangential_drive_over_mg(roots[0], mu, gamma), 0.0, 1e-15);
}

TEST(TheoryWallDrive, AnalyticCrossingsAgreeWithBracketing) {
  for (const double mu : {0.0, 0.02, 0.1, 0.28, 0.41, 0.5, 1.0, 3.0}) {
    for (const double gamma : {1.0, 2.4, 2.5, 4.0}) {
      const auto analytic = zero_crossing_angles(mu, gamma);
      const auto bracketed = zero_crossing_angles_bracketed(mu, gamma);
      ASSERT_EQ(analytic.size(), bracketed.size()) << "mu = " << mu << ", gamma = " << gamma;
      for (size_t i = 0; i < analytic.size(); ++i) {
        EXPECT_NEAR(analytic[i], bracketed[i], 1e-12) << "mu = " << mu << ", gamma = " << gamma;
        EXPECT_GT(analytic[i], 0.0);
        EXPECT_LE(analytic[i], kPi);
      }
    }
  }
}

TEST(TheoryWallDrive, PaperNumbersMu028Gamma24) {
  const auto Phi = zero_crossing_fractions(0.28, 2.4);
  ASSERT_EQ(Phi.size(), 1u);
  EXPECT_NEAR(Phi[0], 0.3767, 1e-4);
  EXPECT_DOUBLE_EQ(Phi[0], 2 * std::atan(0.28 * 2.4) / kPi);
  EXPECT_NEAR(mean_tangential_drive_over_mg(filling_angle(0.73), 0.28, 2.4), -0.248, 1e-3);
  // parameters.md: Phi* = 0.150 for mu = 0.1.
  EXPECT_NEAR(zero_crossing_fractions(0.1, 2.4).at(0), 0.150, 1e-3);
}

TEST(TheoryWallDrive, ZeroFrictionGivesNoPositiveDrive) {
  for (int i = 0; i <= 1000; ++i) {
    const double phi = kPi * i / 1000.0;
    EXPECT_LE(mean_tangential_drive_over_mg(phi, 0.0, 2.4), 0.0) << "phi = " << phi;
  }
  EXPECT_TRUE(zero_crossing_angles(0.0, 2.4).empty());
  EXPECT_EQ(predicted_direction(0.3, 0.0, 2.4), Direction::cw);
}

TEST(TheoryWallDrive, Directions) {
  EXPECT_EQ(to_string(Direction::ccw), "ccw");
  EXPECT_EQ(to_string(Direction::cw), "cw");
  EXPECT_EQ(to_string(Direction::none), "none");
  EXPECT_EQ(predicted_direction(0.2, 0.28, 2.4), Direction::ccw);
  EXPECT_EQ(predicted_direction(0.73, 0.28, 2.4), Direction::cw);
  EXPECT_EQ(predicted_direction(0.0, 0.28, 2.4), Direction::none);
  EXPECT_EQ(direction_of(0.5 * kDirectionTolerance), Direction::none);
  EXPECT_EQ(direction_of(-0.5 * kDirectionTolerance), Direction::none);
  EXPECT_EQ(direction_of(2 * kDirectionTolerance), Direction::ccw);
  EXPECT_EQ(direction_of(-2 * kDirectionTolerance), Direction::cw);
}

TEST(TheoryWallDrive, InvalidArgumentsThrow) {
  EXPECT_THROW(mean_tangential_drive_over_mg(-0.1, 0.28, 2.4), std::invalid_argument);
  EXPECT_THROW(mean_tangential_drive_over_mg(3.2, 0.28, 2.4), std::invalid_argument);
  EXPECT_THROW(mean_tangential_drive_over_mg(1.0, -0.1, 2.4), std::invalid_argument);
  EXPECT_THROW(mean_tangential_drive_over_mg(1.0, 0.28, 0.0), std::invalid_argument);
  EXPECT_THROW(mean_tangential_drive_over_mg(1.0, std::nan(""), 2.4), std::invalid_argument);
  EXPECT_THROW(mean_tangential_drive(1.0, 0.28, 2.4, 0.0), std::invalid_argument);
  EXPECT_THROW(mean_tangential_drive(1.0, 0.28, 2.4, 1e-4, -9.8), std::invalid_argument);
  EXPECT_THROW(zero_crossing_angles(-1.0, 2.4), std::invalid_argument);
  EXPECT_THROW(zero_crossing_angles_bracketed(0.28, 2.4, 1), std::invalid_argument);
  EXPECT_THROW(predicted_direction(1.2, 0.28, 2.4), std::invalid_argument);
  EXPECT_THROW(direction_of(std::nan("")), std::invalid_argument);
  try {
    mean_tangential_drive_over_mg(1.0, -0.1, 2.4);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("mu"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace drumseg::theory
