// The simulation keys whose values differ between the runs of a report
// (a `sweep --vary` screen, seeds, fills): the report tabulates them per run.
// Keys of how a run went rather than what it simulates (its name, wall time,
// throughput, threads, the pour's fill.* report, state.* provenance, a dump
// reader's reader.*) are left out. A key missing in a run counts as "".
#pragma once

#include <map>
#include <string>
#include <vector>

namespace drumseg::report {

std::vector<std::string> varied_keys(const std::vector<std::map<std::string, std::string>>& parameters);

}  // namespace drumseg::report
