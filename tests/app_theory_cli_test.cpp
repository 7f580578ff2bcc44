// End-to-end tests of `drumseg theory`: runs the built executable
// (DRUMSEG_EXE) and checks its exit code, JSON output, config-file handling,
// error lines and plots.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>

#include "cli_runner.h"

namespace {

namespace fs = std::filesystem;
using drumseg::testing::Result;
using drumseg::testing::slurp;

class TheoryCli : public ::testing::Test {
 protected:
  Result run(const std::string& args) const { return drumseg::testing::run_drumseg(tmp_, args); }

  fs::path write_config(const std::string& text) const {
    const auto path = dir_ / "theory.ini";
    std::ofstream(path) << text;
    return path;
  }

  static int lines(const std::string& text) {
    return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
  }

  drumseg::testing::TempDir tmp_;
  const fs::path& dir_ = tmp_.path();
};

TEST_F(TheoryCli, JsonGivesThePaperNumbers) {
  const Result r = run("theory --mu 0.28 --gamma 2.4 --json --Phi 0.3767,0.73");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_DOUBLE_EQ(j.at("mu").get<double>(), 0.28);
  EXPECT_DOUBLE_EQ(j.at("gamma").get<double>(), 2.4);
  ASSERT_EQ(j.at("zero_crossings_Phi").size(), 1u);
  EXPECT_NEAR(j["zero_crossings_Phi"][0].get<double>(), 0.3767, 1e-4);
  ASSERT_EQ(j.at("zero_crossings_phi_rad").size(), 1u);
  EXPECT_NEAR(j["zero_crossings_phi_rad"][0].get<double>(), 2 * std::atan(0.28 * 2.4), 1e-12);
  const auto& table = j.at("table");
  ASSERT_EQ(table.size(), 2u);
  EXPECT_DOUBLE_EQ(table[1].at("Phi").get<double>(), 0.73);
  EXPECT_NEAR(table[1].at("Fbar_over_mg").get<double>(), -0.248, 1e-3);
  EXPECT_EQ(table[1].at("direction"), "cw");
  EXPECT_NEAR(table[1].at("H_f_m").get<double>(), 0.05 * (1 - std::cos(0.73 * M_PI)), 1e-12);
  // (1 - 0.672 sin 0.73 pi) / 2 x (7900 + 2500) / (7900 - 2500).
  EXPECT_NEAR(table[1].at("drive_to_buoyancy").get<double>(), 0.4775578, 1e-6);
}

TEST_F(TheoryCli, DefaultGridIsZeroToOneInHundredths) {
  const Result r = run("theory --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const auto& table = j.at("table");
  ASSERT_EQ(table.size(), 101u);
  EXPECT_EQ(table.front().at("Phi").get<double>(), 0.0);
  EXPECT_EQ(table.back().at("Phi").get<double>(), 1.0);
  EXPECT_EQ(table[7].at("Phi").get<double>(), 0.07);
  EXPECT_EQ(table.front().at("direction"), "none");
  EXPECT_EQ(table[20].at("direction"), "ccw");
  EXPECT_EQ(table[50].at("direction"), "cw");
  for (size_t i = 1; i < table.size(); ++i)
    EXPECT_LT(table[i - 1].at("Phi").get<double>(), table[i].at("Phi").get<double>());
}

TEST_F(TheoryCli, HumanTableHasColumnsAndCrossing) {
  const Result r = run("theory --Phi 0:1:0.25");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* column : {"Phi", "phi [rad]", "H_f [m]", "Fbar/mg", "direction", "drive/buoyancy"})
    EXPECT_NE(r.out.find(column), std::string::npos) << column;
  EXPECT_NE(r.out.find("Phi = 0.376679"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  0.7500"), std::string::npos) << r.out;
}

TEST_F(TheoryCli, ConfigFileSetsMuAndCommandLineOverrides) {
  const auto config = write_config("mu = 0.1\ngamma = 2.4\nPhi = 0.5\n");
  const Result from_file = run("theory --json --config '" + config.string() + "'");
  ASSERT_EQ(from_file.code, 0) << from_file.err;
  const auto a = nlohmann::json::parse(from_file.out);
  EXPECT_DOUBLE_EQ(a.at("mu").get<double>(), 0.1);
  EXPECT_NEAR(a.at("zero_crossings_Phi").at(0).get<double>(), 2 * std::atan(0.24) / M_PI, 1e-12);
  EXPECT_EQ(a.at("table").size(), 1u);

  const Result overridden = run("theory --json --mu 0.28 --config '" + config.string() + "'");
  ASSERT_EQ(overridden.code, 0) << overridden.err;
  const auto b = nlohmann::json::parse(overridden.out);
  EXPECT_DOUBLE_EQ(b.at("mu").get<double>(), 0.28);
  EXPECT_NEAR(b.at("zero_crossings_Phi").at(0).get<double>(), 0.3767, 1e-4);
  EXPECT_EQ(b.at("table").size(), 1u);  // Phi still from the file
}

TEST_F(TheoryCli, UnknownConfigKeyIsExitTwoWithOneLine) {
  const auto config = write_config("mu = 0.28\nfriction = 0.3\n");
  const Result r = run("theory --json --config '" + config.string() + "'");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("friction"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST_F(TheoryCli, NegativeMuIsExitTwoNamingKeyAndRange) {
  const Result r = run("theory --mu -1");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("mu"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("[0, 10]"), std::string::npos) << r.err;
}

TEST_F(TheoryCli, OutOfRangeValuesInConfigAreRejected) {
  const Result gamma_run = run("theory --config '" + write_config("gamma = 0\n").string() + "'");
  EXPECT_EQ(gamma_run.code, 2);
  EXPECT_EQ(lines(gamma_run.err), 1) << gamma_run.err;
  EXPECT_NE(gamma_run.err.find("gamma"), std::string::npos) << gamma_run.err;
  EXPECT_NE(gamma_run.err.find("(0, 100]"), std::string::npos) << gamma_run.err;

  const Result Phi_run = run("theory --config '" + write_config("Phi = 0.5,1.2\n").string() + "'");
  EXPECT_EQ(Phi_run.code, 2);
  EXPECT_NE(Phi_run.err.find("Phi"), std::string::npos) << Phi_run.err;
  EXPECT_NE(Phi_run.err.find("[0, 1]"), std::string::npos) << Phi_run.err;

  const Result rho_run = run("theory --rho-heavy 2000");
  EXPECT_EQ(rho_run.code, 2);
  EXPECT_NE(rho_run.err.find("rho-heavy"), std::string::npos) << rho_run.err;
}

// Infinite or non-numeric ranges, and a directory as --config: one line, exit 2.
TEST_F(TheoryCli, NonFiniteRangesAndDirectoryConfigAreExitTwo) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--Phi 0:inf:0.1", "Phi = inf is out of range; allowed: [0, 1]"},
      {"--Phi nan", "Phi = nan is out of range; allowed: [0, 1]"},
      {"--Phi 0:1:inf", "Phi: range needs a finite step > 0"},
      {"--Phi 0:1:1e-300", "Phi: range has more than 1e6 values"},
      {"--Phi 0:x:0.1", "Phi: 'x' is not a number (expected a,b,c or start:stop:step; allowed: [0, 1])"},
      {"--mu 0.1,inf", "mu = inf is out of range; allowed: [0, 10]"},
      {"--config '" + dir_.string() + "'", "--config: '" + dir_.string() + "' is a directory, not an INI file"},
  };
  for (const auto& [args, piece] : cases) {
    const Result r = run("theory --json " + args);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_EQ(lines(r.err), 1) << args << ": " << r.err;
    EXPECT_NE(r.err.find(piece), std::string::npos) << args << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << args << ": " << r.out;
  }
}

TEST_F(TheoryCli, PlotWritesAPng) {
  const auto png = dir_ / "fig8b.png";
  const Result r = run("theory --json --Phi 0.5 --plot '" + png.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(nlohmann::json::parse(r.out).is_object());  // stdout holds only the JSON
  ASSERT_TRUE(fs::exists(png));
  EXPECT_GT(fs::file_size(png), 1000u);
  const std::string bytes = slurp(png);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
}

TEST_F(TheoryCli, PlotToUnknownExtensionIsExitTwo) {
  const auto xyz = dir_ / "fig8b.xyz";
  const Result r = run("theory --Phi 0.5 --plot '" + xyz.string() + "'");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(".xyz"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(xyz));
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST_F(TheoryCli, HelpExitsZero) {
  const Result r = run("theory --help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("--rho-heavy"), std::string::npos) << r.out;
}

}  // namespace
