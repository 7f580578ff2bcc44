// Choice of the gnuplot output terminal from an output file's extension:
// .png -> pngcairo (fallback: png, libgd), .pdf -> pdfcairo, .svg -> svg
// (case-insensitive). All of them write files; none needs an X display.
// An unknown extension throws std::invalid_argument; a format the installed
// gnuplot cannot write throws std::runtime_error.
#pragma once

#include <string>
#include <vector>

namespace drumseg::plots {

enum class ImageFormat { png, pdf, svg };

// Format for the extension of `path`; throws std::invalid_argument naming the
// path and the allowed extensions.
ImageFormat image_format_for_path(const std::string& path);

// Canvas size in pixels for PNG and SVG; PDF gets the same shape at 160
// pixels per inch (the default 1200 x 800 is 7.5 x 5 in). Fonts keep their
// size, so a larger canvas holds more panels at the same text size.
struct CanvasSize {
  int width = 1200;
  int height = 800;
};

// A gnuplot terminal: `set terminal <name> <options>`.
struct Terminal {
  std::string name;
  std::string options;
};

// Terminal names the installed gnuplot offers (parsed from the output of
// `gnuplot -e "set terminal"`); empty if gnuplot cannot be run.
std::vector<std::string> available_terminals();

// Best terminal for `format` among `available` (see above for the order of
// preference), with size and font settings; throws std::runtime_error if none
// of the candidates is available and std::invalid_argument for a canvas
// dimension outside 100..10000 pixels.
Terminal choose_terminal(ImageFormat format, const std::vector<std::string>& available,
                         CanvasSize size = {});

// choose_terminal(image_format_for_path(path), available_terminals(), size).
Terminal terminal_for_path(const std::string& path, CanvasSize size = {});

// Quotes `text` as a gnuplot single-quoted string ('' stands for ').
std::string gnuplot_quote(const std::string& text);

}  // namespace drumseg::plots
