// Terminal choice (plots/terminal.h): from the extension, with fallbacks.
#include "plots/terminal.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

namespace drumseg::plots {
namespace {

TEST(PlotsTerminal, FormatFromExtension) {
  EXPECT_EQ(image_format_for_path("out/fig.png"), ImageFormat::png);
  EXPECT_EQ(image_format_for_path("fig.PDF"), ImageFormat::pdf);
  EXPECT_EQ(image_format_for_path("a.b/fig.svg"), ImageFormat::svg);
  EXPECT_THROW(image_format_for_path("fig.xyz"), std::invalid_argument);
  EXPECT_THROW(image_format_for_path("fig"), std::invalid_argument);
  EXPECT_THROW(image_format_for_path("png"), std::invalid_argument);
}

TEST(PlotsTerminal, PrefersCairoAndFallsBack) {
  EXPECT_EQ(choose_terminal(ImageFormat::png, {"png", "pngcairo", "svg"}).name, "pngcairo");
  EXPECT_EQ(choose_terminal(ImageFormat::png, {"png", "svg"}).name, "png");
  EXPECT_EQ(choose_terminal(ImageFormat::pdf, {"pdfcairo"}).name, "pdfcairo");
  EXPECT_EQ(choose_terminal(ImageFormat::svg, {"svg"}).name, "svg");
  EXPECT_THROW(choose_terminal(ImageFormat::png, {"svg", "dumb"}), std::runtime_error);
  EXPECT_THROW(choose_terminal(ImageFormat::pdf, {"png"}), std::runtime_error);
  EXPECT_THROW(choose_terminal(ImageFormat::svg, {}), std::runtime_error);
}

TEST(PlotsTerminal, InstalledGnuplotOffersTheFileTerminals) {
  const auto available = available_terminals();
  ASSERT_FALSE(available.empty()) << "gnuplot not found";
  EXPECT_NO_THROW(choose_terminal(ImageFormat::png, available));
  EXPECT_NO_THROW(choose_terminal(ImageFormat::svg, available));
  EXPECT_EQ(std::count(available.begin(), available.end(), "Available"), 0);
}

TEST(PlotsTerminal, QuotesForGnuplot) {
  EXPECT_EQ(gnuplot_quote("a.png"), "'a.png'");
  EXPECT_EQ(gnuplot_quote("it's.png"), "'it''s.png'");
}

}  // namespace
}  // namespace drumseg::plots
