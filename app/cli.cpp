#include "cli.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <iostream>

namespace drumseg::app {

Parsed parse_command(const std::vector<std::string>& args,
                     const po::options_description& opts,
                     const po::positional_options_description* positional) {
  po::options_description all;
  po::options_description common("Common options");
  common.add_options()("help,h", "print this help and exit")(
      "config", po::value<std::string>(), "read options from this INI file (key = value)");
  all.add(opts).add(common);

  Parsed parsed;
  try {
    auto parser = po::command_line_parser(args).options(all);
    if (positional) parser.positional(*positional);
    po::store(parser.run(), parsed.vm);
    if (parsed.vm.count("help")) {
      parsed.help = true;
      return parsed;
    }
    if (parsed.vm.count("config")) {
      const auto path = parsed.vm["config"].as<std::string>();
      // An ifstream opens a directory without complaint and reads nothing.
      if (std::filesystem::is_directory(path))
        throw UsageError("--config: '" + path + "' is a directory, not an INI file");
      if (std::filesystem::exists(path) && !std::filesystem::is_regular_file(path))
        throw UsageError("--config: '" + path + "' is not a regular file (a device or a pipe), not an INI file");
      std::ifstream in(path);
      if (!in) throw UsageError("--config: cannot open '" + path + "'");
      // A UTF-8 byte-order mark (some editors write one) is not part of the first line.
      std::stringstream text;
      text << in.rdbuf();
      std::string body = text.str();
      if (body.rfind("\xEF\xBB\xBF", 0) == 0) body.erase(0, 3);
      std::istringstream ini(body);
      // Values already stored from the command line take precedence.
      po::store(po::parse_config_file(ini, opts, /*allow_unregistered=*/false), parsed.vm);
    }
    po::notify(parsed.vm);
  } catch (const po::unknown_option& e) {
    throw UsageError("unknown option or config key '" + e.get_option_name() + "'");
  } catch (const po::error& e) {
    throw UsageError(options::error_text(e));
  }
  return parsed;
}

void print_help(std::ostream& out, const std::string& usage,
                const po::options_description& opts) {
  out << "usage: " << usage << "\n\n" << opts << "\n"
      << "  -h [ --help ]          print this help and exit\n"
      << "  --config arg           read options from this INI file (key = value);\n"
      << "                         command-line values override the file\n";
}

std::string output_exists_text(const std::string& path) {
  return "output " + path + " exists; pass --force to overwrite it";
}

namespace {

void check_new_or_forced(const std::string& path, bool force) {
  if (std::filesystem::is_directory(path)) throw UsageError("output " + path + " is a directory");
  if (std::filesystem::exists(path) && !force) throw UsageError(output_exists_text(path));
}

}  // namespace

void check_output_parent(const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (!parent.empty() && !std::filesystem::is_directory(parent))
    throw UsageError("--out " + path + ": no directory " + parent.string());
}

void check_output_file(const std::string& path, bool force) {
  check_new_or_forced(path, force);
  check_output_parent(path);
}

void check_output_files(const std::string& dir, const std::vector<std::string>& names, bool force) {
  namespace fs = std::filesystem;
  if (fs::exists(dir) && !fs::is_directory(dir)) throw UsageError("--out " + dir + " is not a directory");
  for (const auto& name : names) check_new_or_forced((fs::path(dir) / name).string(), force);
}

void check_output_directory(const std::string& dir, bool force) {
  namespace fs = std::filesystem;
  if (fs::exists(dir) && !fs::is_directory(dir)) throw UsageError("--out " + dir + " is not a directory");
  if (fs::exists(dir) && !fs::is_empty(dir) && !force)
    throw UsageError("output directory " + dir + " exists and is not empty; pass --force to overwrite its files");
}

}  // namespace drumseg::app
