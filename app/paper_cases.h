// The paper's four cases (analysis/paper_cases.h) as runs: drumseg
// reproduce needs no input file. Everything but the grain counts, the
// nominal Phi and the friction takes the SimConfig defaults
// (reference/parameters.md), the same values as data/cases/*.ini.
#pragma once

#include <string>

#include "analysis/paper_cases.h"
#include "sim/config.h"

namespace drumseg::app {

// e.g. "phi048_mu028"
std::string case_name(double phi, double mu);

// A SimConfig for one paper case at friction mu (grain-grain and grain-wall).
sim::SimConfig paper_case_config(const analysis::PaperCase& c, double mu, const sim::SimConfig& base = {});

}  // namespace drumseg::app
