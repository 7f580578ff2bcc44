// drumseg plot FIGURE --out FILE [inputs...]: draws one of the paper's
// figures to FILE (.png, .pdf or .svg; .gif for the animation):
//   fig8b      Eq. 4 drive vs phi, from --mu LIST (default 0.1,0.28), --gamma (2.4)
//   fig3b      last frame of each RUN (at most 8)
//   fig5       mass centres and grain tracks of each RUN (at most 6)
//   fig6       wall-force maps of each RUN that has one (at most 6)
//   fig9       Q_z,j of the bottom, middle, top subregions of each RUN (at most 8)
//   fig10      Q̄ vs measured Phi, from RUN files and/or report.json files
//   flow-field the grains' drift over 2 periods on the front view, over the
//              heavy share, with the rolls found (at most 4 RUNs)
//   animation  GIF of one RUN (--frames, --delay)
// RUN files are drumseg HDF5 trajectories or LAMMPS dumps (reader options as
// for analyze, window --from/--to as for analyze). An existing FILE is
// refused without --force.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "schema/analysis_options.h"
#include "cli.h"
#include "commands.h"
#include "options/option_table.h"
#include "plots/animation.h"
#include "plots/fig10.h"
#include "plots/fig3b.h"
#include "plots/fig5.h"
#include "plots/fig6.h"
#include "plots/fig8b.h"
#include "plots/fig9.h"
#include "plots/flow_field.h"
#include "plots/terminal.h"
#include "report/figure_data.h"
#include "report/qbar_curves.h"
#include "report/run_data.h"
#include "theory/paper_parameters.h"
#include "theory/table.h"

namespace drumseg::app {
namespace {

namespace fs = std::filesystem;
using report::ReportOptions;
using report::RunData;
using report::RunSummary;
using report::looks_like_json;
using report::read_report_json;

constexpr const char* kFigures = "fig8b, fig3b, fig5, fig6, fig9, fig10, flow-field, animation";
constexpr const char* kUsage = "drumseg plot FIGURE --out FILE [RUN...] [options]   (FIGURE: fig8b, fig3b, fig5, "
                               "fig6, fig9, fig10, flow-field, animation)";

void check_out(const std::string& figure, const std::string& out, bool force) {
  if (figure == "animation") {
    std::string ext = fs::path(out).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (ext != ".gif") throw UsageError("--out " + out + ": the animation is a GIF (use a .gif file)");
  } else {
    try {
      plots::image_format_for_path(out);
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--out: ") + e.what());
    }
  }
  check_output_file(out, force);
}

int plot_fig8b(const Args& args) {
  const OptionTable table = {
      text("figure", "fig8b"),
      text("out", "output file"),
      numbers("mu", theory::kMuRange.lo, theory::kMuRange.hi,
              options::numbers_text({theory::kPaperFrictions.begin(), theory::kPaperFrictions.end()}),
              "friction coefficients, comma list (1 to 6)"),
      open_below(real("gamma", theory::kGammaRange.lo, theory::kGammaRange.hi,
                      options::number_text(theory::TableSpec{}.gamma), "Gamma = A (2 pi f)^2 / g")),
      flag("force", "overwrite an existing output file"),
  };
  const po::options_description opts = describe("plot fig8b options", table);
  po::positional_options_description positional;
  positional.add("figure", 1);
  const Parsed parsed = parse_command(args, opts, &positional);
  if (parsed.help) {
    print_help(std::cout, "drumseg plot fig8b --out FILE [--mu 0.1,0.28] [--gamma 2.4]", opts);
    return 0;
  }
  const auto& vm = parsed.vm;
  check(vm, table);
  if (!vm.count("out")) throw UsageError("--out FILE is required");
  const std::string out = vm["out"].as<std::string>();
  check_out("fig8b", out, given(vm, "force"));
  const std::vector<double> mus = numbers_value(vm, table, "mu");
  if (mus.empty() || mus.size() > plots::kFig8bMaxCurves)
    throw UsageError("mu: give 1 to " + std::to_string(plots::kFig8bMaxCurves) + " values");
  const double gamma = vm["gamma"].as<double>();
  plots::plot_fig8b(out, mus, gamma);
  std::cout << "wrote " << out << "\n";
  return 0;
}

// The own options of `drumseg plot FIGURE`.
OptionTable plot_table(const std::string& figure) {
  return {
      text("figure", "the figure"),
      texts("run", figure == "fig10" ? "runs: trajectories or report.json files" : "trajectory files"),
      text("out", "output file (.png, .pdf, .svg; .gif for animation)"),
      flag("force", "overwrite an existing output file"),
      integer("frames", 1, 2000, "48", "animation: at most this many frames"),
      real("delay", 0.01, 600.0, "0.1", "animation: seconds per frame"),
  };
}

// Its options and the shared analysis, classifier and reader options.
po::options_description plot_options(const std::string& figure) {
  po::options_description opts = describe("plot options", plot_table(figure));
  opts.add(analysis::analysis_options()).add(analysis::classifier_options()).add(analysis::reader_options());
  return opts;
}

// What the runs are analysed with, from the command line.
ReportOptions report_options_from(const po::variables_map& vm) {
  ReportOptions o;
  o.dump = analysis::dump_options_from(vm);
  o.analysis = analysis::analysis_options_from(vm);
  o.thresholds = analysis::thresholds_from(vm);
  o.animation_frames = vm["frames"].as<int>();
  o.animation_delay = vm["delay"].as<double>();
  return o;
}

// Draws `figure` of the runs into `out`.
void draw_figure(const std::string& figure, const std::vector<std::string>& runs, const ReportOptions& o,
                 const std::string& out) {
  auto limit = [&](size_t n) {
    if (runs.size() > n)
      throw UsageError(figure + " draws at most " + std::to_string(n) + " runs, got " + std::to_string(runs.size()));
  };
  auto trajectories = [&]() {
    std::vector<RunData> data;
    for (const auto& r : runs) {
      if (looks_like_json(r))
        throw UsageError(r + ": " + figure + " needs trajectory files (only fig10 reads report.json)");
      data.push_back(collect_run(r, o, figure == "animation"));
    }
    return data;
  };
  if (figure == "fig3b") {
    limit(plots::kFig3bMaxPanels);
    std::vector<plots::Snapshot> panels;
    const auto data = trajectories();
    for (const auto& d : data) panels.push_back(d.last_frame);
    plots::plot_snapshots(out, panels, data.front().drum_radius);
  } else if (figure == "fig5") {
    limit(plots::kFig5MaxCases);
    const auto data = trajectories();
    std::vector<plots::MassCentreSeries> series;
    std::vector<std::vector<plots::GrainTrack>> tracks;
    for (const auto& d : data) {
      if (d.centres.t.size() < 2) throw UsageError(d.summary.path + ": fewer than 2 frames with both species");
      series.push_back(d.centres);
      tracks.push_back(d.tracks);
    }
    plots::plot_mass_centres(out, series, tracks, data.front().drum_radius);
  } else if (figure == "fig6") {
    limit(plots::kFig6MaxMaps);
    std::vector<plots::WallForceMap> maps;
    for (const auto& d : trajectories()) {
      if (!d.wall_map)
        throw UsageError(d.summary.path + ": no wall-force map (drumseg files with wall samples or in-situ maps only)");
      maps.push_back(*d.wall_map);
    }
    plots::plot_wall_force_maps(out, maps);
  } else if (figure == "fig9") {
    limit(plots::kFig9MaxSeries);
    std::vector<plots::FlowRateSeries> series;
    for (const auto& d : trajectories()) {
      if (!d.flow) throw UsageError(d.summary.path + ": fewer than 2 frames in the window");
      series.push_back(*d.flow);
    }
    plots::plot_flow_rates(out, series);
  } else if (figure == "fig10") {
    std::vector<RunSummary> summaries;
    for (const auto& r : runs) {
      if (looks_like_json(r)) {
        for (auto& s : read_report_json(r)) summaries.push_back(std::move(s));
      } else {
        summaries.push_back(collect_run(r, o, false).summary);
      }
    }
    const auto panels = qbar_panels(summaries);
    if (panels.empty()) throw UsageError("fig10: no run with a finite Q̄ and Phi");
    for (const auto& p : panels)
      if (p.curves.size() > plots::kFig10MaxFrictions)
        throw UsageError("fig10 draws at most " + std::to_string(plots::kFig10MaxFrictions) + " values of mu, got " +
                         std::to_string(p.curves.size()));
    plots::plot_qbar_panels(out, panels, qbar_letters(summaries));
  } else if (figure == "flow-field") {
    limit(plots::kFlowFieldMaxPanels);
    std::vector<plots::FlowFieldMap> maps;
    const auto data = trajectories();
    for (const auto& d : data) {
      if (!d.flow_field)
        throw UsageError(d.summary.path + ": no stroboscopic pair of frames in the window (frames at the same phase, "
                                          "at least 2 periods apart)");
      maps.push_back(*d.flow_field);
    }
    plots::plot_flow_fields(out, maps, data.front().drum_radius);
  } else {
    limit(1);
    const auto data = trajectories();
    plots::animate_snapshots(out, data.front().animation, data.front().drum_radius, o.animation_delay);
  }
}

}  // namespace

int run_plot(const Args& args) {
  if (args.empty()) throw UsageError(std::string("no figure given; one of: ") + kFigures);
  if (args[0] == "--help" || args[0] == "-h") {
    std::cout << "usage: " << kUsage << "\n(drumseg plot FIGURE --help lists the options of one figure)\n";
    return 0;
  }
  const std::string figure = args[0];
  if (figure == "fig8b") return plot_fig8b(args);
  const std::vector<std::string> known = {"fig3b", "fig5", "fig6", "fig9", "fig10", "flow-field", "animation"};
  if (std::find(known.begin(), known.end(), figure) == known.end())
    throw UsageError("unknown figure '" + figure + "'; one of: " + kFigures);

  po::options_description opts = plot_options(figure);
  po::positional_options_description positional;
  positional.add("figure", 1).add("run", -1);
  const Parsed parsed = parse_command(args, opts, &positional);
  if (parsed.help) {
    print_help(std::cout, "drumseg plot " + figure + " --out FILE RUN... [options]", opts);
    return 0;
  }
  const auto& vm = parsed.vm;
  check(vm, plot_table(figure));
  if (!vm.count("out")) throw UsageError("--out FILE is required");
  if (!vm.count("run")) throw UsageError("no input given (drumseg plot " + figure + " --out FILE RUN...)");
  const std::string out = vm["out"].as<std::string>();
  check_out(figure, out, given(vm, "force"));
  const auto runs = vm["run"].as<std::vector<std::string>>();
  for (const auto& r : runs)
    if (!fs::exists(r)) throw UsageError(r + ": no such file");
  const ReportOptions o = report_options_from(vm);
  draw_figure(figure, runs, o, out);
  std::cout << "wrote " << out << "\n";
  return 0;
}

}  // namespace drumseg::app
