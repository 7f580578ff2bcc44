// The checkpoint of a run (/checkpoint in trajectory_layout.h, dataset names
// in layout::checkpoint): two alternating slots, each the full float64 state
// of the grains (DynamicState), the state of the in-situ averages and where
// the output stood (frames, wall-contact rows). A slot is marked invalid
// while it is written and valid only once its data is on disk, so that a run
// killed at any moment keeps the other one; restoring the newest valid slot
// continues the run bitwise identically.
#pragma once

#include <H5Cpp.h>

#include <map>
#include <string>

#include "averages.h"
#include "simulation.h"

namespace drumseg::sim {

// How much output the run had written when a checkpoint was taken.
struct OutputMark {
  long frames = 0, wall_rows = 0;
};

// Writes slot seq % 2 of /checkpoint (which must exist) with the run's
// `parameters` and flushes the file.
void write_checkpoint_slot(H5::H5File& f, long seq, const DynamicState& state, const Averages& averages,
                           OutputMark mark, const std::map<std::string, std::string>& parameters);

struct Checkpoint {
  long seq = -1;
  DynamicState state;
  OutputMark mark;
  std::map<std::string, std::string> parameters;  // empty in slots written before they were kept
};
// The newest valid slot of f; the averages' state is restored into
// `averages` when given. Throws std::runtime_error naming `path` when no slot
// is valid, or when the slot's averages are of format 1 (not resumable).
Checkpoint read_newest_checkpoint(const H5::H5File& f, const std::string& path, Averages* averages = nullptr);

// The simulated time of the newest valid checkpoint (where --resume goes on).
double checkpoint_time(const std::string& path);
// The grains' state in the newest valid checkpoint of a run or state file.
DynamicState read_checkpoint_state(const std::string& path);

}  // namespace drumseg::sim
