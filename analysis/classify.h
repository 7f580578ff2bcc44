// Pattern classifier: one of bne, rbne, ccw-two-eye, dumpling, cw-two-eye,
// mixed, from the time-averaged segregation indices (segregation.h) and the
// sign and strength of Q̄ (flow_rate.h) over the analysis window.
//
// Convection is significant when all of
//   Q̄ is significant at k = significance (significance.h: |Q̄| >= k se(Q̄),
//        not noise, and the window not too short for the error),
//   |u_c| >= min_column_speed, u_c = Q̄ L_z / N_c   (N_c = mean number of
//        grains in the flow boxes: u_c is their mean vertical speed [m/s]),
//   |Q̄| >= min_qbar [s^-1].
// Sign conventions (paper, DESIGN.md): Q̄ > 0 = up the centre = clockwise
// convection on the right half; Q̄ < 0 = counterclockwise.
// A window too short for the error (no significance claim on Q̄) is
// judged as weak convection, and the reason says so.
// Rule, first match wins:
//   significant, Q̄ < 0: ccw-two-eye if I_e >= eyes or I_r >= radial, else mixed
//   significant, Q̄ > 0: cw-two-eye  if I_e >= eyes, else mixed
//   weak:  I_v >= vertical -> bne;  I_v <= -vertical -> rbne;
//          I_r >= radial -> dumpling;  else mixed.
// Defaults: vertical 0.35, radial 0.15, eyes 0.15, significance 3,
// min_column_speed 2.5e-5 m/s (between the paper's weak cases, |u_c| <~ 2e-5,
// and its convecting ones, |u_c| >~ 3.5e-5, with N_c from a packed column),
// min_qbar 0.
#pragma once

#include <string>

#include "estimate.h"
#include "pattern.h"
#include "segregation.h"
#include "significance.h"
#include "sim/trajectory_layout.h"

namespace drumseg::analysis {

struct ClassifierThresholds {
  double vertical = 0.35;
  double radial = 0.15;
  double eyes = 0.15;
  double significance = kSignificanceThreshold;  // significance.h
  double min_column_speed = 2.5e-5;  // [m/s]
  double min_qbar = 0.0;             // [s^-1]
};

// Each threshold's key (as an option and INI key) and allowed range [lo, hi]:
// validate() and the option table (schema/analysis_options.h) read these.
struct ThresholdLimit {
  const char* key;
  double ClassifierThresholds::*value;
  double lo, hi;
};
inline constexpr ThresholdLimit kThresholdLimits[] = {
    {"vertical-threshold", &ClassifierThresholds::vertical, 0, 1},
    {"radial-threshold", &ClassifierThresholds::radial, 0, 1},
    {"eyes-threshold", &ClassifierThresholds::eyes, 0, 1},
    {"significance", &ClassifierThresholds::significance, 0, 1e6},
    {"min-column-speed", &ClassifierThresholds::min_column_speed, 0, 1e3},
    {"min-qbar", &ClassifierThresholds::min_qbar, 0, 1e9},
};
// The limit of `key`; std::logic_error when there is none.
const ThresholdLimit& threshold_limit(const std::string& key);

// Throws options::OptionError (a std::invalid_argument) naming a threshold
// out of its range.
void validate(const ClassifierThresholds& t);

// The flow evidence the classifier uses.
struct FlowEvidence {
  Estimate q_bar{.value = 0.0, .std_error = 0.0};  // [s^-1]; window_too_short: no plateau in its scan (blocking.h)
  double column_grains = 0.0;  // N_c
  double box_height = sim::layout::kFlowBoxHeight;  // L_z [m], the Q_z,j box grid
  std::string source;          // the estimator (flow_rate.h), for the reason
};

// The bed's arrangement alone, from the indices; first match wins, in the
// order of the rule without a roll, heavy eyes before the core:
//   I_v >= vertical -> bne;  I_v <= -vertical -> rbne;  I_e >= eyes -> two-eye;
//   I_r >= radial -> dumpling;  else mixed.
// Layering first: a Brazil-nut bed in the round drum has I_e > 0 by its
// shape alone (its shallow flanks hold more of the heavy bottom layer than
// the deep axis column: I_e = 0.17 in a poured case A at I_v = 0.40).
struct StructureCall {
  Structure label = Structure::mixed;
  std::string reason;  // the deciding index, in words
};
StructureCall structure_of(const SegregationIndices& indices, const ClassifierThresholds& thresholds = {});

// The roll alone: its direction is the sign of Q̄ (Q̄ < 0 ccw, Q̄ > 0 cw,
// 0 none); it is claimed when the classifier counts it as convection
// (significant, |u_c| >= min_column_speed, |Q̄| >= min_qbar).
struct RollSense {
  std::string direction = "none";  // ccw, cw, none
  bool claimed = false;
  // What an ensemble counts: the direction when claimed, else "none".
  std::string counted() const { return claimed ? direction : "none"; }
};

struct Classification {
  Pattern label = Pattern::mixed;  // the paper's combined name
  std::string reason;   // the deciding numbers, in words
  StructureCall structure;
  RollSense roll;
  bool convection = false;
  double column_speed = 0.0;  // u_c [m/s]
  double significance = 0.0;  // |Q̄| / se
  SignificanceClaim claim = SignificanceClaim::not_significant;  // of Q̄
  // The roll in words: "ccw"; "ccw, not significant"; "cw, window too
  // short"; "cw, below the convection floor" (significant but too slow);
  // "none".
  std::string roll_text() const;
};

// Throws std::runtime_error when an index or Q̄ is not finite (NaN). The
// label (the rule above) combines structure and roll; `structure` and
// `roll` give each alone (a two-eye bed whose ccw roll is 2.4 sigma: label
// "mixed", structure "two-eye", roll "ccw, not significant").
Classification classify(const SegregationIndices& indices, const FlowEvidence& flow,
                        const ClassifierThresholds& thresholds = {});

}  // namespace drumseg::analysis
