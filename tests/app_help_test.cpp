// `drumseg COMMAND --help` prints every default as written: 0.05, not
// Boost's 17 significant digits 0.050000000000000003.
#include <gtest/gtest.h>

#include <regex>

#include "cli_runner.h"

namespace drumseg {
namespace {

using testing::Result;
using testing::TempDir;
using testing::run_drumseg;

TEST(HelpCli, DefaultsAreWrittenAsGiven) {
  TempDir dir;
  // More than 12 significant digits in a default: a binary fraction printed in full.
  const std::regex long_number(R"(\(=-?[0-9]*\.[0-9]{12,}(e[-+]?[0-9]+)?\))");
  for (const std::string command : {"theory", "simulate", "reproduce", "sweep", "analyze", "classify", "plot",
                                    "report", "export lammps"}) {
    const Result r = run_drumseg(dir, command + " --help");
    ASSERT_EQ(r.code, 0) << command << ": " << r.err;
    std::smatch m;
    EXPECT_FALSE(std::regex_search(r.out, m, long_number)) << command << ": " << m.str();
  }
  const Result sim = run_drumseg(dir, "simulate --help");
  for (const char* shown : {"--drum.radius arg (=0.05)", "--contact.friction arg (=0.28)", "--run.dt arg (=auto)",
                            "--vibration.gamma arg (=2.4)"})
    EXPECT_NE(sim.out.find(shown), std::string::npos) << shown;
}

TEST(HelpCli, OutOfRangeValuesAreEchoedAsWritten) {
  TempDir dir;
  const Result r = run_drumseg(dir, "simulate --contact.restitution 1.1 --out " + (dir / "x.h5").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("contact.restitution = 1.1 is out of range"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace drumseg
