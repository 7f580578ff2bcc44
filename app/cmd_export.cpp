// drumseg export lammps: the same drum as a LAMMPS input deck. Pours and
// settles the case's bed with drumseg (as simulate does, including
// case.target_Phi), or takes the grains of a state (--from-state: a developed
// bed, continued at its time and phase), and writes into --out DIR:
//   drum.in          the deck (lammps_export.h: constants with their reasoning,
//                    region wall, vibration, nve/sphere, thermo, dump, run)
//   drum.data        the settled bed (atom_style sphere, with velocities)
//   drum.ini         the drum description for drumseg classify/analyze --drum
//   case.ini         the config it came from (to_key_values)
//   README.txt       the commands to run it and classify its dump
// Existing files of these names in DIR are never overwritten without --force.
#include <omp.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <optional>
#include <sstream>

#include "cli.h"
#include "commands.h"
#include "options/option_table.h"
#include "run_support.h"
#include "lammps_export.h"
#include "sim/checkpoint.h"
#include "sim/initial_fill.h"
#include "io/atomic_file.h"

namespace drumseg::app {

namespace {

namespace fs = std::filesystem;

constexpr const char* kFiles[] = {"drum.in", "drum.data", "drum.ini", "case.ini", "README.txt"};

void write_file(const fs::path& path, const std::string& text) { io::write_whole_file(path, text); }

struct ExportRequest {
  sim::SimConfig config;
  std::string out;
  int threads = 1;
  bool quiet = false, force = false;
  DeckOptions deck;
  std::optional<sim::DynamicState> state;  // --from-state
};

// --from-state: the state's config with the keys given here on top, and its
// grains (checked to fit that config).
void take_state(ExportRequest& r, const std::string& from_state, const po::variables_map& vm) {
  if (!vm.count("duration")) throw UsageError("--from-state needs --duration S: the seconds LAMMPS runs on");
  r.config = config_from_state_file(from_state, r.config, vm);
  r.state = sim::read_checkpoint_state(from_state);
}

// The export's options; nothing when --help was printed.
std::optional<ExportRequest> parse_export(const Args& args) {
  ExportRequest r;
  const OptionTable table = {
      text("out,o", "directory for the deck (required; created if missing)"),
      flag("force", "overwrite the files of an earlier export in --out"),
      open_below(real("duration", 0.0, 1e6, "", "simulated time of vibration in the deck [s] (default: run.duration)")),
      open_below(real("dump-interval", 0.0, 1e6, "",
                      "simulated time between dump frames [s] (default: output.frame_interval, 0.01)")),
      text("from-state", "the bed of this state or run file instead of a pour (its config, with the keys given "
                         "here on top), continued at its time and phase"),
      integer("threads", 1, 1024, "1", "OpenMP threads for drumseg's pour and settle"),
      flag("quiet,q", "no progress output on stderr"),
  };
  po::options_description all;
  all.add(describe("Export options", table)).add(sim::sim_options(r.config, kSimKeysCaption));
  const std::string usage =
      "drumseg export lammps (--config CASE.ini | --from-state STATE.h5 --duration S) --out DIR [--force] "
      "[--duration S] [--dump-interval S] [--threads N] [sim options]";
  if (!args.empty() && (args[0] == "--help" || args[0] == "-h")) {
    print_help(std::cout, usage, all);
    return std::nullopt;
  }
  if (args.empty()) throw UsageError("no export target given; usage: " + usage);
  if (args[0] != "lammps") throw UsageError("unknown export target '" + args[0] + "'; allowed: lammps");
  const Parsed p = parse_command(Args(args.begin() + 1, args.end()), all);
  if (p.help) {
    print_help(std::cout, usage, all);
    return std::nullopt;
  }
  check(p.vm, table);
  r.out = text_value(p.vm, "out");
  if (r.out.empty()) throw UsageError("--out is required");
  r.threads = p.vm["threads"].as<int>();
  sim::finish_options(r.config, p.vm);
  if (p.vm.count("from-state")) take_state(r, p.vm["from-state"].as<std::string>(), p.vm);
  if (r.state) r.deck.start_time = r.state->time;
  r.deck.duration = p.vm.count("duration") ? p.vm["duration"].as<double>() : r.config.duration;
  r.deck.dump_interval = p.vm.count("dump-interval") ? p.vm["dump-interval"].as<double>() : r.config.frame_interval;
  r.quiet = given(p.vm, "quiet");
  r.force = given(p.vm, "force");
  return r;
}

// The grains to export: the state's, or poured and settled (to the target
// Phi when the config has one; the counts found are set in r.config).
Bed export_bed(ExportRequest& r, const std::function<void(const std::string&)>& note) {
  omp_set_dynamic(0);
  std::optional<sim::Simulation> simulation;
  if (r.state) {
    simulation.emplace(r.config, r.threads);
    simulation->restore(*r.state);
  } else if (r.config.target_Phi > 0.0) {
    sim::TargetFill t = sim::fill_to_target(r.config, r.threads, r.config.target_Phi, sim::kTargetFillTolerance,
                                             measured_Phi, sim::kTargetFillAttempts, note);
    r.config.light.count = r.config.heavy.count = t.count_per_species;
    simulation.emplace(std::move(t.sim));
  } else {
    simulation.emplace(r.config, r.threads);
    sim::pour_and_settle(*simulation, note);
  }
  return {simulation->species(), simulation->positions(), simulation->velocities(),
          simulation->angular_velocities(), r.deck.start_time, simulation->radius()};
}

}  // namespace

int run_export(const Args& args) {
  std::optional<ExportRequest> r = parse_export(args);
  if (!r) return 0;
  // Everything that can be checked is checked before the (slow) pour.
  const sim::LammpsConstants constants = sim::lammps_constants(r->config);
  (void)deck_text(r->config, constants, r->deck);
  const fs::path dir(r->out);
  check_output_files(r->out, {std::begin(kFiles), std::end(kFiles)}, r->force);
  const bool quiet = r->quiet;
  auto note = [quiet](const std::string& line) {
    if (!quiet) std::cerr << "export: " << line << "\n";
  };
  const Bed bed = export_bed(*r, note);
  const sim::SimConfig& config = r->config;
  fs::create_directories(dir);
  write_file(dir / "drum.in", deck_text(config, constants, r->deck));
  write_file(dir / "drum.data", data_text(config, bed));
  write_file(dir / "drum.ini", drum_ini_text(config, r->deck.start_time));
  write_file(dir / "case.ini",
             config_ini(config, "drumseg config of the exported case (drumseg simulate --config case.ini runs it in drumseg)"));
  write_file(dir / "README.txt", readme_text(config, r->deck, r->out));
  note("wrote " + (dir / "drum.in").string() + " (" + std::to_string(bed.species.size()) +
       " grains in drum.data); run it with: cd " + r->out + " && lmp -in drum.in");
  return 0;
}

}  // namespace drumseg::app
