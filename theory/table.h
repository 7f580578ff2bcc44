// The table of `drumseg theory --json`, shared by the command line and the
// Python module: for each filling fraction Phi, the filling angle phi, the
// fill height H_f (drum radius R), the wall drive Fbar_tau/(m g) of Eq. 4
// with its predicted direction, and the ratio of the drive to the net
// buoyant force of Eq. 5; plus the zero crossings of Eq. 4 and the buoyancy
// constants.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "theory/paper_parameters.h"
#include "theory/wall_drive.h"

namespace drumseg::theory {

// The allowed values of a table parameter: [lo, hi], or (lo, hi] when
// lo_open. The command line's option table and validate() both use these.
struct Range {
  double lo, hi;
  bool lo_open = false;
  bool contains(double v) const { return (lo_open ? v > lo : v >= lo) && v <= hi; }
};
inline constexpr Range kMuRange{0.0, 10.0};
inline constexpr Range kGammaRange{0.0, 100.0, true};
inline constexpr Range kPhiRange{0.0, 1.0};
inline constexpr Range kDensityRange{1.0, 1e5};
inline constexpr Range kDiameterRange{1e-6, 0.1};
inline constexpr Range kGravityRange{0.1, 100.0};

// "[lo, hi]" or "(lo, hi]", each number in its shortest text (1e+05).
std::string range_text(const Range& r);

// The defaults are the paper's (paper_parameters.h).
struct TableSpec {
  double mu = kDefaultFriction;          // grain-wall friction, in kMuRange
  double gamma = kPaperGamma;            // Gamma, in kGammaRange
  std::vector<double> Phis;              // each in kPhiRange
  double rho_heavy = kSteelDensity;      // [kg/m^3], in kDensityRange, above rho_light
  double rho_light = kGlassDensity;      // [kg/m^3], in kDensityRange
  double diameter = kGrainDiameter;      // [m], in kDiameterRange
  double g = kStandardGravity;           // [m/s^2], in kGravityRange
  double R = kPaperDrumRadius;           // drum radius [m]
};

// Throws std::invalid_argument naming the first field out of range and the
// allowed range ("gamma = 0 is out of range; allowed: (0, 100]").
void validate(const TableSpec& spec);

// {mu, gamma, zero_crossings_Phi, zero_crossings_phi_rad, parameters{...},
//  buoyancy{...}, table[{Phi, phi_rad, H_f_m, Fbar_over_mg, direction,
//  drive_to_buoyancy}]}. Does not validate.
nlohmann::ordered_json table_json(const TableSpec& spec);

}  // namespace drumseg::theory
