// The developed states the main job starts from (data/states/, written by
// data/ship_states.sh): what each one is, and which one stands for a paper
// case.
#pragma once

#include <string>
#include <vector>

#include "analysis/paper_cases.h"

namespace drumseg::app {

struct ShippedState {
  std::string path;
  std::string run;          // the run it was saved from (case.name)
  std::string made_by;      // state.made_by: script, binary commit, run
  double nominal_Phi = -1;  // case.nominal_Phi of its config
  bool target_fill = false; // filled to the paper's Phi (case.target_Phi > 0), not to its counts
  long seed = 0;
  double time = 0;          // simulated time of its checkpoint [s]
  double run_duration = 0;  // what its run was going to [s]
  long grains = 0;
  bool complete() const { return time >= run_duration - 1e-6; }
};

// Every readable state (*.h5 with a checkpoint) in `dir` and `dir`/in_progress;
// files that are not states are skipped. An empty list when `dir` does not exist.
std::vector<ShippedState> find_shipped_states(const std::string& dir);

// The state that stands for paper case `c` (analysis::paper_case_near its nominal Phi): a
// complete run before one in progress, the paper's Phi before its grain
// counts, the lower seed, then the later time. Null when none matches.
const ShippedState* state_for_case(const analysis::PaperCase& c, const std::vector<ShippedState>& states);

}  // namespace drumseg::app
