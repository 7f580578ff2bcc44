// drumseg simulate: pour, settle and vibrate the drum; write the HDF5
// trajectory (+ XDMF sidecar), with checkpoints and --resume.
#include <omp.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <iomanip>
#include <optional>
#include <iostream>
#include <sstream>

#include "cli.h"
#include "commands.h"
#include "analysis/bed_measures.h"
#include "sim/run.h"
#include "sim/trajectory_writer.h"

namespace drumseg::app {

namespace {

using Clock = std::chrono::steady_clock;

// Set by SIGINT/SIGTERM: the run writes a checkpoint and stops (resumable).
std::atomic<bool> g_stop_requested{false};
extern "C" void request_stop(int) { g_stop_requested = true; }

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

class Progress {
 public:
  Progress(bool quiet, long total_steps, int grains)
      : quiet_(quiet), tty_(isatty(STDERR_FILENO) != 0), total_(total_steps), grains_(grains) {}
  void start(long step) {
    t0_ = last_ = Clock::now();
    step0_ = step;
  }
  void update(long step, double sim_time, double duration, bool force = false) {
    if (quiet_) return;
    if (!started_) {  // the rate counts from the first vibrated step
      start(step - 1);
      started_ = true;
    }
    const double since_last = seconds_since(last_);
    if (!force && since_last < (tty_ ? 1.0 : 10.0)) return;
    last_ = Clock::now();
    const double wall = seconds_since(t0_);
    const double rate = wall > 0 ? static_cast<double>(step - step0_) / wall : 0.0;
    const double eta = rate > 0 ? static_cast<double>(total_ - step) / rate : 0.0;
    std::ostringstream s;
    s << "simulate: " << std::fixed << std::setprecision(1) << 100.0 * step / std::max(1L, total_) << "%  t = "
      << std::setprecision(3) << sim_time << " / " << duration << " s  " << std::scientific << std::setprecision(2)
      << rate * grains_ << " particle-steps/s  ETA " << std::fixed << std::setprecision(0) << eta << " s";
    std::cerr << (tty_ ? "\r" : "") << s.str() << (tty_ ? "   " : "\n") << std::flush;
  }
  void done() {
    if (!quiet_ && tty_) std::cerr << "\n";
  }
  void note(const std::string& line) {
    if (!quiet_) std::cerr << "simulate: " << line << "\n";
  }

 private:
  bool quiet_, tty_;
  long total_;
  int grains_;
  long step0_ = 0;
  bool started_ = false;
  Clock::time_point t0_, last_;
};

// Phi of a settled bed from its grains (analysis::measured_filling).
double measured_phi(const sim::Simulation& s) {
  std::vector<double> x, z;
  for (const auto& p : s.positions()) {
    x.push_back(p.x());
    z.push_back(p.z());
  }
  return analysis::measured_filling(x, z, s.radius(), s.config().drum_radius).Phi;
}

}  // namespace

int run_simulate(const Args& args) {
  sim::SimConfig config;
  po::options_description run("Run options");
  std::string out;
  int threads = 1;
  run.add_options()("out,o", po::value<std::string>(&out), "output HDF5 trajectory (required); an .xdmf sidecar is written beside it")(
      "duration", po::value<double>(), "simulated time of vibration [s] (overrides run.duration)")(
      "resume", "continue an interrupted run in --out from its last checkpoint")(
      "force", "overwrite --out if it exists")("threads", po::value<int>(&threads)->default_value(1),
                                               "OpenMP threads (results are bitwise reproducible per thread count)")(
      "quiet,q", "no progress output on stderr");
  po::options_description all;
  all.add(run).add(sim::sim_options(config));
  const Parsed p = parse_command(args, all);
  if (p.help) {
    print_help(std::cout, "drumseg simulate --config CASE.ini --out RUN.h5 [--duration S] [--resume] [--force] [--threads N]", all);
    return 0;
  }
  if (out.empty()) throw UsageError("--out is required");
  check_range("--threads", threads, 1, 1024);
  sim::RunOptions options;
  options.out = out;
  options.threads = threads;
  options.resume = p.vm.count("resume") > 0;
  options.force = p.vm.count("force") > 0;
  const bool quiet = p.vm.count("quiet") > 0;
  if (options.resume) {
    if (!std::filesystem::exists(out)) throw UsageError("--resume: " + out + " does not exist");
    config = sim::read_config(out);
  } else {
    sim::finish_options(config, p.vm);
  }
  if (p.vm.count("duration")) config.duration = p.vm["duration"].as<double>();

  omp_set_dynamic(0);
  Progress progress(quiet, std::lround(config.duration / config.dt), config.total_grains());
  options.note = [&](const std::string& s) { progress.note(s); };
  options.progress = [&](long step, long, double t) { progress.update(step, t, config.duration); };
  options.measure_phi = measured_phi;
  options.stop = &g_stop_requested;
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  const sim::RunResult r = sim::run_case(config, options);
  progress.update(std::lround(r.time / config.dt), r.time, config.duration, true);
  progress.done();
  if (!r.completed) {
    progress.note("interrupted at t = " + std::to_string(r.time) + " s; continue with --resume");
    return 130;
  }
  std::ostringstream rate;
  rate << std::scientific << std::setprecision(3) << r.particle_steps_per_second;
  progress.note("wrote " + out + " (" + std::to_string(r.frames) + " frames, " + rate.str() +
                " particle-steps/s) and " + sim::xdmf_path_for(out));
  return 0;
}

}  // namespace drumseg::app
