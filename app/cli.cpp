#include "cli.h"

#include <cmath>
#include <filesystem>
#include <fstream>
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
      std::ifstream in(path);
      if (!in) throw UsageError("--config: cannot open '" + path + "'");
      // Values already stored from the command line take precedence.
      po::store(po::parse_config_file(in, opts, /*allow_unregistered=*/false), parsed.vm);
    }
    po::notify(parsed.vm);
  } catch (const po::unknown_option& e) {
    throw UsageError("unknown option or config key '" + e.get_option_name() + "'");
  } catch (const po::error& e) {
    throw UsageError(e.what());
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

std::vector<double> parse_number_list(const std::string& key, const std::string& text, double lo, double hi) {
  auto number = [&](const std::string& s) {
    try {
      size_t used = 0;
      const double v = std::stod(s, &used);
      if (used == s.size()) return v;
    } catch (const std::exception&) {
    }
    std::ostringstream msg;
    msg << key << ": '" << s << "' is not a number (expected a,b,c or start:stop:step; allowed: [" << lo << ", " << hi
        << "])";
    throw UsageError(msg.str());
  };
  auto to_double = [&](const std::string& s) {
    const double v = number(s);
    check_range(key, v, lo, hi);  // also refuses inf and nan
    return v;
  };
  std::vector<std::string> parts;
  const char sep = text.find(':') != std::string::npos ? ':' : ',';
  std::string cur;
  std::istringstream in(text);
  while (std::getline(in, cur, sep)) parts.push_back(cur);
  if (parts.empty()) throw UsageError(key + ": empty list");

  std::vector<double> values;
  if (sep == ':') {
    if (parts.size() != 3) throw UsageError(key + ": a range is start:stop:step");
    const double start = to_double(parts[0]), stop = to_double(parts[1]);
    const double step = number(parts[2]);
    if (!(step > 0 && std::isfinite(step)) || stop < start)
      throw UsageError(key + ": range needs a finite step > 0 and stop >= start");
    // Counted in double first: a huge span would not fit the integer.
    const double span = std::floor((stop - start) / step + 1e-9);
    if (!(span < 1e6)) throw UsageError(key + ": range has more than 1e6 values");
    const auto n = static_cast<long>(span);
    for (long i = 0; i <= n; ++i) values.push_back(start + static_cast<double>(i) * step);
  } else {
    for (const auto& p : parts) values.push_back(to_double(p));
  }
  return values;
}

void check_output_directory(const std::string& dir, bool force) {
  namespace fs = std::filesystem;
  if (fs::exists(dir) && !fs::is_directory(dir)) throw UsageError("--out " + dir + " is not a directory");
  if (fs::exists(dir) && !fs::is_empty(dir) && !force)
    throw UsageError("output directory " + dir + " exists and is not empty; pass --force to overwrite its files");
}

}  // namespace drumseg::app
