// drumseg reproduce: the main job. Runs the paper's four cases (mu = 0.28)
// — by default for a few seconds each, with --full for the paper's
// durations (hours; checkpoints, rerun to resume) — then analyses them,
// prints one line per case and writes the report with every figure
// (DIR/report). Runs already complete are skipped; interrupted ones resumed.
#include <omp.h>

#include <filesystem>
#include <iostream>

#include "analysis/analyze.h"
#include "analysis/open_trajectory.h"
#include "analysis/steady_state.h"
#include "cli.h"
#include "commands.h"
#include "paper_cases.h"
#include "report/write_report.h"
#include "run_support.h"
#include "sim/trajectory_writer.h"

namespace drumseg::app {

namespace fs = std::filesystem;

int run_reproduce(const Args& args) {
  std::string out;
  double duration = 4.0, average_from = 1.0, mu = 0.28;
  int threads = 2;
  po::options_description opts("Reproduce options");
  opts.add_options()("out,o", po::value<std::string>(&out), "output directory (required)")(
      "full", "the paper's durations: average from its stable times (30-130 s) over 500 periods")(
      "duration", po::value<double>(&duration)->default_value(4.0), "simulated seconds per case (default run)")(
      "average-from", po::value<double>(&average_from)->default_value(1.0),
      "start of the in-situ averages [s] (default run)")(
      "mu", po::value<double>(&mu)->default_value(0.28, "0.28"), "friction coefficient, grain-grain and grain-wall")(
      "threads", po::value<int>(&threads)->default_value(2), "OpenMP threads per run")(
      "force", "rerun every case, overwriting earlier runs")("quiet,q", "no progress output");
  const Parsed p = parse_command(args, opts);
  if (p.help) {
    print_help(std::cout, "drumseg reproduce --out DIR [--full] [--duration S] [--threads N] [--force]", opts);
    return 0;
  }
  if (out.empty()) throw UsageError("--out is required");
  check_range("--duration", duration, 0.05, 1e5);
  check_range("--average-from", average_from, 0.0, 1e5);
  check_range("--mu", mu, 0.0, 10.0);
  check_range("--threads", threads, 1, 1024);
  const bool full = p.vm.count("full") > 0, force = p.vm.count("force") > 0, quiet = p.vm.count("quiet") > 0;
  if (!full && average_from >= duration)
    throw UsageError("--average-from = " + std::to_string(average_from) + " must be below --duration");

  const fs::path runs_dir = fs::path(out) / "runs";
  fs::create_directories(runs_dir);
  omp_set_dynamic(0);
  install_stop_handlers();
  std::vector<std::string> runs;
  for (const analysis::PaperCase& pc : analysis::paper_cases()) {
    sim::SimConfig c = paper_case_config(pc, mu);
    c.duration = full ? pc.stable_from + 25.0 : duration;  // 500 periods at 20 Hz = 25 s
    c.average_from = full ? pc.stable_from : average_from;
    c.frame_interval = full ? 0.1 : 0.02;
    c.wall_sample_interval = 0.0;  // the in-situ wall map replaces the raw records
    c.checkpoint_interval = 30.0;
    const std::string path = (runs_dir / (c.name + ".h5")).string();
    runs.push_back(path);
    if (!force && run_complete(path)) {
      if (!quiet) std::cerr << "reproduce: " << c.name << " already complete, skipped\n";
      continue;
    }
    sim::RunOptions o;
    o.out = path;
    o.threads = threads;
    o.force = force;
    o.resume = !force && fs::exists(path);
    if (!quiet) std::cerr << "reproduce: case " << c.name << " (" << pc.n_heavy + pc.n_light << " grains, "
                          << c.duration << " s)\n";
    const sim::RunResult r = run_with_progress(c, o, "reproduce " + c.name, quiet);
    if (!r.completed) {
      std::cerr << "reproduce: interrupted; rerun the same command to continue\n";
      return 130;
    }
  }

  // One line per case: label, Q̄ (averaged from the steady-state time of the
  // mass centres, analysis::analyze_file), and that time.
  std::cout << "case            nominal_Phi  measured_Phi  pattern       Qbar [1/s]          estimator     steady_from\n";
  for (const auto& path : runs) {
    const analysis::AnalysisResult r = analysis::analyze_file(path, {}, {});
    const std::string steady_text = r.steady.found ? std::to_string(r.steady.time).substr(0, 6) + " s" : "not steady";
    const auto& est = chosen_flow(r);
    std::printf("%-15s %-12.2f %-13.3f %-13s %8.3f +- %-8.3f %-13s %s\n", fs::path(path).stem().c_str(),
                r.nominal_Phi, r.filling.Phi, r.classification.label.c_str(), est.q_bar, est.std_error,
                analysis::to_string(r.flow_used), steady_text.c_str());
  }

  report::ReportOptions report;  // rebuilt from the runs every time, into the same folder
  if (!quiet) report.note = [](const std::string& s) { std::cerr << "reproduce: " << s << "\n"; };
  const std::string report_dir = (fs::path(out) / "report").string();
  report::write_report(runs, report_dir, report);
  if (!quiet) std::cerr << "reproduce: report in " << report_dir << "/report.html (and report.md, figures/)\n";
  return 0;
}

}  // namespace drumseg::app
