#include "theory/geometry.h"
#include "theory/number_text.h"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

namespace drumseg::theory {
namespace {

constexpr double kPi = std::numbers::pi;

void require_in(const char* name, double value, double lo, double hi, const char* range) {
  if (!(value >= lo && value <= hi)) throw_out_of_range(name, value, range);
}

void require_radius(double R) {
  if (!(R > 0) || !std::isfinite(R)) throw_out_of_range("R", R, "R > 0 (finite, metres)");
}

}  // namespace

double filling_fraction(double phi) {
  require_in("phi", phi, -kPi, kPi, "[-pi, pi]");
  return std::abs(phi) / kPi;
}

double filling_angle(double Phi) {
  require_in("Phi", Phi, 0.0, 1.0, "[0, 1]");
  return kPi * Phi;
}

double fill_height(double phi, double R) {
  require_in("phi", phi, -kPi, kPi, "[-pi, pi]");
  require_radius(R);
  return R * (1.0 - std::cos(phi));
}

double filling_angle_from_height(double H_f, double R) {
  require_radius(R);
  if (!(H_f >= 0 && H_f <= 2 * R)) throw_out_of_range("H_f", H_f, "[0, 2R] = [0, " + number_text(2 * R) + "]");
  return std::acos(1.0 - H_f / R);
}

double filled_area_fraction(double phi) {
  require_in("phi", phi, -kPi, kPi, "[-pi, pi]");
  const double a = std::abs(phi);
  return (a - std::sin(a) * std::cos(a)) / kPi;
}

}  // namespace drumseg::theory
