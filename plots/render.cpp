#include "plots/render.h"

#include <gnuplot-iostream.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>

#include "plots/terminal.h"

namespace drumseg::plots {
namespace {

// A fresh file name in the temporary directory for gnuplot's messages.
std::filesystem::path message_log_path() {
  std::random_device seed;
  std::ostringstream name;
  name << "drumseg-gnuplot-" << std::hex << seed() << seed() << ".log";
  return std::filesystem::temp_directory_path() / name.str();
}

// gnuplot echoes a failing command as "gnuplot> cmd", then a caret line and
// "line N: message"; warnings come without the echo and are not errors.
std::string error_lines(const std::string& log) {
  if (log.find("gnuplot> ") == std::string::npos) return {};
  std::istringstream in(log);
  std::string line, summary;
  while (std::getline(in, line)) {
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '^') continue;
    if (!summary.empty()) summary += " | ";
    summary += line.substr(first);
  }
  return summary;
}

}  // namespace

void render_to_file(const std::string& path, const std::function<void(std::ostream&)>& write_script,
                    CanvasSize size) {
  render_with_terminal(path, terminal_for_path(path, size), write_script);
}

void render_with_terminal(const std::string& path, const Terminal& terminal,
                          const std::function<void(std::ostream&)>& write_script) {
  const auto log_path = message_log_path();
  // Fail here, with one clear message, if the file cannot be written.
  if (!std::ofstream(path, std::ios::binary | std::ios::trunc))
    throw std::runtime_error("cannot write the plot file '" + path + "'");
  std::error_code ec;
  // A failed render leaves neither the plot file nor the message log.
  const auto discard = [&] {
    std::filesystem::remove(path, ec);
    std::filesystem::remove(log_path, ec);
  };
  try {
    // gnuplot's stdout goes nowhere (it would get the image should
    // `set output` fail), its messages into the log.
    Gnuplot gp("gnuplot >/dev/null 2>" + log_path.string());
    gp << "set encoding utf8\n"
       << "set terminal " << terminal.name << " " << terminal.options << "\n"
       << "set output " << gnuplot_quote(path) << "\n";
    write_script(gp);
    gp << "unset output\n";
    // Leaving this scope closes the pipe and waits for gnuplot to finish.
  } catch (...) {
    discard();
    throw;
  }

  std::string log;
  {
    std::ifstream in(log_path);
    std::ostringstream text;
    text << in.rdbuf();
    log = text.str();
  }
  std::filesystem::remove(log_path, ec);
  if (const auto errors = error_lines(log); !errors.empty()) {
    discard();
    throw std::runtime_error("gnuplot failed on '" + path + "': " + errors);
  }
  if (!std::filesystem::exists(path, ec) || std::filesystem::file_size(path, ec) == 0) {
    discard();
    throw std::runtime_error("gnuplot did not write '" + path + "'" + (log.empty() ? "" : ": " + log));
  }
}

}  // namespace drumseg::plots
