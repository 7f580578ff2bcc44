#include "run_support.h"

#include <unistd.h>

#include <cmath>
#include <csignal>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <set>
#include <sstream>
#include <vector>

#include "analysis/bed_measures.h"
#include "sim/state.h"
#include "sim/trajectory_reader.h"

namespace drumseg::app {

namespace {
std::atomic<bool> g_stop{false};
extern "C" void on_stop_signal(int) { g_stop = true; }
}  // namespace

const std::atomic<bool>& stop_requested() { return g_stop; }

void install_stop_handlers() {
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
}

Progress::Progress(std::string prefix, bool quiet, long total_steps)
    : prefix_(std::move(prefix)), quiet_(quiet), tty_(isatty(STDERR_FILENO) != 0), total_(total_steps) {}

void Progress::update(long step, double sim_time, double duration, int grains, bool force, long total_steps) {
  if (total_steps > 0) total_ = total_steps;
  if (quiet_) return;
  if (!started_) {  // the rate counts from the first vibrated step
    if (force) return;  // the final line of a run that made no step: no rate to show
    t0_ = last_ = Clock::now();
    step0_ = step - 1;
    started_ = true;
  }
  const double since_last = std::chrono::duration<double>(Clock::now() - last_).count();
  if (!force && since_last < (tty_ ? 1.0 : 10.0)) return;
  last_ = Clock::now();
  const double wall = std::chrono::duration<double>(last_ - t0_).count();
  const double rate = wall > 0 ? static_cast<double>(step - step0_) / wall : 0.0;
  const double eta = rate > 0 ? static_cast<double>(total_ - step) / rate : 0.0;
  std::ostringstream s;
  // Percent of this invocation's steps: a resumed run or one continued from
  // a state starts at 0 % however far its clock already is.
  const double done = static_cast<double>(step - step0_) / static_cast<double>(std::max(1L, total_ - step0_));
  s << prefix_ << ": " << std::fixed << std::setprecision(1) << 100.0 * done << "%  t = "
    << std::setprecision(3) << sim_time << " / " << duration << " s  " << std::scientific << std::setprecision(2)
    << rate * grains << " particle-steps/s  ETA " << std::fixed << std::setprecision(0) << eta << " s";
  std::cerr << (tty_ ? "\r" : "") << s.str() << (tty_ ? "   " : "\n") << std::flush;
}

void Progress::done() {
  if (!quiet_ && tty_ && started_) std::cerr << "\n";
}

void Progress::note(const std::string& line) const {
  if (!quiet_) std::cerr << prefix_ << ": " << line << "\n";
}

double measured_Phi(const sim::Simulation& s) {
  std::vector<double> x, z;
  for (const auto& p : s.positions()) {
    x.push_back(p.x());
    z.push_back(p.z());
  }
  return analysis::measured_filling(x, z, s.radius(), s.config().drum_radius).Phi;
}

sim::RunResult run_with_progress(const sim::SimConfig& config, sim::RunOptions options, const std::string& prefix,
                                 bool quiet) {
  Progress progress(prefix, quiet, std::lround(config.duration / config.dt));
  int grains = config.total_grains();
  // The chosen dt is said once the run has started (its output checked):
  // before the first note or progress line.
  bool dt_said = !config.dt_auto;
  const auto say_dt = [&] {
    if (dt_said) return;
    dt_said = true;
    const sim::TimeStepLimit limit = sim::max_time_step(config);
    std::ostringstream s;
    s << "run.dt = auto: " << std::setprecision(6) << config.dt << " s, "
      << std::lround(1.0 / (config.frequency * config.dt)) << " steps a period (the limit " << limit.dt_max
      << " s is set by the " << (limit.tangential ? "tangential" : "normal") << " mode of a " << limit.what
      << " contact)";
    progress.note(s.str());
  };
  options.note = [&](const std::string& s) {
    say_dt();
    progress.note(s);
  };
  double end_time = config.duration;  // a run continued from a state ends later: the callback's total says when
  options.progress = [&](long step, long total, double t, int n) {
    say_dt();
    grains = n;
    end_time = static_cast<double>(total) * config.dt;
    progress.update(step, t, end_time, n, false, total);
  };
  options.measure_Phi = measured_Phi;
  options.stop = &stop_requested();
  const sim::RunResult r = sim::run_case(config, options);
  progress.update(std::lround(r.time / config.dt), r.time, end_time, grains, true);
  progress.done();
  return r;
}

std::string config_ini(const sim::SimConfig& c, const std::string& comment) {
  std::ostringstream s;
  s << "# " << comment << "\n";
  for (const auto& [key, value] : sim::to_key_values(c)) s << key << " = " << value << "\n";
  return s.str();
}

sim::SimConfig config_from_state_file(const std::string& path, const sim::SimConfig& given, const po::variables_map& vm) {
  if (!std::filesystem::is_regular_file(path)) throw UsageError("--from-state: " + path + " is not a file");
  std::set<std::string> keys;
  for (const auto& [key, value] : vm)
    if (!value.defaulted()) keys.insert(key);
  const sim::SimConfig saved = sim::read_config(path);
  sim::SimConfig config = sim::config_from_state(saved, given, keys);
  const std::string why = sim::state_mismatch(saved, config);
  if (!why.empty()) throw UsageError("--from-state: " + path + " does not fit: " + why);
  return config;
}

}  // namespace drumseg::app
