#include "table.h"
#include "theory/number_text.h"

#include <sstream>
#include <stdexcept>
#include <string>

#include "buoyancy.h"
#include "geometry.h"
#include "wall_drive.h"

namespace drumseg::theory {
namespace {

void check_range(const std::string& key, double value, const Range& r) {
  if (!r.contains(value)) throw_out_of_range(key, value, range_text(r));
}

}  // namespace

std::string range_text(const Range& r) {
  std::string s(r.lo_open ? "(" : "[");
  s += number_text(r.lo);
  s += ", ";
  s += number_text(r.hi);
  return s + "]";
}

void validate(const TableSpec& s) {
  check_range("mu", s.mu, kMuRange);
  check_range("gamma", s.gamma, kGammaRange);
  for (const double Phi : s.Phis) check_range("Phi", Phi, kPhiRange);
  check_range("rho-heavy", s.rho_heavy, kDensityRange);
  check_range("rho-light", s.rho_light, kDensityRange);
  check_range("diameter", s.diameter, kDiameterRange);
  check_range("g", s.g, kGravityRange);
  if (!(s.rho_heavy > s.rho_light)) {
    std::ostringstream msg;
    msg << "rho-heavy = " << s.rho_heavy << " must exceed rho-light = " << s.rho_light;
    throw std::invalid_argument(msg.str());
  }
}

nlohmann::ordered_json table_json(const TableSpec& s) {
  using Json = nlohmann::ordered_json;
  const double volume = sphere_volume(s.diameter);
  const double rho_eff = effective_density(s.rho_heavy, s.rho_light);
  Json j;
  j["mu"] = s.mu;
  j["gamma"] = s.gamma;
  j["zero_crossings_Phi"] = zero_crossing_fractions(s.mu, s.gamma);
  j["zero_crossings_phi_rad"] = zero_crossing_angles(s.mu, s.gamma);
  j["parameters"] = {{"rho_heavy", s.rho_heavy}, {"rho_light", s.rho_light}, {"diameter_m", s.diameter},
                     {"g", s.g},                 {"R_m", s.R}};
  j["buoyancy"] = {
      {"rho_eff", rho_eff},
      {"V0_m3", volume},
      {"F_B_N", buoyant_force(rho_eff, volume, s.g)},
      {"net_force_heavy_N", net_vertical_force(Species::heavy, s.rho_heavy, s.rho_light, s.diameter, s.g)},
      {"net_force_light_N", net_vertical_force(Species::light, s.rho_heavy, s.rho_light, s.diameter, s.g)},
      {"drive_mass", "mean grain mass rho_eff V0"}};
  Json table = Json::array();
  for (const double Phi : s.Phis) {
    const double phi = filling_angle(Phi);
    const double drive = mean_tangential_drive_over_mg(phi, s.mu, s.gamma);
    table.push_back({{"Phi", Phi},
                     {"phi_rad", phi},
                     {"H_f_m", fill_height(phi, s.R)},
                     {"Fbar_over_mg", drive},
                     {"direction", to_string(direction_of(drive))},
                     {"drive_to_buoyancy", drive_to_buoyancy_ratio(Phi, s.mu, s.gamma, s.rho_heavy, s.rho_light)}});
  }
  j["table"] = std::move(table);
  return j;
}

}  // namespace drumseg::theory
