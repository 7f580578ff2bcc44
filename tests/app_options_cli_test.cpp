// Every command's options come from one table (options/option_table.h), its
// own and the reader, analysis and classifier options it shares with the
// Python module (schema/analysis_options.h): a bad value is one line naming the
// option as its INI key and the allowed range or words, exit code 2, and
// nothing written; --help shows the range.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cli_runner.h"

namespace drumseg {
namespace {

namespace fs = std::filesystem;
using testing::Result;
using testing::TempDir;
using testing::run_drumseg;
using testing::slurp;

// The help with each run of blanks and line breaks one space (the help wraps).
std::string squeezed(const std::string& s) {
  std::string out;
  for (const char ch : s) {
    const bool blank = ch == ' ' || ch == '\n';
    if (!blank || (!out.empty() && out.back() != ' ')) out += blank ? ' ' : ch;
  }
  return out;
}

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
       "average-from = 3 is out of range; allowed: [0, 2)"},
      {"sweep --emit-jobs --Phi 0.3,1 --out " + out, "Phi = 1 is out of range; allowed: [0.05, 0.99]"},
      {"sweep --emit-jobs --mu 0.1:11:1 --out " + out, "mu = 11 is out of range; allowed: [0, 10]"},
      {"theory --mu 0.1 --mu 12", "mu = 12 is out of range; allowed: [0, 10]"},
      {"theory --rho-light 0", "rho-light = 0 is out of range; allowed: [1, 1e+05]"},
      {"theory --gamma 0", "gamma = 0 is out of range; allowed: (0, 100]"},
      {"plot fig8b --mu 0.1,-1 --out " + out + ".png", "mu = -1 is out of range; allowed: [0, 10]"},
      {"export lammps --quiet --dump-interval 0 --out " + out,
       "dump-interval = 0 is out of range; allowed: (0, 1e+06]"},
      {"plot fig8b --gamma 200 --out " + out + ".png", "gamma = 200 is out of range; allowed: (0, 100]"},
      {"plot fig5 --frames 0 --out " + out + ".png " + out + ".h5",
       "frames = 0 is out of range; allowed: [1, 2000]"},
      {"plot animation --delay 1000 --out " + out + ".gif " + out + ".h5",
       "delay = 1000 is out of range; allowed: [0.01, 600]"},
      // The shared options (the file need not exist: options are checked first).
      {"analyze " + out + ".h5 --blocks 0 --out " + out, "blocks = 0 is out of range; allowed: [2, 10000]"},
      {"classify " + out + ".h5 --significance -1", "significance = -1 is out of range; allowed: [0, 1e+06]"},
      {"analyze " + out + ".h5 --flow nonsense --out " + out,
       "flow = 'nonsense' is not allowed; allowed: transport, eulerian-lab, eulerian-drum, period-mean-eulerian"},
      {"classify " + out + ".h5 --theta-bins 0", "theta-bins = 0 is out of range; allowed: [1, 10000]"},
      {"classify " + out + ".h5 --steady-floor 101", "steady-floor = 101 is out of range; allowed: [0, 100]"},
      {"analyze " + out + ".h5 --dt 1000 --out " + out, "dt = 1000 is out of range; allowed: (0, 1000)"},
      {"classify " + out + ".h5 --min-column-speed -1", "min-column-speed = -1 is out of range; allowed: [0, 1000]"},
  };
  for (const auto& c : cases) {
    const Result r = run_drumseg(dir, c.args);
    EXPECT_EQ(r.code, 2) << c.args << ": " << r.err;
    EXPECT_EQ(count_lines(r.err), 1) << c.args << ": " << r.err;
    EXPECT_NE(r.err.find("error: " + c.line + "\n"), std::string::npos) << c.args << ": " << r.err;
  }
  for (const char* ext : {"", ".h5", ".png", ".gif"}) EXPECT_FALSE(fs::exists(out + ext)) << ext;
}

// Boost.Program_options never ends a message whose value holds its own
// %token%; a config line or value holding one is refused like any other.
TEST(OptionsCli, AConfigLineHoldingAPlaceholderIsRefusedInOneLine) {
  TempDir dir;
  const auto ini = dir / "bad.ini";
  std::ofstream(ini) << "light.count 70 %invalid_line%\nheavy.count = 70\n";
  const Result line = run_drumseg(dir, "simulate --config " + ini.string() + " --out " + (dir / "o.h5").string());
  EXPECT_EQ(line.code, 2) << line.err;
  EXPECT_EQ(count_lines(line.err), 1) << line.err;
  EXPECT_NE(line.err.find("invalid line 'light.count 70 %invalid_line%'"), std::string::npos) << line.err;
  const Result value = run_drumseg(dir, "simulate --threads %value% --out " + (dir / "o.h5").string());
  EXPECT_EQ(value.code, 2) << value.err;
  EXPECT_NE(value.err.find("'%value%'"), std::string::npos) << value.err;
  EXPECT_FALSE(fs::exists(dir / "o.h5"));
}

// One output rule for every command (app/cli.h): an existing output file,
// or a directory with files, is refused without --force, with the same
// words, exit 2 and nothing changed.
TEST(OptionsCli, EveryCommandRefusesAnExistingOutputWithoutForce) {
  TempDir dir;
  const auto touch = [](const fs::path& p, const std::string& text = "keep") { std::ofstream(p) << text; };
  const fs::path run = dir / "run.h5", png = dir / "old.png", gif = dir / "old.gif", h5 = dir / "old.h5";
  const fs::path full = dir / "full", deck = dir / "deck";
  for (const auto& p : {run, png, gif, h5}) touch(p);
  fs::create_directories(full);
  touch(full / "other.txt");
  fs::create_directories(deck);
  touch(deck / "drum.in");
  const std::string file_rule = "exists; pass --force to overwrite it";
  const std::string dir_rule = "output directory " + full.string() + " exists and is not empty; pass --force";
  const struct {
    std::string args, line;
  } cases[] = {
      {"state " + run.string() + " --out " + h5.string(), "output " + h5.string() + " " + file_rule},
      {"plot fig8b --out " + png.string(), "output " + png.string() + " " + file_rule},
      {"theory --plot " + png.string(), "output " + png.string() + " " + file_rule},
      {"plot fig3b --out " + png.string() + " " + run.string(), "output " + png.string() + " " + file_rule},
      {"plot animation --out " + gif.string() + " " + run.string(), "output " + gif.string() + " " + file_rule},
      {"export lammps --quiet --out " + deck.string(), "output " + (deck / "drum.in").string() + " " + file_rule},
      {"simulate --out " + h5.string(), "output " + h5.string() + " " + file_rule + " or --resume to continue it"},
      {"analyze " + run.string() + " --out " + full.string(), dir_rule},
      {"report " + run.string() + " --out " + full.string(), dir_rule},
  };
  for (const auto& c : cases) {
    const Result r = run_drumseg(dir, c.args);
    EXPECT_EQ(r.code, 2) << c.args << ": " << r.err;
    EXPECT_EQ(count_lines(r.err), 1) << c.args << ": " << r.err;
    EXPECT_NE(r.err.find("error: " + c.line), std::string::npos) << c.args << ": " << r.err;
  }
  for (const auto& p : {png, gif, h5, full / "other.txt", deck / "drum.in"}) EXPECT_EQ(slurp(p), "keep") << p;
  EXPECT_EQ(std::distance(fs::directory_iterator(full), fs::directory_iterator()), 1);
}

// An output file in a directory that does not exist is refused in one line
// naming the directory (it was an HDF5 trace for state and simulate).
TEST(OptionsCli, AnOutputFileInAMissingDirectoryIsOneLine) {
  TempDir dir;
  const fs::path run = dir / "run.h5", missing = dir / "no" / "such";
  { std::ofstream(run) << "not read"; }
  const std::string line = ": no directory " + missing.string();
  for (const std::string& args : {"state " + run.string() + " --out " + (missing / "s.h5").string(),
                                  "simulate --quiet --light.count 4 --heavy.count 4 --out " + (missing / "r.h5").string(),
                                  "plot fig8b --out " + (missing / "f.png").string(),
                                  "theory --plot " + (missing / "t.png").string()}) {
    const Result r = run_drumseg(dir, args);
    EXPECT_EQ(r.code, 2) << args << ": " << r.err;
    EXPECT_EQ(count_lines(r.err), 1) << args << ": " << r.err;
    EXPECT_NE(r.err.find(line), std::string::npos) << args << ": " << r.err;
  }
  EXPECT_FALSE(fs::exists(dir / "no"));
}

TEST(OptionsCli, TheHelpShowsTheRangeAndTheDefault) {
  TempDir dir;
  const Result r = run_drumseg(dir, "reproduce --help");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("--jobs arg"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("OpenMP threads per case, in [1, 1024]"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--mu arg (=0.28)"), std::string::npos) << r.out;
  for (const char* command : {"analyze", "classify"}) {
    const Result shared = run_drumseg(dir, std::string(command) + " --help");
    ASSERT_EQ(shared.code, 0) << shared.err;
    const std::string help = squeezed(shared.out);
    for (const char* line :
         {"--blocks arg (=10) fewest blocks at the plateau of the standard error's blocking scan (fewer: window too "
          "short), in [2, 10000]",
          "--theta-bins arg (=36) wall-force map bins in theta, in [1, 10000]",
          "--significance arg (=3) convection needs |Qbar| >= this many standard errors, in [0, 1e+06]",
          "--flow arg (=transport) the Q̄ the classifier uses:", "one of: transport, eulerian-lab, eulerian-drum, "
          "period-mean-eulerian",
          "--dt arg seconds per timestep, for dumps without ITEM: TIME, in (0, 1000)"})
      EXPECT_NE(help.find(line), std::string::npos) << command << ": " << line << "\n" << shared.out;
  }
}

}  // namespace
}  // namespace drumseg
