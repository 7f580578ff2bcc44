// Every command's own options come from one table (app/option_table.h): a
// bad value is one line naming the option as its INI key and the allowed
// range or words, exit code 2, and nothing written; --help shows the range.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli_runner.h"

namespace drumseg {
namespace {

namespace fs = std::filesystem;
using testing::Result;
using testing::TempDir;
using testing::run_drumseg;

int count_lines(const std::string& s) {
  int n = 0;
  for (const char ch : s) n += ch == '\n';
  return n;
}

TEST(OptionsCli, ABadValueIsOneLineNamingTheOptionAndItsRange) {
  TempDir dir;
  const std::string out = (dir / "out").string();
  const struct {
    std::string args, line;
  } cases[] = {
      {"simulate --threads 0 --out " + out + ".h5", "threads = 0 is out of range; allowed: [1, 1024]"},
      {"simulate --duration -1 --out " + out + ".h5", "duration = -1 is out of range; allowed: [0, 1e+06]"},
      {"reproduce --jobs 65 --out " + out, "jobs = 65 is out of range; allowed: [1, 64]"},
      {"reproduce --mu 11 --out " + out, "mu = 11 is out of range; allowed: [0, 10]"},
      {"sweep --emit-jobs --duration 0.01 --out " + out, "duration = 0.01 is out of range; allowed: [0.05, 1e+05]"},
      {"sweep --emit-jobs --duration 2 --average-from 3 --out " + out,
       "average-from = 3 is out of range; allowed: [0, 2]"},
      {"export lammps --quiet --dump-interval 0 --out " + out,
       "dump-interval = 0 is out of range; allowed: (0, 1e+06]"},
      {"plot fig8b --gamma 200 --out " + out + ".png", "gamma = 200 is out of range; allowed: [1e-06, 100]"},
      {"plot fig5 --frames 0 --out " + out + ".png " + out + ".h5",
       "frames = 0 is out of range; allowed: [1, 2000]"},
      {"plot animation --delay 1000 --out " + out + ".gif " + out + ".h5",
       "delay = 1000 is out of range; allowed: [0.01, 600]"},
  };
  for (const auto& c : cases) {
    const Result r = run_drumseg(dir, c.args);
    EXPECT_EQ(r.code, 2) << c.args << ": " << r.err;
    EXPECT_EQ(count_lines(r.err), 1) << c.args << ": " << r.err;
    EXPECT_NE(r.err.find("error: " + c.line), std::string::npos) << c.args << ": " << r.err;
  }
  for (const char* ext : {"", ".h5", ".png", ".gif"}) EXPECT_FALSE(fs::exists(out + ext)) << ext;
}

TEST(OptionsCli, TheHelpShowsTheRangeAndTheDefault) {
  TempDir dir;
  const Result r = run_drumseg(dir, "reproduce --help");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("--jobs arg"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("OpenMP threads per case, in [1, 1024]"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--mu arg (=0.28)"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace drumseg
