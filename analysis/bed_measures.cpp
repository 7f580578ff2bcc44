#include "bed_measures.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "sim/species.h"

#include "theory/geometry.h"

namespace drumseg::analysis {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

MassCentres mass_centres(const std::vector<int>& species, const std::vector<double>& x,
                         const std::vector<double>& z) {
  if (x.size() != species.size() || z.size() != species.size())
    throw std::invalid_argument("mass_centres: species, x and z differ in length");
  double sx[2] = {0, 0}, sz[2] = {0, 0};
  long n[2] = {0, 0};
  for (size_t i = 0; i < species.size(); ++i) {
    const int s = species[i] == sim::kHeavy ? sim::kHeavy : sim::kLight;  // [sim::kLight], [sim::kHeavy]
    sx[s] += x[i];
    sz[s] += z[i];
    ++n[s];
  }
  MassCentres c{};
  c.n_light = n[0];
  c.n_heavy = n[1];
  c.z_light = n[0] ? sz[0] / n[0] : kNaN;
  c.x_light = n[0] ? sx[0] / n[0] : kNaN;
  c.z_heavy = n[1] ? sz[1] / n[1] : kNaN;
  c.x_heavy = n[1] ? sx[1] / n[1] : kNaN;
  return c;
}

MeasuredFilling measured_filling(const std::vector<double>& x, const std::vector<double>& z,
                                 const std::vector<double>& radius, double R, double wall_band) {
  if (z.size() != x.size() || radius.size() != x.size())
    throw std::invalid_argument("measured_filling: x, z and radius differ in length");
  if (!(R > 0) || !(wall_band > 0)) throw std::invalid_argument("measured_filling: need R > 0 and wall_band > 0");
  double top[2] = {-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  long count = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    const double dz = z[i] - R;
    const double rho2 = x[i] * x[i] + dz * dz;
    const double inner = R - wall_band * 2.0 * radius[i];
    if (inner > 0 && rho2 <= inner * inner) continue;
    ++count;
    const int side = x[i] >= 0 ? 1 : 0;
    top[side] = std::max(top[side], z[i] + radius[i]);
  }
  MeasuredFilling f{kNaN, kNaN, kNaN, count};
  if (count == 0) return f;
  const bool l = std::isfinite(top[0]), r = std::isfinite(top[1]);
  f.height = l && r ? 0.5 * (top[0] + top[1]) : (l ? top[0] : top[1]);
  f.height = std::clamp(f.height, 0.0, 2.0 * R);
  f.phi = theory::filling_angle_from_height(f.height, R);
  f.Phi = theory::filling_fraction(f.phi);
  return f;
}

double nominal_filling_fraction(const std::vector<double>& radius, double R, double T, double packing) {
  if (!(R > 0) || !(T > 0) || !(packing > 0 && packing <= 1))
    throw std::invalid_argument("nominal_filling_fraction: need R > 0, T > 0 and packing in (0, 1]");
  double volume = 0;
  for (const double r : radius) volume += 4.0 / 3.0 * std::numbers::pi * r * r * r;
  const double target = volume / (packing * T) / (std::numbers::pi * R * R);
  if (target >= 1) return 1.0;
  double lo = 0, hi = 1;
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (lo + hi);
    (theory::filled_area_fraction(std::numbers::pi * mid) < target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace drumseg::analysis
