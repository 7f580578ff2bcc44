// One gnuplot session that renders one figure to a file: picks the terminal
// from the file's extension (terminal.h), runs gnuplot through
// gnuplot-iostream with its messages captured, lets the caller write the
// script, and checks that gnuplot reported no error and wrote the file.
// Never needs an X display.
#pragma once

#include <functional>
#include <ostream>
#include <string>

namespace drumseg::plots {

// Renders to `path`. `write_script` receives the stream to gnuplot after
// `set encoding utf8`, `set terminal ...` and `set output ...` have been sent,
// and writes the figure's commands and data. Throws std::invalid_argument for
// an unsupported extension and std::runtime_error if gnuplot cannot be run,
// reports an error (its message is included) or leaves the file empty.
void render_to_file(const std::string& path, const std::function<void(std::ostream&)>& write_script);

}  // namespace drumseg::plots
