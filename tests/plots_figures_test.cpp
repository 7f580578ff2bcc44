// The paper's figures (plots/fig3b.h, fig5.h, fig6.h, fig9.h, fig10.h,
// animation.h) and the canvas/cleanup parts of render.h: each figure is
// rendered from a small synthetic data set to SVG, and the SVG text is checked
// for its titles, labels, key entries and the number of drawn grains, symbols
// and images; bad input throws std::invalid_argument and leaves no file.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <numbers>
#include <random>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "plots/animation.h"
#include "plots/fig10.h"
#include "plots/fig3b.h"
#include "plots/fig5.h"
#include "plots/fig6.h"
#include "plots/fig9.h"
#include "plots/flow_field.h"
#include "plots/render.h"
#include "plots/style.h"

namespace drumseg::plots {
namespace {

namespace fs = std::filesystem;

constexpr double kR = 0.05;  // drum radius [m]

fs::path temp_file(const std::string& ext) {
  std::random_device seed;
  return fs::temp_directory_path() / ("drumseg-figures-" + std::to_string(seed()) + std::to_string(seed()) + ext);
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Renders with `draw` to a fresh file of extension `ext`, returns its bytes
// and removes it.
std::string render(const std::string& ext, const std::function<void(const std::string&)>& draw) {
  const auto path = temp_file(ext);
  draw(path.string());
  std::string bytes = slurp(path);
  fs::remove(path);
  return bytes;
}

size_t count(const std::string& text, const std::string& needle) {
  size_t n = 0;
  for (auto at = text.find(needle); at != std::string::npos; at = text.find(needle, at + needle.size())) ++n;
  return n;
}

bool has(const std::string& text, const std::string& needle) { return text.find(needle) != std::string::npos; }

// `#RRGGBB` as gnuplot's SVG writes a fill: "rgb(169, 214, 242)", each
// component right-aligned in 3 characters ("rgb( 59,  63,  74)").
std::string svg_fill(const char* hex) {
  const auto value = std::stoul(std::string(hex + 1), nullptr, 16);
  char text[32];
  std::snprintf(text, sizeof text, "rgb(%3lu, %3lu, %3lu)", (value >> 16) & 0xff, (value >> 8) & 0xff, value & 0xff);
  return text;
}

// Symbols drawn in the plot (not the white backing gnuplot puts behind some
// of them), by gnuplot point type (pt N is SVG's #gpPt{N-1}) and colour (as
// svg_fill writes it).
std::map<std::pair<int, std::string>, size_t> symbols(const std::string& svg) {
  static const std::regex use("<use xlink:href='#gpPt([0-9]+)' transform='[^']*' color='([^']*)'/>");
  std::map<std::pair<int, std::string>, size_t> tally;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), use); it != std::sregex_iterator(); ++it)
    if ((*it)[2] != "#FFFFFF") ++tally[{std::stoi((*it)[1]) + 1, (*it)[2]}];
  return tally;
}

size_t symbols_of(const std::string& svg, int point_type, const char* colour) {
  const auto tally = symbols(svg);
  const auto it = tally.find({point_type, svg_fill(colour)});
  return it == tally.end() ? 0 : it->second;
}

// Runs `draw` on a fresh .svg path: expects std::invalid_argument and no file.
void expect_rejected(const std::function<void(const std::string&)>& draw, const std::string& why) {
  const auto path = temp_file(".svg");
  EXPECT_THROW(draw(path.string()), std::invalid_argument) << why;
  EXPECT_FALSE(fs::exists(path)) << why;
  fs::remove(path);
}

// --- render.h, terminal.h: canvas size and cleanup ---

TEST(PlotsRender, CanvasSizeReachesTheFile) {
  const std::string svg = render(".svg", [](const std::string& path) {
    render_to_file(
        path, [](std::ostream& gp) { gp << "plot x notitle\n"; }, CanvasSize{640, 360});
  });
  EXPECT_TRUE(has(svg, "width=\"640\" height=\"360\"")) << svg.substr(0, 400);
  EXPECT_THROW(choose_terminal(ImageFormat::png, {"pngcairo"}, CanvasSize{50, 800}), std::invalid_argument);
  EXPECT_NE(choose_terminal(ImageFormat::pdf, {"pdfcairo"}, CanvasSize{1600, 800}).options.find("size 10in,5in"),
            std::string::npos);
}

TEST(PlotsRender, FailedRenderLeavesNoFile) {
  const auto path = temp_file(".svg");
  EXPECT_THROW(render_to_file(path.string(), [](std::ostream& gp) { gp << "plot no_such_function(x)\n"; }),
               std::runtime_error);
  EXPECT_FALSE(fs::exists(path));
  EXPECT_THROW(render_to_file(path.string(), [](std::ostream&) { throw std::logic_error("script writer failed"); }),
               std::logic_error);
  EXPECT_FALSE(fs::exists(path));
}

// --- fig3b.h ---

Snapshot snapshot(const std::string& title, int light, int heavy) {
  Snapshot s;
  s.title = title;
  for (int i = 0; i < light + heavy; ++i) {
    s.x.push_back(-0.03 + 0.004 * i);
    s.z.push_back(0.01 + 0.002 * (i % 3));
    s.heavy.push_back(i >= light);
    s.radius.push_back(0.0015);
  }
  return s;
}

TEST(PlotsFig3b, SvgDrawsEveryGrainInItsSpeciesColour) {
  const std::string svg = render(".svg", [](const std::string& path) {
    plot_snapshots(path, {snapshot("Φ = 0.48", 3, 2), snapshot("Φ = 0.95", 1, 4)}, kR);
  });
  EXPECT_TRUE(has(svg, "(a) Φ = 0.48"));
  EXPECT_TRUE(has(svg, "(b) Φ = 0.95"));
  EXPECT_TRUE(has(svg, "light (glass)"));
  EXPECT_TRUE(has(svg, "heavy (steel)"));
  EXPECT_EQ(count(svg, ">x [mm]<"), 2u);
  EXPECT_EQ(count(svg, ">z [mm]<"), 2u);
  // One filled polygon per grain, plus one key sample per species.
  EXPECT_EQ(count(svg, "fill = '" + svg_fill(style::kGlassFill) + "'"), 3u + 1u + 1u);
  EXPECT_EQ(count(svg, "fill = '" + svg_fill(style::kSteelFill) + "'"), 2u + 4u + 1u);
}

TEST(PlotsFig3b, PngHasItsSignature) {
  const std::string png =
      render(".png", [](const std::string& path) { plot_snapshots(path, {snapshot("one", 2, 2)}, kR); });
  ASSERT_GE(png.size(), 8u);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
}

TEST(PlotsFig3b, BadInputThrowsAndWritesNothing) {
  const Snapshot good = snapshot("ok", 2, 2);
  auto with = [&](const std::function<void(Snapshot&)>& spoil) {
    Snapshot s = good;
    spoil(s);
    return s;
  };
  expect_rejected([&](const std::string& p) { plot_snapshots(p, {}, kR); }, "no panels");
  expect_rejected([&](const std::string& p) { plot_snapshots(p, {good}, 0.0); }, "drum radius 0");
  expect_rejected([&](const std::string& p) { plot_snapshots(p, {with([](Snapshot& s) { s.z.pop_back(); })}, kR); },
                  "z shorter than x");
  expect_rejected([&](const std::string& p) { plot_snapshots(p, {with([](Snapshot& s) { s.heavy.pop_back(); })}, kR); },
                  "heavy shorter than x");
  expect_rejected([&](const std::string& p) { plot_snapshots(p, {with([](Snapshot& s) { s.radius[0] = 0; })}, kR); },
                  "radius 0");
  expect_rejected([&](const std::string& p) { plot_snapshots(p, {with([](Snapshot& s) { s.x[0] = NAN; })}, kR); },
                  "NaN x");
  expect_rejected([&](const std::string& p) { plot_snapshots(p, {Snapshot{}}, kR); }, "no grains");
  expect_rejected([&](const std::string& p) { plot_snapshots(p, std::vector<Snapshot>(9, good), kR); }, "9 panels");
  static_assert(kFig3bMaxPanels == 8);
  const auto xyz = temp_file(".xyz");
  EXPECT_THROW(plot_snapshots(xyz.string(), {good}, kR), std::invalid_argument);
  EXPECT_FALSE(fs::exists(xyz));
}

// --- fig5.h ---

MassCentreSeries centres(const std::string& title, int n) {
  MassCentreSeries s;
  s.title = title;
  for (int k = 0; k < n; ++k) {
    s.t.push_back(10.0 * k);
    s.z_heavy.push_back(0.03 - 0.001 * k);
    s.z_light.push_back(0.01 + 0.001 * k);
    s.x_heavy.push_back(0.001 * std::sin(k));
    s.x_light.push_back(-0.001 * std::sin(k));
  }
  return s;
}

GrainTrack track(const std::string& label, bool heavy) {
  GrainTrack g{label, {}, {}, heavy};
  for (int p = 0; p < 20; ++p) {
    g.x.push_back(0.01 * std::cos(0.3 * p));
    g.z.push_back(0.03 + 0.01 * std::sin(0.3 * p));
  }
  return g;
}

TEST(PlotsFig5, SvgShowsMassCentresAndTracks) {
  constexpr int kTimes = 10;  // few enough that every time gets a symbol
  const std::string svg = render(".svg", [](const std::string& path) {
    plot_mass_centres(path, {centres("Φ = 0.48", kTimes)}, {{track("grain 17", true), track("grain 42", false)}}, kR);
  });
  for (const char* title : {"(a₁) Φ = 0.48", "(a₂) Φ = 0.48", "(a₃) Φ = 0.48"}) EXPECT_TRUE(has(svg, title)) << title;
  for (const char* label : {">t [s]<", ">z̄ [mm]<", ">x̄ [mm]<", ">x [mm]<", ">z [mm]<"})
    EXPECT_TRUE(has(svg, label)) << label;
  EXPECT_TRUE(has(svg, "heavy (steel)"));
  EXPECT_TRUE(has(svg, "light (glass)"));
  EXPECT_TRUE(has(svg, "grain 17"));
  EXPECT_TRUE(has(svg, "grain 42"));
  // Solid circles in the heavy colour: z̄_h and x̄_h at every time and the
  // figure key; open circles in the light colour the same for z̄_l, x̄_l.
  EXPECT_EQ(symbols_of(svg, style::kHeavyPoint, style::kHeavyLine), 2u * kTimes + 1u);
  EXPECT_EQ(symbols_of(svg, style::kLightPoint, style::kLightLine), 2u * kTimes + 1u);
  // Each track's start and key entry, solid for the heavy grain (first
  // colour), open for the light one (second colour).
  EXPECT_EQ(symbols_of(svg, style::kHeavyPoint, style::kSeries[0]), 2u);
  EXPECT_EQ(symbols_of(svg, style::kLightPoint, style::kSeries[1]), 2u);
}

TEST(PlotsFig5, BadInputThrowsAndWritesNothing) {
  const auto good = centres("ok", 5);
  const std::vector<std::vector<GrainTrack>> no_tracks{{}};
  expect_rejected([&](const std::string& p) { plot_mass_centres(p, {}, {}, kR); }, "no cases");
  expect_rejected([&](const std::string& p) { plot_mass_centres(p, {good}, {}, kR); }, "tracks_per_case too short");
  expect_rejected([&](const std::string& p) { plot_mass_centres(p, {good}, no_tracks, -1.0); }, "drum radius < 0");
  auto spoilt = good;
  spoilt.z_light.pop_back();
  expect_rejected([&](const std::string& p) { plot_mass_centres(p, {spoilt}, no_tracks, kR); }, "z_light short");
  spoilt = good;
  spoilt.t[2] = spoilt.t[1];
  expect_rejected([&](const std::string& p) { plot_mass_centres(p, {spoilt}, no_tracks, kR); }, "t repeated");
  expect_rejected([&](const std::string& p) { plot_mass_centres(p, {centres("one", 1)}, no_tracks, kR); },
                  "one time only");
  auto bad_track = track("g", false);
  bad_track.z.pop_back();
  expect_rejected([&](const std::string& p) { plot_mass_centres(p, {good}, {{bad_track}}, kR); }, "track z short");
  expect_rejected([&](const std::string& p) { plot_mass_centres(p, std::vector(7, good), std::vector(7, no_tracks[0]), kR); },
                  "7 cases");
  expect_rejected([&](const std::string& p) { plot_mass_centres(p, {good}, {std::vector(7, track("g", false))}, kR); },
                  "7 tracks");
  static_assert(kFig5MaxCases == 6 && kFig5MaxTracks == 6);
}

// --- fig6.h ---

// A map with fn = 1 + phase index, ftau in [-1, 3] N (asymmetric), and the top
// quarter of θ without data.
WallForceMap force_map(const std::string& title) {
  WallForceMap m{title, 8, 4, {}, {}, 512};
  for (int i = 0; i < m.theta_bins; ++i)
    for (int k = 0; k < m.phase_bins; ++k) {
      const bool no_data = i == 0 || i == m.theta_bins - 1;
      m.fn.push_back(no_data ? NAN : 1.0 + k);
      m.ftau.push_back(no_data ? NAN : -1.0 + 4.0 * k / (m.phase_bins - 1));
    }
  return m;
}

TEST(PlotsFig6, SvgShowsBothMapsWithTheirGuideLines) {
  const std::string svg = render(".svg", [](const std::string& path) {
    plot_wall_force_maps(path, {force_map("Φ = 0.73"), force_map("Φ = 0.95")});
  });
  EXPECT_TRUE(has(svg, "(a₁) Φ = 0.73: normal force (averaged over 512 periods)"));
  EXPECT_TRUE(has(svg, "(a₂) Φ = 0.73: tangential force (averaged over 512 periods)"));
  EXPECT_TRUE(has(svg, "(b₁) Φ = 0.95: normal force"));
  EXPECT_TRUE(has(svg, "(b₂) Φ = 0.95: tangential force"));
  EXPECT_EQ(count(svg, "<image"), 4u);  // one heat map per panel
  // Lines A-E, M, N and L labelled once in each of the four panels.
  for (const char* line : {">A<", ">B<", ">C<", ">D<", ">E<", ">M<", ">N<", ">L<"})
    EXPECT_EQ(count(svg, line), 4u) << line;
  EXPECT_EQ(count(svg, ">t / T<"), 4u);
  EXPECT_EQ(count(svg, ">θ [deg]<"), 4u);
  // The θ axis spans -180..180 in steps of 90 and t/T runs 0.5..2.
  EXPECT_TRUE(has(svg, ">-180<"));
  EXPECT_TRUE(has(svg, "> 180<"));
  EXPECT_TRUE(has(svg, ">1.75<"));
  // The tangential palette is centred at zero: ftau in [-1, 3] gives a colour
  // range [-3, 3], so its colour box is labelled down to -3.
  EXPECT_TRUE(has(svg, ">-3<"));
}

TEST(PlotsFig6, BadInputThrowsAndWritesNothing) {
  expect_rejected([](const std::string& p) { plot_wall_force_maps(p, {}); }, "no maps");
  auto m = force_map("x");
  m.fn.pop_back();
  expect_rejected([&](const std::string& p) { plot_wall_force_maps(p, {m}); }, "fn short");
  m = force_map("x");
  m.ftau[5] = INFINITY;
  expect_rejected([&](const std::string& p) { plot_wall_force_maps(p, {m}); }, "infinite ftau");
  m = force_map("x");
  m.theta_bins = 1;
  expect_rejected([&](const std::string& p) { plot_wall_force_maps(p, {m}); }, "one theta bin");
  m = force_map("x");
  m.periods_averaged = -1;
  expect_rejected([&](const std::string& p) { plot_wall_force_maps(p, {m}); }, "negative periods");
  expect_rejected([&](const std::string& p) { plot_wall_force_maps(p, std::vector(7, force_map("x"))); }, "7 maps");
  static_assert(kFig6MaxMaps == 6);
}

// --- fig9.h ---

FlowRateSeries flow(const std::string& title, double plus, double minus) {
  FlowRateSeries s;
  s.title = title;
  for (int k = 0; k < 50; ++k) {
    const double t = 0.001 * k, psi = 2 * std::numbers::pi * 20 * t;
    s.t.push_back(t);
    s.q_bottom.push_back(300 * std::cos(psi));
    s.q_middle.push_back(200 * std::cos(psi - 0.4));
    s.q_top.push_back(2 * std::sin(psi));
    s.drum_z.push_back(0.0015 * std::sin(psi));
  }
  s.qbar_plus = plus;
  s.qbar_minus = minus;
  return s;
}

TEST(PlotsFig9, SvgShowsFlowRatesMeansAndDrum) {
  const std::string svg = render(".svg", [](const std::string& path) {
    plot_flow_rates(path, {flow("Φ = 0.73", 10.0, -14.4215), flow("Φ = 0.95", 20.0, -3.3282)});
  });
  EXPECT_TRUE(has(svg, "(a) Φ = 0.73"));
  EXPECT_TRUE(has(svg, "Q̄⁺ = 10.0000,  Q̄⁻ = -14.4215,  Q̄ = -4.4215 s⁻¹ (counterclockwise)"));
  EXPECT_TRUE(has(svg, "(b) Φ = 0.95"));
  EXPECT_TRUE(has(svg, "Q̄⁺ = 20.0000,  Q̄⁻ = -3.3282,  Q̄ = 16.6718 s⁻¹ (clockwise)"));
  // The figure's key, once for both panels.
  for (const char* entry : {"<text>bottom</text>", "<text>middle</text>", "<text>top subregion</text>",
                            "<text>Q̄⁺</text>", "<text>Q̄⁻</text>", "<text>drum position</text>"})
    EXPECT_EQ(count(svg, entry), 1u) << entry;
  EXPECT_EQ(count(svg, ">t [s]<"), 2u);
  EXPECT_EQ(count(svg, "vib</tspan>"), 2u);  // the z_vib axes
  // The drum axis is labelled at its extremes, ±1.5 mm.
  EXPECT_TRUE(has(svg, ">-1.50<"));
  EXPECT_TRUE(has(svg, ">1.50<"));
}

TEST(PlotsFig9, BadInputThrowsAndWritesNothing) {
  expect_rejected([](const std::string& p) { plot_flow_rates(p, {}); }, "no cases");
  expect_rejected([](const std::string& p) { plot_flow_rates(p, {flow("x", -1, -1)}); }, "qbar_plus < 0");
  expect_rejected([](const std::string& p) { plot_flow_rates(p, {flow("x", 1, 1)}); }, "qbar_minus > 0");
  auto s = flow("x", 1, -1);
  s.drum_z.pop_back();
  expect_rejected([&](const std::string& p) { plot_flow_rates(p, {s}); }, "drum_z short");
  s = flow("x", 1, -1);
  std::swap(s.t[3], s.t[4]);
  expect_rejected([&](const std::string& p) { plot_flow_rates(p, {s}); }, "t not increasing");
  s = flow("x", 1, -1);
  s.q_middle[0] = NAN;
  expect_rejected([&](const std::string& p) { plot_flow_rates(p, {s}); }, "NaN q_middle");
  expect_rejected([&](const std::string& p) { plot_flow_rates(p, std::vector(9, flow("x", 1, -1))); }, "9 cases");
  static_assert(kFig9MaxSeries == 8);
}

// --- fig10.h ---

QbarCurve qbar_curve(double mu, int n, std::vector<double> zeros) {
  QbarCurve c{mu, {}, std::move(zeros)};
  for (int k = 0; k < n; ++k) c.points.push_back({0.4 + 0.1 * k, mu > 0.2 ? 4.0 * k - 6.0 : 3.0 * k, 0.5});
  return c;
}

TEST(PlotsFig10, SquaresForSmallerMuCirclesForLarger) {
  // μ = 0.28 first: the markers follow μ, not the order of the curves.
  const std::string svg = render(".svg", [](const std::string& path) {
    plot_qbar_vs_phi(path, {qbar_curve(0.28, 3, {0.3767, 0.6233}), qbar_curve(0.1, 5, {0.1500})},
                     {{"A", 0.48}, {"B", 0.73}, {"C", 0.87}, {"D", 0.95}});
  });
  EXPECT_TRUE(has(svg, ">μ = 0.1<"));
  EXPECT_TRUE(has(svg, ">μ = 0.28<"));
  EXPECT_TRUE(has(svg, "Φ* = 0.3767"));
  EXPECT_TRUE(has(svg, "Φ* = 0.6233"));
  EXPECT_TRUE(has(svg, "Φ* = 0.1500"));
  for (const char* letter : {"<text>A</text>", "<text>B</text>", "<text>C</text>", "<text>D</text>"})
    EXPECT_TRUE(has(svg, letter)) << letter;
  EXPECT_FALSE(has(svg, "<text>E</text>"));  // only the letters asked for
  EXPECT_TRUE(has(svg, "filling fraction Φ"));
  // One symbol per point plus the key sample: 5 filled squares (pt 5) for
  // μ = 0.1, 3 filled circles (pt 7) for μ = 0.28.
  // Colours follow μ as well: the first series colour for the smaller.
  EXPECT_EQ(symbols_of(svg, 5, style::kSeries[0]), 5u + 1u);
  EXPECT_EQ(symbols_of(svg, 7, style::kSeries[1]), 3u + 1u);
}

TEST(PlotsFig10, TwoPanelsSideBySideKeepTheMarkersOfEachMu) {
  // μ = 0.28 alone on the left, with μ = 0.1 on the right: circles in the
  // second series colour in both panels (ranked over all panels).
  const std::string svg = render(".svg", [](const std::string& path) {
    plot_qbar_panels(path,
                     {{"transport", {qbar_curve(0.28, 3, {0.3767})}},
                      {"eulerian-lab", {qbar_curve(0.1, 5, {}), qbar_curve(0.28, 3, {0.3767})}}},
                     {{"B", 0.6}});
  });
  EXPECT_TRUE(has(svg, ">transport<"));
  EXPECT_TRUE(has(svg, ">eulerian-lab<"));
  EXPECT_EQ(symbols_of(svg, 7, style::kSeries[1]), 2 * (3u + 1u));
  EXPECT_EQ(symbols_of(svg, 5, style::kSeries[0]), 5u + 1u);
  const auto good = qbar_curve(0.28, 3, {});
  expect_rejected([](const std::string& p) { plot_qbar_panels(p, {}, {}); }, "no panels");
  expect_rejected([&](const std::string& p) { plot_qbar_panels(p, {{"a", {good}}, {"b", {good}}, {"c", {good}}}, {}); },
                  "three panels");
  expect_rejected([&](const std::string& p) { plot_qbar_panels(p, {{"a", {good}}, {"b", {}}}, {}); },
                  "an empty panel");
}

TEST(PlotsFig10, BadInputThrowsAndWritesNothing) {
  const auto good = qbar_curve(0.28, 3, {});
  expect_rejected([](const std::string& p) { plot_qbar_vs_phi(p, {}, {}); }, "no curves");
  expect_rejected([&](const std::string& p) { plot_qbar_vs_phi(p, {good, good}, {}); }, "mu twice");
  auto c = good;
  c.points[1].Phi = 1.2;
  expect_rejected([&](const std::string& p) { plot_qbar_vs_phi(p, {c}, {}); }, "Phi > 1");
  c = good;
  c.points[0].qbar_err = -0.1;
  expect_rejected([&](const std::string& p) { plot_qbar_vs_phi(p, {c}, {}); }, "negative error");
  c = good;
  c.points.clear();
  expect_rejected([&](const std::string& p) { plot_qbar_vs_phi(p, {c}, {}); }, "no points");
  c = good;
  c.theory_zero_crossings_Phi = {-0.1};
  expect_rejected([&](const std::string& p) { plot_qbar_vs_phi(p, {c}, {}); }, "zero crossing < 0");
  expect_rejected([&](const std::string& p) { plot_qbar_vs_phi(p, {good}, {{"", 0.5}}); }, "empty label");
  expect_rejected([&](const std::string& p) { plot_qbar_vs_phi(p, {good}, {{"A", 1.5}}); }, "label Phi > 1");
  std::vector<QbarCurve> seven;
  for (int k = 0; k < 7; ++k) seven.push_back(qbar_curve(0.05 * (k + 1), 3, {}));
  expect_rejected([&](const std::string& p) { plot_qbar_vs_phi(p, seven, {}); }, "7 values of mu");
  static_assert(kFig10MaxFrictions == 6);
}

// --- flow_field.h ---

// A 4 x 4 grid over the drum (cells of R/2): 12 cell centres lie inside the
// circle, the 4 corners outside; the left two columns heavy, the rest light;
// every cell rises at 1 mm/s but the top row, which is empty of grains.
FlowFieldMap rising_field() {
  FlowFieldMap m;
  m.title = "rising";
  m.nx = m.nz = 4;
  m.cell = kR / 2;
  m.x0 = -kR;
  for (int iz = 0; iz < 4; ++iz)
    for (int ix = 0; ix < 4; ++ix) {
      m.ux.push_back(0.0);
      m.uz.push_back(1e-3);
      m.grains.push_back(iz == 3 ? 0.0 : 2.0);
      m.heavy_share.push_back(ix < 2 ? 1.0 : 0.0);
    }
  return m;
}

TEST(PlotsFlowField, DrawsTheCellsInsideTheDrumAndArrowsWhereGrainsAre) {
  const std::string svg = render(".svg", [](const std::string& path) { plot_flow_fields(path, {rising_field()}, kR); });
  EXPECT_TRUE(has(svg, "(a) rising"));
  EXPECT_TRUE(has(svg, "arrow of one cell (25 mm): 1.11 mm/s"));  // all speeds 1 mm/s: the 90th percentile over 0.9
  // 12 inside cells: 6 heavy, 6 light (the key adds one of each).
  EXPECT_EQ(count(svg, "fill = '" + svg_fill(style::kSteelFill) + "'"), 6u + 1u);
  EXPECT_EQ(count(svg, "fill = '" + svg_fill(style::kGlassFill) + "'"), 6u + 1u);
}

TEST(PlotsFlowField, BadInputThrowsAndWritesNothing) {
  expect_rejected([&](const std::string& p) { plot_flow_fields(p, {}, kR); }, "no maps");
  expect_rejected([&](const std::string& p) { plot_flow_fields(p, {rising_field()}, 0.0); }, "drum radius 0");
  FlowFieldMap short_uz = rising_field();
  short_uz.uz.pop_back();
  expect_rejected([&](const std::string& p) { plot_flow_fields(p, {short_uz}, kR); }, "uz short");
  FlowFieldMap no_cell = rising_field();
  no_cell.cell = 0;
  expect_rejected([&](const std::string& p) { plot_flow_fields(p, {no_cell}, kR); }, "cell 0");
}

// --- animation.h ---

// Frames in a GIF: one graphic control extension (21 F9 04) each; returns the
// delay (1/100 s) of each.
std::vector<int> gif_frame_delays(const std::string& gif) {
  std::vector<int> delays;
  const std::string marker("\x21\xF9\x04", 3);
  for (auto at = gif.find(marker); at != std::string::npos && at + 6 <= gif.size(); at = gif.find(marker, at + 3))
    delays.push_back(static_cast<unsigned char>(gif[at + 4]) | static_cast<unsigned char>(gif[at + 5]) << 8);
  return delays;
}

TEST(PlotsAnimation, GifHasOneFramePerSnapshotWithTheDelay) {
  const auto path = temp_file(".gif");
  animate_snapshots(path.string(), {snapshot("t = 0 s", 3, 3), snapshot("t = 1 s", 2, 4), snapshot("t = 2 s", 4, 2)},
                    kR, 0.25);
  const std::string gif = slurp(path);
  fs::remove(path);
  ASSERT_GE(gif.size(), 6u);
  EXPECT_EQ(gif.substr(0, 6), "GIF89a");
  EXPECT_EQ(gif_frame_delays(gif), (std::vector<int>{25, 25, 25}));
}

TEST(PlotsAnimation, BadInputThrowsAndWritesNothing) {
  const Snapshot good = snapshot("ok", 2, 2);
  for (const auto& [ext, frames, delay, why] :
       std::vector<std::tuple<std::string, std::vector<Snapshot>, double, std::string>>{
           {".png", {good}, 0.1, "not .gif"},
           {".gif", {}, 0.1, "no frames"},
           {".gif", {good}, 0.0, "zero delay"},
           {".gif", {good}, NAN, "NaN delay"},
           {".gif", {good, Snapshot{}}, 0.1, "empty frame"}}) {
    const auto path = temp_file(ext);
    EXPECT_THROW(animate_snapshots(path.string(), frames, kR, delay), std::invalid_argument) << why;
    EXPECT_FALSE(fs::exists(path)) << why;
  }
  const auto path = temp_file(".gif");
  EXPECT_THROW(animate_snapshots(path.string(), {good}, 0.0, 0.1), std::invalid_argument);
  EXPECT_FALSE(fs::exists(path));
}

}  // namespace
}  // namespace drumseg::plots
