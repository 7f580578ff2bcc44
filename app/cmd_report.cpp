// drumseg report: the theory-vs-simulation report (report.h) of one or more
// runs — drumseg HDF5 trajectories, LAMMPS / LIGGGHTS dumps (reader options
// as for analyze), or report.json files of earlier reports — written to DIR:
// report.md, report.html (self-contained), report.json, figures/. An
// existing non-empty DIR is refused without --force.
#include <iostream>
#include <string>
#include <vector>

#include "schema/analysis_options.h"
#include "cli.h"
#include "commands.h"
#include "options/option_table.h"
#include "report/write_report.h"

namespace drumseg::app {

int run_report(const Args& args) {
  const OptionTable table = {
      texts("run", "runs: drumseg .h5 files, LAMMPS dumps (plain or gzip) or report.json files"),
      text("out", "output directory (created)"),
      flag("force", "overwrite the files of an existing output directory"),
      flag("no-animation", "do not write the GIF animation of the first run"),
      flag("quiet", "no progress lines"),
  };
  po::options_description opts = describe("report options", table);
  opts.add(analysis::analysis_options()).add(analysis::classifier_options()).add(analysis::reader_options());
  po::positional_options_description positional;
  positional.add("run", -1);
  const Parsed parsed = parse_command(args, opts, &positional);
  if (parsed.help) {
    print_help(std::cout, "drumseg report RUN... --out DIR [--force] [--from T] [--to T] [options]", opts);
    return 0;
  }
  const auto& vm = parsed.vm;
  check(vm, table);
  if (!vm.count("run")) throw UsageError("no run given (drumseg report RUN... --out DIR)");
  if (!vm.count("out")) throw UsageError("--out DIR is required");
  report::ReportOptions o;
  o.dump = analysis::dump_options_from(vm);
  o.analysis = analysis::analysis_options_from(vm);
  o.thresholds = analysis::thresholds_from(vm);
  o.animation = !given(vm, "no-animation");
  if (!given(vm, "quiet")) o.note = [](const std::string& m) { std::cerr << m << "\n"; };
  const auto runs = vm["run"].as<std::vector<std::string>>();
  const std::string out = vm["out"].as<std::string>();
  check_output_directory(out, given(vm, "force"));
  report::write_report(runs, out, o);
  std::cout << "wrote " << out << "/{report.md, report.html, report.json, figures/}\n";
  return 0;
}

}  // namespace drumseg::app
