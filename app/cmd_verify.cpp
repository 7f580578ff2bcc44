// drumseg verify: reads every byte a run's readers trust and checks it
// against its checksum or digest (io/run_check.h): one line per file,
// "intact" or each damage found; exit 1 when any file is damaged.
#include <filesystem>
#include <iostream>

#include "cli.h"
#include "commands.h"
#include "io/run_check.h"
#include "options/option_table.h"
#include "sim/checkpoint.h"
#include "sim/hdf5_io.h"
#include "sim/trajectory_reader.h"

namespace drumseg::app {

namespace {

// The checkpoint is sim/'s, above io/: its newest valid slot (the grains
// and the averages' state) is read here; empty when it reads.
std::string checkpoint_damage(const std::string& run) {
  try {
    sim::hdf5::with_hdf5_errors(run, [&] {
      const H5::H5File f(run, H5F_ACC_RDONLY);
      sim::Averages averages(sim::read_config(run));
      sim::read_newest_checkpoint(f, run, &averages);
    });
    return "";
  } catch (const std::exception& e) {
    return std::string("checkpoint: ") + e.what();
  }
}

}  // namespace

int run_verify(const Args& args) {
  const OptionTable table = {
      texts("runs", "drumseg runs or state files (HDF5)"),
  };
  const po::options_description opts = describe("verify options", table);
  po::positional_options_description positional;
  positional.add("runs", -1);
  const Parsed p = parse_command(args, opts, &positional);
  if (p.help) {
    print_help(std::cout, "drumseg verify RUN.h5...", opts);
    return 0;
  }
  check(p.vm, table);
  if (!p.vm.count("runs")) throw UsageError("no run given (drumseg verify RUN.h5...)");
  const auto runs = p.vm["runs"].as<std::vector<std::string>>();
  for (const auto& run : runs)
    if (!std::filesystem::is_regular_file(run)) throw UsageError(run + " is not a file");
  int code = 0;
  for (const auto& run : runs) {
    io::RunCheck c = io::check_run(run);
    if (const std::string d = checkpoint_damage(run); !d.empty()) c.damage.push_back(d);
    for (const auto& note : c.notes) std::cerr << "verify: note: " << note << "\n";
    if (!c.intact()) {
      code = 1;
      std::cout << run << ": damaged: " << c.damage.size() << (c.more ? " or more" : "") << " finding(s)\n";
      for (const auto& d : c.damage) std::cout << "  " << d << "\n";
      continue;
    }
    std::cout << run << ": intact: format " << c.format << (c.complete ? ", complete" : ", not complete") << "; "
              << c.frames << " frames, " << c.spin_rows << " with their spins; " << c.wall_rows
              << " wall-contact rows; " << c.in_situ_groups << " in-situ groups; a valid checkpoint";
    if (!c.unchecked.empty()) {
      std::cout << "; no digests in this format for:";
      for (size_t k = 0; k < c.unchecked.size(); ++k) std::cout << (k ? ";" : "") << " " << c.unchecked[k];
    }
    std::cout << "\n";
  }
  return code;
}

}  // namespace drumseg::app
