// The paper's four cases (Section 3, Figs. 3, 9 and 10), one table for the
// whole toolkit (shared/reference/paper_values.json): Fig. 10's letter, the
// nominal filling fraction Phi, the grain counts N_h = N_l, the pattern the
// paper reports, the sense of its convection (Q̄ < 0 ccw, Q̄ > 0 cw, none for
// the weakly convecting bne and dumpling), its Q̄ [1/s] and the time from
// which it averages (its stable state [s]).
#pragma once

#include <string>
#include <vector>

#include "pattern.h"
#include "theory/wall_drive.h"

namespace drumseg::analysis {

struct PaperCase {
  char letter;
  double Phi;
  int n_heavy, n_light;
  Pattern pattern;
  theory::Direction convection;
  double qbar;                    // [1/s]
  double stable_from;             // [s]
  std::string name() const { return std::string(1, letter); }
};

// A, B, C, D in increasing Phi.
const std::vector<PaperCase>& paper_cases();

// The paper averages over this many vibration periods from its stable state
// (stable_from): 25 s at its 20 Hz.
inline constexpr int kPaperAveragingPeriods = 500;

// A run's nominal Phi is the paper's case when within this of its Phi (the
// paper's Phi have two digits).
inline constexpr double kPaperCaseTolerance = 0.005;

// The paper case within kPaperCaseTolerance of nominal_Phi, or nullptr.
const PaperCase* paper_case_near(double nominal_Phi);

// "As the paper", the one rule: a run at case c has the paper's pattern when
// its label is c.pattern, and the paper's roll when its measured direction
// (theory_comparison.h's measured_direction of the Q̄ the label used: none
// unless significant) is c.convection. The report's verdict panel words
// both; report.json carries them (paper_match) for the scripts.
struct PaperMatch {
  bool pattern = false;
  bool roll = false;
  bool both() const { return pattern && roll; }
};
PaperMatch paper_match(const PaperCase& c, Pattern label, theory::Direction measured);

}  // namespace drumseg::analysis
