// Eq. 4 with the load a run measured (theory/measured_load_drive.h) from its
// wall-force map (wall_forces.h): per (theta, psi) bin of the right half,
// the mean normal force per wall contact over the mean weight of the grains
// in that theta bin (m̄_k g; a map without masses, the in-situ one, uses the
// grains' mean mass), an empty bin counting as no load. Its lift, push and
// weight at the measured filling angle stand beside Eq. 4's, and its zero
// crossings beside Eq. 4's phi* (the sliding limit, as Eq. 4). The phases
// are Eq. 4's: the lower wall's friction counts during the rise only, the
// upper wall's during the descent only. On drumseg's beds the lower wall
// carries the bed's weight (a poured A: lift 5.96 m g where Eq. 4 has 0.34),
// so this drive is ccw at every phi and has no crossing. whole_period counts
// each wall's friction over the whole period instead (the measured load
// says when a wall is loaded).
#pragma once

#include <optional>
#include <vector>

#include "theory/measured_load_drive.h"
#include "wall_forces.h"

namespace drumseg::analysis {

struct WallLoadDrive {
  double phi = 0.0;                       // the filling angle it is evaluated at [rad]
  double mu = 0.0;                        // the grain-wall friction used
  theory::DriveTerms terms;               // over m g, Eq. 4's phases
  theory::DriveTerms whole_period;        // each wall's friction over the whole period
  std::vector<double> zero_crossings;     // filling angles [rad], ascending
  theory::WallLoadMap load;               // the right half's load map
};

// Empty when the map has no rows or an odd number of theta bins (no bin
// edge at theta = 0). Throws std::invalid_argument for phi outside [0, pi]
// or mu < 0.
std::optional<theory::WallLoadMap> right_half_load_map(const WallForceMap& map, double mean_mass);
std::optional<WallLoadDrive> wall_load_drive(const WallForceMap& map, double phi, double mu, double mean_mass);

}  // namespace drumseg::analysis
