// The paper's four cases (Section 3, Fig. 3), embedded so that the main job
// needs no input file: Phi = 0.48, 0.73, 0.87, 0.95 with N_h = N_l = 600,
// 850, 1100, 1200, and the times from which the paper averages (its stable
// states: 30, 105, 130, 130 s). Everything else takes the SimConfig defaults
// (reference/parameters.md), the same values as data/cases/*.ini.
#pragma once

#include <string>
#include <vector>

#include "sim/config.h"

namespace drumseg::app {

struct PaperCase {
  double nominal_phi;
  int count_per_species;
  double stable_from;  // [s]
};

inline const std::vector<PaperCase>& paper_cases() {
  static const std::vector<PaperCase> cases{{0.48, 600, 30.0}, {0.73, 850, 105.0}, {0.87, 1100, 130.0},
                                            {0.95, 1200, 130.0}};
  return cases;
}

// e.g. "phi048_mu028"
std::string case_name(double phi, double mu);

// A SimConfig for one paper case at friction mu (grain-grain and grain-wall).
sim::SimConfig paper_case_config(const PaperCase& c, double mu, const sim::SimConfig& base = {});

}  // namespace drumseg::app
