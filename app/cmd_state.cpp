// drumseg state: the newest checkpoint of a run as a small state file (the
// grains, the config and one checkpoint; no frames), from which
// `simulate --from-state` goes on. The states under data/states/ are made so.
#include <filesystem>
#include <iostream>
#include <map>

#include "cli.h"
#include "commands.h"
#include "options/option_table.h"
#include "sim/checkpoint.h"
#include "sim/trajectory_reader.h"
#include "sim/trajectory_writer.h"
#include "sim/trajectory_layout.h"

namespace drumseg::app {

namespace key = sim::layout::provenance;

int run_state(const Args& args) {
  const OptionTable table = {
      text("run", "a drumseg run (HDF5) with a checkpoint"),
      text("out,o", "the state file to write (required)"),
      text("made-by", "how the run was made (command, commit), stored as state.made_by"),
      flag("force", "overwrite --out if it exists"),
  };
  const po::options_description opts = describe("state options", table);
  po::positional_options_description positional;
  positional.add("run", 1);
  const Parsed p = parse_command(args, opts, &positional);
  if (p.help) {
    print_help(std::cout, "drumseg state RUN.h5 --out STATE.h5 [--made-by TEXT] [--force]", opts);
    return 0;
  }
  check(p.vm, table);
  const std::string run = text_value(p.vm, "run"), out = text_value(p.vm, "out"), made_by = text_value(p.vm, "made-by");
  if (run.empty()) throw UsageError("no run given (drumseg state RUN.h5 --out STATE.h5)");
  if (out.empty()) throw UsageError("--out is required");
  if (!std::filesystem::is_regular_file(run)) throw UsageError(run + " is not a file");
  check_output_file(out, given(p.vm, "force"));
  sim::Simulation sim(sim::read_config(run));
  sim.restore(sim::read_checkpoint_state(run));
  const auto params = sim::read_parameters(run);
  std::map<std::string, std::string> extra{{"state.source", std::filesystem::path(run).filename().string()}};
  for (const auto& [key, value] : params)
    if (key.rfind("fill.", 0) == 0) extra[key] = value;  // how the bed was poured
  if (!made_by.empty()) extra[key::kMadeBy] = made_by;
  else if (params.count(key::kMadeBy)) extra[key::kMadeBy] = params.at(key::kMadeBy);
  sim::write_state_file(out, sim, true, extra);
  std::cerr << "state: wrote " << out << " (" << sim.size() << " grains at t = " << sim.time() << " s)\n";
  return 0;
}

}  // namespace drumseg::app
