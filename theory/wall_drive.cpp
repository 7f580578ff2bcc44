#include "theory/wall_drive.h"
#include "theory/number_text.h"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "theory/geometry.h"

namespace drumseg::theory {
namespace {

constexpr double kPi = std::numbers::pi;

[[noreturn]] void reject(const char* name, double value, const char* range) { throw_out_of_range(name, value, range); }

void check_parameters(double mu, double gamma) {
  if (!(mu >= 0) || !std::isfinite(mu)) reject("mu", mu, "[0, inf)");
  if (!(gamma > 0) || !std::isfinite(gamma)) reject("gamma", gamma, "(0, inf)");
}

// Eq. 4 / (m g) without argument checks.
double drive_over_mg(double phi, double mu_gamma) {
  if (phi <= kPi / 2) return 0.5 * (mu_gamma * std::sin(phi) + std::cos(phi) - 1.0);  // Eq. 4a
  return 0.5 * (mu_gamma * std::sin(phi) - 1.0);                                      // Eq. 4b
}

}  // namespace

double mean_tangential_drive_over_mg(double phi, double mu, double gamma) {
  if (!(phi >= 0 && phi <= kPi)) reject("phi", phi, "[0, pi] (right half of the drum)");
  check_parameters(mu, gamma);
  return drive_over_mg(phi, mu * gamma);
}

DriveTerms drive_terms_over_mg(double phi, double mu, double gamma) {
  if (!(phi >= 0 && phi <= kPi)) reject("phi", phi, "[0, pi] (right half of the drum)");
  check_parameters(mu, gamma);
  DriveTerms t;
  const bool upper = phi > kPi / 2;
  t.lift = 0.5 * mu * gamma * (upper ? 1.0 : std::sin(phi));
  t.push = upper ? -0.5 * mu * gamma * (1.0 - std::sin(phi)) : 0.0;
  t.gravity = upper ? -0.5 : -0.5 * (1.0 - std::cos(phi));
  return t;
}

double mean_tangential_drive(double phi, double mu, double gamma, double mass, double g) {
  if (!(mass > 0) || !std::isfinite(mass)) reject("mass", mass, "(0, inf) kg");
  if (!(g > 0) || !std::isfinite(g)) reject("g", g, "(0, inf) m/s^2");
  return mass * g * mean_tangential_drive_over_mg(phi, mu, gamma);
}

std::vector<double> zero_crossing_angles(double mu, double gamma) {
  check_parameters(mu, gamma);
  const double mu_gamma = mu * gamma;
  std::vector<double> roots;
  if (mu_gamma == 0) return roots;  // drive = (cos phi - 1)/2 <= 0: only the trivial zero
  if (mu_gamma <= 1) {
    roots.push_back(2.0 * std::atan(mu_gamma));  // Eq. 4a: tan(phi/2) = mu Gamma
  } else {
    roots.push_back(kPi - std::asin(1.0 / mu_gamma));  // Eq. 4b: sin phi = 1/(mu Gamma)
  }
  return roots;
}

std::vector<double> zero_crossing_fractions(double mu, double gamma) {
  std::vector<double> fractions;
  for (const double phi : zero_crossing_angles(mu, gamma)) fractions.push_back(filling_fraction(phi));
  return fractions;
}

std::vector<double> zero_crossing_angles_bracketed(double mu, double gamma, int samples) {
  check_parameters(mu, gamma);
  if (samples < 2) reject("samples", samples, "[2, inf)");
  const double mu_gamma = mu * gamma;
  auto f = [&](double phi) { return drive_over_mg(phi, mu_gamma); };
  auto at = [&](int k) { return kPi * static_cast<double>(k) / samples; };

  std::vector<double> roots;
  double a = at(1), fa = f(a);
  if (fa == 0) roots.push_back(a);
  for (int k = 2; k <= samples; ++k) {
    const double b = at(k), fb = f(b);
    if (fb == 0) {
      roots.push_back(b);
    } else if (fa != 0 && std::signbit(fa) != std::signbit(fb)) {
      double lo = a, hi = b, flo = fa;
      while (true) {
        const double mid = 0.5 * (lo + hi);
        if (mid <= lo || mid >= hi) break;
        const double fm = f(mid);
        if (fm == 0) {
          lo = hi = mid;
          break;
        }
        if (std::signbit(fm) == std::signbit(flo)) {
          lo = mid;
          flo = fm;
        } else {
          hi = mid;
        }
      }
      roots.push_back(0.5 * (lo + hi));
    }
    a = b;
    fa = fb;
  }
  return roots;
}

std::string to_string(Direction direction) {
  switch (direction) {
    case Direction::ccw: return "ccw";
    case Direction::cw: return "cw";
    case Direction::none: return "none";
  }
  throw std::invalid_argument("direction: not a Direction value");
}

Direction direction_of(double drive_over_mg) {
  if (std::isnan(drive_over_mg)) throw std::invalid_argument("drive_over_mg is NaN");
  if (drive_over_mg > kDirectionTolerance) return Direction::ccw;
  if (drive_over_mg < -kDirectionTolerance) return Direction::cw;
  return Direction::none;
}

Direction predicted_direction(double Phi, double mu, double gamma) {
  return direction_of(mean_tangential_drive_over_mg(filling_angle(Phi), mu, gamma));
}

}  // namespace drumseg::theory
