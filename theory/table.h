// The table of `drumseg theory --json`, shared by the command line and the
// Python module: for each filling fraction Phi, the filling angle phi, the
// fill height H_f (drum radius R), the wall drive Fbar_tau/(m g) of Eq. 4
// with its predicted direction, and the ratio of the drive to the net
// buoyant force of Eq. 5; plus the zero crossings of Eq. 4 and the buoyancy
// constants.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

namespace drumseg::theory {

struct TableSpec {
  double mu = 0.28;            // grain-wall friction, in [0, 10]
  double gamma = 2.4;          // Gamma, in (0, 100]
  std::vector<double> Phis;    // each in [0, 1]
  double rho_heavy = 7900;     // [kg/m^3], in [1, 1e5], above rho_light
  double rho_light = 2500;     // [kg/m^3], in [1, 1e5]
  double diameter = 0.004;     // [m], in [1e-6, 0.1]
  double g = 9.8;              // [m/s^2], in [0.1, 100]
  double R = 0.05;             // drum radius [m], the paper's drum (2R = 100 mm)
};

// Throws std::invalid_argument naming the first field out of range and the
// allowed range ("gamma = 0 is out of range; allowed: (0, 100]").
void validate(const TableSpec& spec);

// {mu, gamma, zero_crossings_Phi, zero_crossings_phi_rad, parameters{...},
//  buoyancy{...}, table[{Phi, phi_rad, H_f_m, Fbar_over_mg, direction,
//  drive_to_buoyancy}]}. Does not validate.
nlohmann::ordered_json table_json(const TableSpec& spec);

}  // namespace drumseg::theory
