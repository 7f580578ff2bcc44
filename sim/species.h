// The species ids of the grains: one numbering for the simulation, the
// trajectory files (/particles/grains/species, trajectory_layout.h) and the
// analysis of drumseg files and dumps.
#pragma once

namespace drumseg::sim {

enum Species : int { kLight = 0, kHeavy = 1 };  // glass, steel in the paper

}  // namespace drumseg::sim
