// drumseg: the command-line front end. Dispatches to one subcommand; only
// here are exceptions turned into a one-line message and an exit code
// (2: bad input, 1: a failure while running, 3: not yet available).
#include <cstring>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "cli.h"
#include "commands.h"
#include "drumseg_version.h"
#include "sim/run.h"
#include "sim/trajectory_writer.h"

namespace {

using drumseg::app::Args;

struct Command {
  const char* name;
  const char* summary;
  int (*run)(const Args&);  // null: not yet available
};

constexpr Command kCommands[] = {
    {"theory", "tables and plots of Eq. 4 (wall drive) and Eq. 5 (buoyancy)", drumseg::app::run_theory},
    {"simulate", "run the vibrating-drum DEM and write an HDF5 trajectory", drumseg::app::run_simulate},
    {"analyze", "measures of a trajectory: mass centres, flow rates, wall-force maps", drumseg::app::run_analyze},
    {"classify", "segregation pattern of trajectory files", drumseg::app::run_classify},
    {"plot", "draw one of the paper's figures from runs or analysis outputs", drumseg::app::run_plot},
    {"report", "theory-vs-simulation report (Markdown and HTML)", drumseg::app::run_report},
    {"reproduce", "the main job: the paper's four cases, figures and report", drumseg::app::run_reproduce},
    {"sweep", "the Q(Phi) sweep of the paper's Fig. 10", drumseg::app::run_sweep},
    {"export", "write an input deck for another code (LAMMPS)", drumseg::app::run_export},
    {"state", "save a run's newest checkpoint as a small state file (simulate --from-state)", drumseg::app::run_state},
    {"verify", "check every frame, sample and record of runs against their checksums and digests", drumseg::app::run_verify},
};

void print_usage(std::ostream& out) {
  out << "usage: drumseg COMMAND [options]   (drumseg COMMAND --help for its options)\n\n"
         "commands:\n";
  for (const auto& c : kCommands)
    out << "  " << c.name << std::string(12 - std::strlen(c.name), ' ') << c.summary
        << (c.run ? "" : " [not yet available]") << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    print_usage(std::cerr);
    return 2;
  }
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    print_usage(std::cout);
    return 0;
  }
  if (name == "--version") {
    std::cout << "drumseg " << drumseg::kVersion << "\n";
    return 0;
  }
  for (const auto& c : kCommands) {
    if (name != c.name) continue;
    if (!c.run) {
      std::cerr << "drumseg " << name << ": not yet available in this version\n";
      return 3;
    }
    try {
      return c.run(Args(argv + 2, argv + argc));
    } catch (const drumseg::sim::Interrupted& e) {
      std::cerr << "drumseg " << name << ": " << e.what() << "\n";
      return 130;
    } catch (const drumseg::sim::OutputExists& e) {
      std::cerr << "drumseg " << name << ": error: " << drumseg::app::output_exists_text(e.path)
                << " or --resume to continue it\n";
      return 2;
    } catch (const drumseg::app::UsageError& e) {
      std::cerr << "drumseg " << name << ": error: " << e.what() << "\n";
      return 2;
    } catch (const std::invalid_argument& e) {
      std::cerr << "drumseg " << name << ": error: " << e.what() << "\n";
      return 2;
    } catch (const std::exception& e) {
      std::cerr << "drumseg " << name << ": error: " << e.what() << "\n";
      return 1;
    }
  }
  std::cerr << "drumseg: unknown command '" << name << "' (drumseg --help lists them)\n";
  return 2;
}
