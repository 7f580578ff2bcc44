// One grain touching the cylindrical wall at one step (DESIGN.md signs: F_n
// inward, F_tau counterclockwise; the slip is the velocity of the grain's
// contact point along the wall, counterclockwise positive, and the contact
// slides when its tangential force is at the Coulomb cap mu F_n), as the
// simulation reports it, the in-situ
// accumulators (observables.h) sum it and the trajectory stores it
// (/observables/wall_contacts).
#pragma once

namespace drumseg::sim {

struct WallContact {
  int grain;
  double theta;  // [rad], position on the cylinder (DESIGN.md angles)
  double fn;     // [N]
  double ftau;   // [N]
  double slip = 0.0;     // [m/s]
  bool sliding = false;
};

}  // namespace drumseg::sim
