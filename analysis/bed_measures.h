// Measures of the bed in one frame, pure functions on drum-frame arrays
// (DESIGN.md coordinates: x horizontal, z up from the drum bottom, circle
// centre (0, R)).
//
// Mass centres (paper, Sec. 3): z̄_p = (1/N_p) sum_i z_i and x̄_p likewise,
// p = heavy, light; NaN for a species with no grains.
//
// Measured filling: the wall layer is the grains whose centre lies within
// wall_band grain diameters of the cylinder, R - rho_i < wall_band * 2 r_i
// (rho_i = distance from the drum axis). On each half (x < 0, x >= 0) the
// fill height is the top of the highest wall-layer grain, max(z_i + r_i);
// H_f is the mean of the two halves (one half alone if the other has no wall
// grains), phi = acos(1 - H_f/R) in [0, pi] and Phi = phi/pi (theory/
// geometry.h). NaN when no grain touches the wall layer.
//
// Nominal filling from the grain volume: the bed's cross-section area is
// sum_i (4/3 pi r_i^3) / (packing T_c); Phi_nominal solves
// filled_area_fraction(pi Phi) = area / (pi R^2).
#pragma once

#include <string>
#include <vector>

namespace drumseg::analysis {

struct MassCentres {
  double z_heavy, z_light, x_heavy, x_light;  // [m]
  long n_heavy, n_light;
};

MassCentres mass_centres(const std::vector<int>& species, const std::vector<double>& x,
                         const std::vector<double>& z);

struct MeasuredFilling {
  double height;  // H_f [m]
  double phi;     // [rad]
  double Phi;
  long wall_grains;
};

// summary.json's and report.json's "filling" (json_fields.h): the measured
// filling of a window (means; NaN without wall grains) and the nominal Phi
// with where it came from.
struct Filling {
  double nominal_Phi = 0;
  std::string nominal_Phi_source;
  double Phi = 0, phi = 0, height = 0;  // Phi, phi [rad], H_f [m]
  long wall_grains = 0;
};

MeasuredFilling measured_filling(const std::vector<double>& x, const std::vector<double>& z,
                                 const std::vector<double>& radius, double drum_radius, double wall_band = 1.5);

// Phi from the grains' total volume at the given packing fraction (0, 1];
// throws std::invalid_argument for bad arguments; 1 when the grains overfill.
double nominal_filling_fraction(const std::vector<double>& radius, double drum_radius, double drum_thickness,
                                double packing = 0.6);

}  // namespace drumseg::analysis
