#include "measured_load_drive.h"
#include "theory/number_text.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace drumseg::theory {

namespace {

constexpr double kPi = std::numbers::pi;

void check(const WallLoadMap& m) {
  if (m.theta_bins < 1 || m.phase_bins < 1 ||
      m.load.size() != static_cast<size_t>(m.theta_bins) * static_cast<size_t>(m.phase_bins))
    throw std::invalid_argument("wall load map: " + std::to_string(m.load.size()) + " loads for " +
                                std::to_string(m.theta_bins) + " x " + std::to_string(m.phase_bins) +
                                " bins; allowed: theta_bins x phase_bins, both >= 1");
  for (const double v : m.load)
    if (!std::isfinite(v)) throw std::invalid_argument("wall load map: a load is not finite; allowed: finite numbers");
}

double overlap(double a0, double a1, double b0, double b1) { return std::max(0.0, std::min(a1, b1) - std::max(a0, b0)); }

// The part of phase bin p in the rise (cos psi > 0: [0, pi/2) and
// (3 pi/2, 2 pi)), as a fraction of the period.
double rise_share(int p, int bins) {
  const double a = 2 * kPi * p / bins, b = 2 * kPi * (p + 1) / bins;
  return (overlap(a, b, 0.0, kPi / 2) + overlap(a, b, 1.5 * kPi, 2 * kPi)) / (2 * kPi);
}

// int over theta in [lo, hi] of the map's phase bin p.
double theta_integral(const WallLoadMap& m, int p, double lo, double hi) {
  const double w = kPi / m.theta_bins;
  double sum = 0.0;
  for (int k = 0; k < m.theta_bins; ++k) sum += m.at(p, k) * overlap(k * w, (k + 1) * w, lo, hi);
  return sum;
}

void check_angle_and_friction(double phi, double mu) {
  if (!(phi >= 0 && phi <= kPi)) throw_out_of_range("phi", phi, "[0, pi]");
  if (!(mu >= 0) || !std::isfinite(mu)) throw_out_of_range("mu", mu, "[0, inf)");
}

}  // namespace

DriveTerms measured_load_drive_over_mg(const WallLoadMap& map, double phi, double mu, DrivePhases phases) {
  check(map);
  check_angle_and_friction(phi, mu);
  const double lower = std::min(phi, kPi / 2);
  DriveTerms t;
  for (int p = 0; p < map.phase_bins; ++p) {
    const double whole = 1.0 / map.phase_bins;
    const double rise = phases == DrivePhases::eq4 ? rise_share(p, map.phase_bins) : whole;
    const double descent = phases == DrivePhases::eq4 ? whole - rise : whole;
    t.lift += mu * rise * theta_integral(map, p, 0.0, lower);
    if (phi > kPi / 2) t.push -= mu * descent * theta_integral(map, p, kPi / 2, phi);
  }
  t.gravity = -0.5 * (1.0 - std::cos(lower));  // the descent is half the period
  return t;
}

double slip_weighted_drive_over_mg(const WallLoadMap& signed_sliding_load, double phi, double mu) {
  check(signed_sliding_load);
  check_angle_and_friction(phi, mu);
  double sum = 0.0;
  for (int p = 0; p < signed_sliding_load.phase_bins; ++p) sum -= mu * theta_integral(signed_sliding_load, p, 0.0, phi);
  return sum / signed_sliding_load.phase_bins;
}

WallLoadMap eq4_load_map(double gamma, int theta_bins, int phase_bins) {
  if (!(gamma > 0) || !std::isfinite(gamma))
    throw_out_of_range("gamma", gamma, "(0, inf)");
  if (theta_bins < 1 || phase_bins < 1 || phase_bins % 4 != 0)
    throw std::invalid_argument("eq4_load_map: theta_bins >= 1 and phase_bins a multiple of 4 (the rise's edges on bin edges)");
  WallLoadMap m{theta_bins, phase_bins, std::vector<double>(static_cast<size_t>(theta_bins) * phase_bins, 0.0)};
  const double w = kPi / theta_bins;
  for (int p = 0; p < phase_bins; ++p) {
    const bool rise = rise_share(p, phase_bins) > 0.0;
    for (int k = 0; k < theta_bins; ++k) {
      const double a = k * w, b = (k + 1) * w;
      // Bin means of Gamma cos theta (lower wall, theta < pi/2) or Gamma |cos theta| (upper).
      const double lower_part = overlap(a, b, 0.0, kPi / 2), upper_part = overlap(a, b, kPi / 2, kPi);
      double integral = 0.0;
      if (rise && lower_part > 0) integral = std::sin(std::min(b, kPi / 2)) - std::sin(a);
      if (!rise && upper_part > 0) integral = std::sin(std::max(a, kPi / 2)) - std::sin(b);
      m.load[static_cast<size_t>(p) * theta_bins + k] = gamma * integral / w;
    }
  }
  return m;
}

std::vector<double> measured_load_zero_crossings(const WallLoadMap& map, double mu, int samples) {
  if (samples < 2) throw_out_of_range("samples", samples, ">= 2");
  auto f = [&](double phi) { return measured_load_drive_over_mg(map, phi, mu).total(); };
  std::vector<double> roots;
  double a = kPi / samples, fa = f(a);
  for (int k = 2; k <= samples; ++k) {
    double b = kPi * k / samples, fb = f(b);
    if ((fa > 0) != (fb > 0)) {
      double lo = a, hi = b, flo = fa;
      while (hi - lo > 1e-12) {
        const double mid = 0.5 * (lo + hi), fm = f(mid);
        if ((fm > 0) == (flo > 0)) lo = mid, flo = fm;
        else hi = mid;
      }
      roots.push_back(0.5 * (lo + hi));
    }
    a = b, fa = fb;
  }
  return roots;
}

}  // namespace drumseg::theory
