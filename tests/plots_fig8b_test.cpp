// Fig. 8b (plots/fig8b.h): renders an SVG whose text carries the curves'
// labels and the zero crossings; bad input throws.
#include "plots/fig8b.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>

namespace drumseg::plots {
namespace {

namespace fs = std::filesystem;

fs::path temp_file(const std::string& ext) {
  std::random_device seed;
  return fs::temp_directory_path() / ("drumseg-fig8b-" + std::to_string(seed()) + ext);
}

TEST(PlotsFig8b, SvgShowsCurvesAndZeroCrossings) {
  const auto path = temp_file(".svg");
  plot_fig8b(path.string(), {0.1, 0.28}, 2.4);
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  fs::remove(path);
  const std::string svg = text.str();
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("μ = 0.1"), std::string::npos);
  EXPECT_NE(svg.find("μ = 0.28"), std::string::npos);
  EXPECT_NE(svg.find("Φ* = 0.3767"), std::string::npos);  // 2 atan(0.672)/pi
  EXPECT_NE(svg.find("Φ* = 0.1500"), std::string::npos);  // 2 atan(0.24)/pi
}

TEST(PlotsFig8b, PdfIsWritten) {
  const auto path = temp_file(".pdf");
  plot_fig8b(path.string(), {0.28}, 2.4);
  std::ifstream in(path, std::ios::binary);
  std::string head(4, '\0');
  in.read(head.data(), 4);
  fs::remove(path);
  EXPECT_EQ(head, "%PDF");
}

TEST(PlotsFig8b, BadInputThrows) {
  EXPECT_THROW(plot_fig8b(temp_file(".png").string(), {}, 2.4), std::invalid_argument);
  EXPECT_THROW(plot_fig8b(temp_file(".png").string(), {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7}, 2.4),
               std::invalid_argument);
  EXPECT_THROW(plot_fig8b(temp_file(".png").string(), {-0.1}, 2.4), std::invalid_argument);
  EXPECT_THROW(plot_fig8b(temp_file(".png").string(), {0.28}, 0.0), std::invalid_argument);
  const auto xyz = temp_file(".xyz");
  EXPECT_THROW(plot_fig8b(xyz.string(), {0.28}, 2.4), std::invalid_argument);
  EXPECT_FALSE(fs::exists(xyz));
}

}  // namespace
}  // namespace drumseg::plots
