// Ensembles of independent runs of one configuration (pours from different
// seeds): how often each structure and each roll sense comes out
// (classify.h's StructureCall and RollSense::counted), each with the 95 %
// Wilson score interval of its probability, and per-run measures as the
// mean over the runs with the between-run standard error sd / sqrt(n),
// beside the runs' own (within-run) errors.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "estimate.h"
#include "pattern.h"

namespace drumseg::analysis {

// k of n with the Wilson score interval at z standard normal quantiles
// (1.96: 95 %): centre (p + z²/2n) / (1 + z²/n), half-width
// z sqrt(p(1-p)/n + z²/4n²) / (1 + z²/n). It never leaves [0, 1] and, unlike
// p ± z sqrt(p(1-p)/n), is not empty at k = 0 or k = n.
struct Proportion {
  long count = 0, total = 0;
  double p = 0.0, low = 0.0, high = 1.0;  // n = 0: nothing known, [0, 1]
};
inline constexpr double kZ95 = 1.959963984540054;
Proportion wilson_interval(long count, long total, double z = kZ95);

// Mean of per-run values with the between-run standard error sd / sqrt(n)
// (infinite below two runs) and the root mean square of the runs' own
// standard errors (NaN when none are given). Non-finite values are left out
// (n counts the rest).
struct BetweenRuns {
  double mean = 0.0;
  double std_error = 0.0;
  double within_error = 0.0;
  long runs = 0;
};
BetweenRuns between_runs(const std::vector<double>& values, const std::vector<double>& within_errors = {});

struct EnsembleMember {
  std::string structure;   // to_string(StructureCall::label) (pattern.h)
  std::string roll;        // RollSense::counted(): ccw, cw or none
  Estimate q_bar{.value = 0.0, .std_error = 0.0};    // [s^-1]
  Estimate lateral{.value = 0.0, .std_error = 0.0};  // I_x
  // Q̄ in the paper's units (flow_units.h)
  Estimate q_volume_flux{.std_error = NAN}, q_box_mean{.std_error = NAN};
};

struct LabelShare {
  std::string label;
  Proportion share;
};

struct Ensemble {
  long runs = 0;
  std::vector<LabelShare> structures;  // every label of kStructures, in that order
  std::vector<LabelShare> rolls;       // ccw, cw, none
  BetweenRuns q_bar, q_volume_flux, q_box_mean, lateral;
};

// The structures' names (pattern.h), in their order.
inline const std::vector<std::string> kStructures = [] {
  std::vector<std::string> names;
  for (const Structure s : kStructureCalls) names.push_back(to_string(s));
  return names;
}();
inline const std::vector<std::string> kRollSenses = {"ccw", "cw", "none"};

// Throws std::invalid_argument for a structure or roll outside those lists.
Ensemble summarize_ensemble(const std::vector<EnsembleMember>& members);

// The share of `label` in `shares` (a zero share of the right total when absent).
Proportion share_of(const std::vector<LabelShare>& shares, const std::string& label);

}  // namespace drumseg::analysis
