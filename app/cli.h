// Shared plumbing of the drumseg subcommands: option parsing from the command
// line and an INI file (--config), the rules for output files and
// directories, and the exception type main() turns into a one-line error and
// exit code 2. Ranges are checked by the option tables (options/option_table.h).
#pragma once

#include <boost/program_options.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "options/option_table.h"

namespace drumseg::app {

namespace po = boost::program_options;

// Every command's own options are a table (options/option_table.h).
using options::check;
using options::check_value;
using options::choice;
using options::describe;
using options::flag;
using options::given;
using options::integer;
using options::numbers;
using options::numbers_value;
using options::open_above;
using options::open_below;
using options::Option;
using options::option_named;
using options::OptionTable;
using options::real;
using options::repeatable;
using options::text;
using options::text_value;
using options::texts;

// Bad input from the user: main() prints "drumseg CMD: error: what()" and exits 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The caption of the simulation keys (sim::sim_options) in a command's help.
inline constexpr const char* kSimKeysCaption =
    "Simulation parameters (INI section.key, or --section.key on the command line)";

// Result of parsing one subcommand's arguments.
struct Parsed {
  po::variables_map vm;
  bool help = false;
};

// The output rules, one for every command, so that nothing is overwritten by
// accident:
// - an output file (--out FILE) may be new; one that exists only with
//   --force. Throws UsageError with output_exists_text(path) otherwise (and
//   when it is a directory), or when its directory does not exist
//   (check_output_parent).
void check_output_file(const std::string& path, bool force);
// Throws UsageError "--out PATH: no directory DIR" when PATH's directory
// does not exist (a file could not be made there).
void check_output_parent(const std::string& path);
// "output PATH exists; pass --force to overwrite it"
std::string output_exists_text(const std::string& path);
// - an output directory (--out DIR) that the command fills may be new or
//   empty; one that holds files only with --force. Throws UsageError naming
//   it otherwise (also when it is not a directory).
void check_output_directory(const std::string& dir, bool force);
// - an output directory that the command writes the given files into (and
//   nothing else: other files may be there) may be new or an existing
//   directory; each of the files by check_output_file.
void check_output_files(const std::string& dir, const std::vector<std::string>& names, bool force);

// Parses the arguments after the subcommand name. Adds --help and --config.
// Values on the command line override those of the INI file given by
// --config; unknown options or keys, in either place, throw UsageError naming
// them. `positional` may be null.
Parsed parse_command(const std::vector<std::string>& args,
                     const po::options_description& opts,
                     const po::positional_options_description* positional = nullptr);

// Prints "usage: drumseg CMD ..." and the option table.
void print_help(std::ostream& out, const std::string& usage,
                const po::options_description& opts);

}  // namespace drumseg::app
