// drumseg simulate: pour, settle and vibrate the drum (or go on from a saved
// state, --from-state); write the HDF5 trajectory (+ XDMF sidecar), with
// checkpoints and --resume.
#include <omp.h>

#include <filesystem>
#include <iomanip>
#include <iostream>

#include "cli.h"
#include "commands.h"
#include "options/option_table.h"
#include "run_support.h"
#include "sim/trajectory_reader.h"

namespace drumseg::app {

int run_simulate(const Args& args) {
  sim::SimConfig config;
  const OptionTable table = {
      text("out,o", "output HDF5 trajectory (required); an .xdmf sidecar is written beside it"),
      real("duration", 0.0, 1e6, "", "simulated time of vibration [s] (overrides run.duration)"),
      flag("resume", "continue an interrupted run in --out from its last checkpoint"),
      text("from-state", "start from the grains of this state or run file instead of pouring (its config, with the "
                         "keys given here on top; same grains and drum) and run --duration more seconds"),
      flag("force", "overwrite --out if it exists"),
      integer("threads", 1, 1024, "1", "OpenMP threads (results are bitwise reproducible per thread count)"),
      flag("quiet,q", "no progress output on stderr"),
  };
  po::options_description all;
  all.add(describe("Run options", table)).add(sim::sim_options(config, kSimKeysCaption));
  const Parsed p = parse_command(args, all);
  if (p.help) {
    print_help(std::cout,
               "drumseg simulate --config CASE.ini --out RUN.h5 [--duration S] [--resume] [--force] [--threads N]\n"
               "       drumseg simulate --from-state STATE.h5 --duration S --out RUN.h5 [--section.key V ...]",
               all);
    return 0;
  }
  check(p.vm, table);
  const std::string out = text_value(p.vm, "out");
  if (out.empty()) throw UsageError("--out is required");
  check_output_parent(out);
  sim::RunOptions options;
  options.out = out;
  options.threads = p.vm["threads"].as<int>();
  options.resume = given(p.vm, "resume");
  options.force = given(p.vm, "force");
  const bool quiet = given(p.vm, "quiet");
  if (options.resume) {
    if (p.vm.count("from-state")) throw UsageError("--from-state and --resume exclude each other");
    if (!std::filesystem::exists(out)) throw UsageError("--resume: " + out + " does not exist");
    config = sim::config_to_resume(out);
  } else if (p.vm.count("from-state")) {
    options.from_state = p.vm["from-state"].as<std::string>();
    sim::finish_options(config, p.vm);
    if (!p.vm.count("duration") && (!p.vm.count("run.duration") || p.vm["run.duration"].defaulted()))
      throw UsageError("--from-state needs --duration S: the seconds to run on from the state");
    config = config_from_state_file(options.from_state, config, p.vm);
  } else {
    sim::finish_options(config, p.vm);
  }
  if (p.vm.count("duration")) config.duration = p.vm["duration"].as<double>();

  omp_set_dynamic(0);
  install_stop_handlers();
  const sim::RunResult r = run_with_progress(config, options, "simulate", quiet);
  if (!r.completed && !r.stop_reason.empty()) {
    std::cerr << "drumseg simulate: error: " << r.stop_reason << "\n";
    return 1;
  }
  if (!r.completed) {
    std::cerr << "simulate: interrupted at t = " << r.time << " s; continue with --resume\n";
    return 130;
  }
  if (r.steps == 0 && options.resume) {
    if (!quiet)
      std::cerr << "simulate: " << out << " is complete at t = " << r.time
                << " s; nothing to run (a longer --duration extends it)\n";
    return 0;
  }
  if (!quiet)
    std::cerr << "simulate: wrote " << out << " (" << r.frames << " frames, " << std::scientific
              << std::setprecision(3) << r.particle_steps_per_second << " particle-steps/s) and "
              << sim::xdmf_path_for(out) << "\n";
  return 0;
}

}  // namespace drumseg::app
