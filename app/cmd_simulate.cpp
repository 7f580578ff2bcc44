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
#include "sim/initial_fill.h"
#include "sim/observables.h"
#include "sim/simulation.h"
#include "sim/trajectory_writer.h"

namespace drumseg::app {

namespace {

using Clock = std::chrono::steady_clock;

// Set by SIGINT/SIGTERM: the run writes a checkpoint and stops (resumable).
std::atomic<bool> g_stop_requested{false};
extern "C" void request_stop(int) { g_stop_requested = true; }

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string xdmf_path_for(const std::string& h5) {
  return std::filesystem::path(h5).replace_extension(".xdmf").string();
}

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
  double rate(long step) const {
    const double wall = seconds_since(t0_);
    return wall > 0 ? static_cast<double>(step - step0_) * grains_ / wall : 0.0;
  }

 private:
  bool quiet_, tty_;
  long total_;
  int grains_;
  long step0_ = 0;
  Clock::time_point t0_, last_;
};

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
  const bool resume = p.vm.count("resume") > 0, force = p.vm.count("force") > 0, quiet = p.vm.count("quiet") > 0;
  if (resume && force) throw UsageError("--resume and --force exclude each other");
  if (resume && !std::filesystem::exists(out)) throw UsageError("--resume: " + out + " does not exist");
  if (!resume && !force && std::filesystem::exists(out))
    throw UsageError("output " + out + " exists; pass --force to overwrite it or --resume to continue it");

  if (resume) config = sim::read_config(out);
  else sim::finish_options(config, p.vm);
  if (p.vm.count("duration")) config.duration = p.vm["duration"].as<double>();
  sim::validate(config);

  omp_set_dynamic(0);
  sim::Simulation simulation(config, threads);
  Progress progress(quiet, std::lround(config.duration / config.dt), config.total_grains());
  std::optional<sim::TrajectoryWriter> writer;
  sim::Averages averages(config);
  if (resume) {
    writer.emplace(sim::TrajectoryWriter::resume(out, simulation, averages));
    writer->set_attribute("run.duration", sim::to_key_values(config).at("run.duration"));
    progress.note("resuming " + out + " at t = " + std::to_string(simulation.time()) + " s");
  } else {
    const auto t_fill = Clock::now();
    const sim::FillReport fill = sim::pour_and_settle(simulation, [&](const std::string& s) { progress.note(s); });
    double z_top = 0.0;
    for (const auto& x : simulation.positions()) z_top = std::max(z_top, x.z());
    writer.emplace(out, simulation, force,
                   std::map<std::string, std::string>{
                       {"fill.settle_time", std::to_string(fill.settle_time)},
                       {"fill.rms_speed", std::to_string(fill.rms_speed)},
                       {"fill.settled", fill.settled ? "1" : "0"},
                       {"fill.top_grain_z", std::to_string(z_top)},
                       {"fill.wall_seconds", std::to_string(seconds_since(t_fill))},
                       {"run.threads", std::to_string(threads)}});
    simulation.start_vibration();
    writer->append_frame(simulation);
    writer->write_checkpoint(simulation, averages);
  }

  const long total = std::lround(config.duration / config.dt);
  const long frame_every = std::max(1L, std::lround(config.frame_interval / config.dt));
  const long wall_every =
      config.wall_sample_interval > 0 ? std::max(1L, std::lround(config.wall_sample_interval / config.dt)) : 0;
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  progress.start(simulation.step_count());
  auto last_checkpoint = Clock::now();
  const auto t_run = Clock::now();
  while (simulation.step_count() < total && !g_stop_requested) {
    const long next = simulation.step_count() + 1;
    const bool sample = wall_every > 0 && next % wall_every == 0;
    const bool average = sim::Averages::sampled(config, next, static_cast<double>(next) * config.dt);
    simulation.set_record_wall_contacts(sample || average);
    simulation.step();
    if (sample) writer->append_wall_contacts(simulation);
    if (average) {
      averages.flow.add(simulation);
      averages.map.add(simulation.phase(), simulation.wall_contacts());
    }
    if (next % frame_every == 0) writer->append_frame(simulation);
    if (seconds_since(last_checkpoint) >= config.checkpoint_interval) {
      writer->write_checkpoint(simulation, averages);
      writer->write_xdmf(xdmf_path_for(out));
      last_checkpoint = Clock::now();
    }
    progress.update(next, simulation.time(), config.duration);
  }
  progress.update(simulation.step_count(), simulation.time(), config.duration, true);
  progress.done();
  writer->write_checkpoint(simulation, averages);
  writer->write_xdmf(xdmf_path_for(out));
  if (g_stop_requested) {
    progress.note("interrupted at t = " + std::to_string(simulation.time()) + " s; continue with --resume");
    return 130;
  }
  std::ostringstream rate;
  rate << std::scientific << std::setprecision(3) << progress.rate(simulation.step_count());
  writer->set_attribute("run.particle_steps_per_second", rate.str());
  writer->set_attribute("run.wall_seconds", std::to_string(seconds_since(t_run)));
  writer->mark_complete();
  progress.note("wrote " + out + " (" + std::to_string(writer->frames()) + " frames) and " + xdmf_path_for(out));
  return 0;
}

}  // namespace drumseg::app
