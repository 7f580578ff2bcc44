#include "plots/terminal.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace drumseg::plots {

ImageFormat image_format_for_path(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".png") return ImageFormat::png;
  if (ext == ".pdf") return ImageFormat::pdf;
  if (ext == ".svg") return ImageFormat::svg;
  throw std::invalid_argument("plot file '" + path + "': unsupported extension '" + ext +
                              "'; allowed: .png, .pdf, .svg");
}

std::vector<std::string> available_terminals() {
  std::vector<std::string> names;
  // gnuplot lists its terminals on stderr, one per line: "  name  description".
  FILE* pipe = popen("gnuplot -e 'set terminal' 2>&1", "r");
  if (!pipe) return names;
  std::string text;
  std::array<char, 4096> buffer{};
  size_t got = 0;
  while ((got = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) text.append(buffer.data(), got);
  pclose(pipe);
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string first, second;
    if (words >> first >> second && first != "Available") names.push_back(first);
  }
  return names;
}

Terminal choose_terminal(ImageFormat format, const std::vector<std::string>& available, CanvasSize size) {
  if (size.width < 100 || size.width > 10000 || size.height < 100 || size.height > 10000)
    throw std::invalid_argument("canvas size " + std::to_string(size.width) + " x " +
                                std::to_string(size.height) + ": each side must be 100..10000 pixels");
  auto has = [&](const std::string& name) {
    return std::find(available.begin(), available.end(), name) != available.end();
  };
  const std::string pixels = "size " + std::to_string(size.width) + "," + std::to_string(size.height);
  switch (format) {
    case ImageFormat::png:
      if (has("pngcairo")) return {"pngcairo", pixels + " enhanced font 'DejaVu Sans,13' linewidth 1.5"};
      if (has("png")) return {"png", pixels + " enhanced font 'DejaVuSans,13' linewidth 1.5"};
      throw std::runtime_error("gnuplot offers neither the pngcairo nor the png terminal");
    case ImageFormat::pdf:
      if (has("pdfcairo")) {
        std::ostringstream inches;
        inches << "size " << size.width / 160.0 << "in," << size.height / 160.0 << "in";
        return {"pdfcairo", inches.str() + " enhanced font 'DejaVu Sans,10' linewidth 1.5"};
      }
      throw std::runtime_error("gnuplot does not offer the pdfcairo terminal");
    case ImageFormat::svg:
      if (has("svg"))
        return {"svg", pixels + " enhanced font 'DejaVu Sans,13' linewidth 1.5 background rgb 'white'"};
      throw std::runtime_error("gnuplot does not offer the svg terminal");
  }
  throw std::invalid_argument("format: not an ImageFormat value");
}

Terminal terminal_for_path(const std::string& path, CanvasSize size) {
  const ImageFormat format = image_format_for_path(path);
  return choose_terminal(format, available_terminals(), size);
}

std::string gnuplot_quote(const std::string& text) {
  std::string quoted = "'";
  for (const char c : text) {
    quoted += c;
    if (c == '\'') quoted += '\'';
  }
  return quoted + "'";
}

}  // namespace drumseg::plots
