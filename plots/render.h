// One gnuplot session that renders one figure to a file: picks the terminal
// from the file's extension (terminal.h), runs gnuplot through
// gnuplot-iostream with its messages captured, lets the caller write the
// script, and checks that gnuplot reported no error and wrote the file.
// Never needs an X display.
#pragma once

#include <functional>
#include <ostream>
#include <string>

#include "plots/terminal.h"

namespace drumseg::plots {

// Renders to `path`. `write_script` receives the stream to gnuplot after
// `set encoding utf8`, `set terminal ...` and `set output ...` have been sent,
// and writes the figure's commands and data. Throws std::invalid_argument for
// an unsupported extension and std::runtime_error if gnuplot cannot be run,
// reports an error (its message is included) or leaves the file empty; a
// failed render (or an exception from `write_script`) removes the file.
// `size` sets the canvas (terminal.h).
void render_to_file(const std::string& path, const std::function<void(std::ostream&)>& write_script,
                    CanvasSize size = {});

// As render_to_file, with a terminal chosen by the caller (e.g. `gif animate`
// for animation.h); `path` is not checked for its extension.
void render_with_terminal(const std::string& path, const Terminal& terminal,
                          const std::function<void(std::ostream&)>& write_script);

}  // namespace drumseg::plots
