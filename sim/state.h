// Continuing from a saved state (`simulate --from-state`): which configs a
// state fits, and the config of the continued run.
//
// A state is any drumseg file with a checkpoint: a run, or a state file
// (trajectory_writer.h write_state_file, the states under data/states/). A
// run continues it only with the same grains and drum: light.count,
// heavy.count, *.diameter, *.diameter_spread, *.density, drum.radius and
// drum.thickness equal (to 1e-12 relative) and fill.method the same;
// everything else (friction, Gamma, dt, ...) may
// change, so that one developed bed can be driven on with other parameters.
#pragma once

#include <set>
#include <string>

#include "config.h"

namespace drumseg::sim {

// Empty when `run` fits the state's config `state`; else one line naming the
// first key that differs, with both values.
std::string state_mismatch(const SimConfig& state, const SimConfig& run);

// The state's config with the keys in `given_keys` taken from `given` (the
// keys a user set in an INI file or on the command line).
SimConfig config_from_state(const SimConfig& state, const SimConfig& given, const std::set<std::string>& given_keys);

}  // namespace drumseg::sim
