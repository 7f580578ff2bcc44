// What a drumseg file (a run or a state file, trajectory_layout.h) says
// about its run, read without the simulation: the string attributes of
// /parameters and the config they hold. The frames and the in-situ averages
// are read by analysis/ (hdf5_reader.h, in_situ.h); the checkpoint by
// checkpoint.h.
#pragma once

#include <map>
#include <string>

#include "config.h"

namespace drumseg::sim {

// The run's parameters (the config's keys and the run's own, e.g. the fill
// report and run.wall_seconds): the copy in the newest valid checkpoint slot
// (as of that checkpoint, with the loop's totals) completed by the string
// attributes of /parameters. Throws std::runtime_error naming the file when
// neither can be read, or when /parameters alone is there and does not
// match its digest (hdf5_io.h; a damaged /parameters beside a slot's copy
// adds nothing to it).
std::map<std::string, std::string> read_parameters(const std::string& path);
// The config stored in /parameters.
SimConfig read_config(const std::string& path);
// The version of the drumseg that wrote the file (/h5md/creator); empty when
// it names none or cannot be read.
std::string read_creator_version(const std::string& path);
// Whether the file's run reached its duration (the root's `complete`
// attribute, 1 when it did); false for a file that cannot be read.
bool run_complete(const std::string& path);

}  // namespace drumseg::sim
