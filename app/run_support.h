// What the commands that run simulations (simulate, reproduce, sweep) share:
// a progress line on stderr, the SIGINT/SIGTERM stop flag, the filling
// measure handed to sim::run_case, and run_case wired to all three.
#pragma once

#include <atomic>
#include <chrono>
#include <string>

#include "analysis/analyze.h"
#include "cli.h"
#include "sim/run.h"

namespace drumseg::app {

// Progress on stderr: percent, simulated time, particle-steps/s, ETA; a
// refreshed line on a terminal, a line every 10 s otherwise.
class Progress {
 public:
  Progress(std::string prefix, bool quiet, long total_steps);
  // grains: of the run, known only after a fill to a target Phi.
  // total_steps > 0: the run's last step (it replaces the one given at construction).
  void update(long step, double sim_time, double duration, int grains, bool force = false, long total_steps = 0);
  void done();
  void note(const std::string& line) const;

 private:
  using Clock = std::chrono::steady_clock;
  std::string prefix_;
  bool quiet_, tty_;
  long total_;
  long step0_ = 0;
  bool started_ = false;
  Clock::time_point t0_, last_;
};

// Set by SIGINT/SIGTERM once install_stop_handlers() ran: runs checkpoint and stop.
const std::atomic<bool>& stop_requested();
void install_stop_handlers();

// Phi of a settled bed from its grains (analysis::measured_filling).
double measured_Phi(const sim::Simulation& s);

// sim::run_case with progress, notes, the stop flag and measured_Phi.
sim::RunResult run_with_progress(const sim::SimConfig& config, sim::RunOptions options, const std::string& prefix,
                                 bool quiet);

// A config as an INI file that `drumseg simulate --config` reads back
// (every key of sim::to_key_values), after a "# comment" line.
std::string config_ini(const sim::SimConfig& config, const std::string& comment);

// --from-state: the config of the state or run file `path` with the keys the
// user set (in `vm`, from an INI file or the command line) taken from
// `given`. Throws UsageError when `path` is not a file or when the grains or
// drum given do not fit the state's (sim::state_mismatch).
sim::SimConfig config_from_state_file(const std::string& path, const sim::SimConfig& given, const po::variables_map& vm);

}  // namespace drumseg::app
