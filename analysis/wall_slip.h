// How the grains at the wall slip (a drumseg file's in-situ wall map, format
// 3 on: sim/wall_contact.h): per (theta, psi) bin of the right half the
// share of contacts at the Coulomb cap and their mean slip velocity (the
// grain's contact point along the wall, ccw +), summed up over the lower
// wall (theta < pi/2) and the upper wall, each during the rise (cos psi > 0)
// and the descent (a bin by where its centre lies); and the slip-weighted
// drive (theory/measured_load_drive.h) at the measured filling angle. All
// over the contacts the slip sums count: in a run continued from a format-2
// checkpoint, those since the continuation.
#pragma once

#include <limits>
#include <optional>
#include <vector>

#include "in_situ.h"
#include "theory/measured_load_drive.h"

namespace drumseg::analysis {

struct WallSlipPart {
  double sliding = std::numeric_limits<double>::quiet_NaN();  // share of contacts sliding
  double slip = std::numeric_limits<double>::quiet_NaN();     // mean slip velocity [m/s], ccw +
  double contacts = 0;
};

struct WallSlip {
  // The right half's F_n sgn(slip) of the sliding contacts (0 for the
  // others) per contact over m g, per [phase][theta] (0 where no contact).
  theory::WallLoadMap signed_sliding_load;
  std::vector<double> sliding, slip;   // per bin of that map (0 where no contact)
  WallSlipPart lower_rise, lower_descent, upper_rise, upper_descent;
  double phi = 0.0, mu = 0.0;
  double drive_over_mg = std::numeric_limits<double>::quiet_NaN();  // slip-weighted, ccw +
};

// Nothing when the record has no slip sums (format 2), no contact counted
// with them, or an odd number of theta bins. mean_mass [kg] and g [m/s^2]
// weigh the load (the in-situ map does not know which grain touched).
std::optional<WallSlip> wall_slip(const InSituWallMapRecord& record, double phi, double mu, double mean_mass,
                                  double g);

}  // namespace drumseg::analysis
