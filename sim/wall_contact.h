// One grain touching the cylindrical wall at one step (DESIGN.md signs: F_n
// inward, F_tau counterclockwise), as the simulation reports it, the in-situ
// accumulators (observables.h) sum it and the trajectory stores it
// (/observables/wall_contacts).
#pragma once

namespace drumseg::sim {

struct WallContact {
  int grain;
  double theta;  // [rad], position on the cylinder (DESIGN.md angles)
  double fn;     // [N]
  double ftau;   // [N]
};

}  // namespace drumseg::sim
