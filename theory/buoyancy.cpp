#include "theory/buoyancy.h"
#include "theory/number_text.h"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "theory/geometry.h"

namespace drumseg::theory {
namespace {

void require_positive(const char* name, double value, const char* unit) {
  if (!(value > 0) || !std::isfinite(value)) throw_out_of_range(name, value, std::string("(0, inf) ") + unit);
}

void require_pair(double rho_heavy, double rho_light) {
  require_positive("rho_heavy", rho_heavy, "kg/m^3");
  require_positive("rho_light", rho_light, "kg/m^3");
  if (!(rho_heavy > rho_light)) {
    std::ostringstream msg;
    msg << "rho_heavy = " << rho_heavy << " must exceed rho_light = " << rho_light;
    throw std::invalid_argument(msg.str());
  }
}

}  // namespace

double sphere_volume(double diameter) {
  require_positive("diameter", diameter, "m");
  return std::numbers::pi * diameter * diameter * diameter / 6.0;
}

double effective_density(double rho_heavy, double rho_light) {
  require_positive("rho_heavy", rho_heavy, "kg/m^3");
  require_positive("rho_light", rho_light, "kg/m^3");
  return 0.5 * (rho_heavy + rho_light);
}

double buoyant_force(double rho_eff, double volume, double g) {
  require_positive("rho_eff", rho_eff, "kg/m^3");
  require_positive("volume", volume, "m^3");
  require_positive("g", g, "m/s^2");
  return rho_eff * g * volume;
}

double net_vertical_force(Species species, double rho_heavy, double rho_light, double diameter,
                          double g) {
  require_pair(rho_heavy, rho_light);
  const double volume = sphere_volume(diameter);
  const double rho_grain = species == Species::heavy ? rho_heavy : rho_light;
  return buoyant_force(effective_density(rho_heavy, rho_light), volume, g) - rho_grain * volume * g;
}

double drive_to_buoyancy_ratio(double Phi, double mu, double gamma, double rho_heavy,
                               double rho_light, DriveMass mass) {
  require_pair(rho_heavy, rho_light);
  const double drive = std::abs(mean_tangential_drive_over_mg(filling_angle(Phi), mu, gamma));
  double rho_mass = 0;
  switch (mass) {
    case DriveMass::mean: rho_mass = effective_density(rho_heavy, rho_light); break;
    case DriveMass::heavy: rho_mass = rho_heavy; break;
    case DriveMass::light: rho_mass = rho_light; break;
  }
  // m g |Fbar/mg| / (V0 g (rho_h - rho_l)/2); V0 and g cancel.
  return drive * rho_mass / (0.5 * (rho_heavy - rho_light));
}

}  // namespace drumseg::theory
