// Buoyancy of one grain in the binary bed, paper Eq. 5:
//   F_B = rho_eff g V0,  rho_eff = (rho_h + rho_l)/2,
// V0 = pi d^3 / 6 the volume of a sphere of diameter d. The net vertical force
// on a grain of density rho_p is F_B - rho_p V0 g (positive = up): a heavy
// grain sinks with (rho_h - rho_l)/2 g V0 and a light grain rises with the
// same magnitude.
//
// The drive-to-buoyancy ratio compares Eq. 4 with that net force:
//   ratio = |Fbar_tau| / |F_B - m_p g| = |Fbar_tau/(m g)| m / (V0 (rho_h - rho_l)/2),
// where m is the mass used in Fbar_tau = (Fbar_tau/(m g)) m g. By default m is
// the mean grain mass rho_eff V0, so the ratio is
// |Fbar_tau/(m g)| (rho_h + rho_l)/(rho_h - rho_l), independent of d and g;
// DriveMass::heavy / ::light use m = rho_h V0 / rho_l V0 instead, giving
// |Fbar_tau/(m g)| 2 rho_p/(rho_h - rho_l).
// SI units: kg/m^3, m, m^3, m/s^2, N. Bad input throws std::invalid_argument.
#pragma once

#include "theory/wall_drive.h"

namespace drumseg::theory {

enum class Species { heavy, light };

// Which grain mass enters Fbar_tau in drive_to_buoyancy_ratio.
enum class DriveMass { mean, heavy, light };

// V0 = pi d^3 / 6 for diameter d > 0 [m].
double sphere_volume(double diameter);

// rho_eff = (rho_heavy + rho_light)/2 (Eq. 5); both densities > 0.
double effective_density(double rho_heavy, double rho_light);

// F_B = rho_eff g V0 (Eq. 5) [N]; rho_eff > 0, volume > 0, g > 0.
double buoyant_force(double rho_eff, double volume, double g = kStandardGravity);

// F_B - m_p g for a grain of the given species [N], positive = up.
// Requires rho_heavy > rho_light > 0, diameter > 0, g > 0.
double net_vertical_force(Species species, double rho_heavy, double rho_light,
                          double diameter, double g = kStandardGravity);

// |Fbar_tau(Phi)| / |F_B - m_p g| (dimensionless) at filling fraction Phi in
// [0, 1]; see above for the mass. Requires rho_heavy > rho_light > 0.
double drive_to_buoyancy_ratio(double Phi, double mu, double gamma, double rho_heavy,
                               double rho_light, DriveMass mass = DriveMass::mean);

}  // namespace drumseg::theory
