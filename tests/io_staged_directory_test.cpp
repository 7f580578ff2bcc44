// A directory of outputs written whole or not at all (io/staged_directory.h):
// nothing reaches the target before commit; an abandoned stage leaves the
// target's files as they were and no stage behind; commit moves every
// staged file and keeps the target's other files, or moves none when one
// cannot take its place; stages of dead processes are cleared.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "io/staged_directory.h"
#include "scratch_file.h"

namespace drumseg::io {
namespace {

namespace fs = std::filesystem;
using testing_scratch::slurp;

fs::path scratch() { return testing_scratch::scratch_dir("staged"); }

std::set<std::string> names(const fs::path& dir) {
  std::set<std::string> n;
  for (const auto& e : fs::directory_iterator(dir)) n.insert(e.path().filename().string());
  return n;
}

TEST(StagedDirectory, AbandonedLeavesTheTargetAsItWas) {
  const fs::path dir = scratch(), out = dir / "report";
  fs::create_directories(out / "figures");
  std::ofstream(out / "report.md") << "old";
  std::ofstream(out / "figures" / "a.png") << "old a";
  {
    StagedDirectory s(out);
    EXPECT_EQ(s.path().parent_path(), s.target()) << "the stage is inside the target: one filesystem";
    fs::create_directories(s.path() / "figures");
    std::ofstream(s.path() / "figures" / "a.png") << "new a";
    std::ofstream(s.path() / "report.md") << "new";
    EXPECT_EQ(slurp(out / "report.md"), "old");
  }
  EXPECT_EQ(slurp(out / "report.md"), "old");
  EXPECT_EQ(slurp(out / "figures" / "a.png"), "old a");
  EXPECT_EQ(names(out), (std::set<std::string>{"figures", "report.md"})) << "no stage left";
  fs::remove_all(dir);
}

TEST(StagedDirectory, CommitMovesEveryFileAndKeepsTheOthers) {
  const fs::path dir = scratch(), out = dir / "report";
  fs::create_directories(out / "figures");
  std::ofstream(out / "report.md") << "old";
  std::ofstream(out / "notes.txt") << "the user's";
  std::vector<fs::path> moved;
  {
    StagedDirectory s(out.string() + "/");  // a trailing slash names the same target
    EXPECT_EQ(s.target(), fs::weakly_canonical(out));
    fs::create_directories(s.path() / "figures");
    std::ofstream(s.path() / "figures" / "b.png") << "new b";
    std::ofstream(s.path() / "report.md") << "new";
    moved = s.commit();
  }
  ASSERT_EQ(moved.size(), 2u);
  EXPECT_EQ(moved[0], fs::path("figures") / "b.png") << "subdirectories first";
  EXPECT_EQ(moved[1], fs::path("report.md"));
  EXPECT_EQ(slurp(out / "report.md"), "new");
  EXPECT_EQ(slurp(out / "figures" / "b.png"), "new b");
  EXPECT_EQ(slurp(out / "notes.txt"), "the user's");
  EXPECT_EQ(names(out), (std::set<std::string>{"figures", "notes.txt", "report.md"}));
  fs::remove_all(dir);
}

TEST(StagedDirectory, CommitCreatesAMissingTarget) {
  const fs::path dir = scratch(), out = dir / "new" / "analysis";
  StagedDirectory s(out);
  std::ofstream(s.path() / "summary.json") << "{}";
  s.commit();
  EXPECT_EQ(slurp(out / "summary.json"), "{}");
  EXPECT_EQ(names(out), std::set<std::string>{"summary.json"});
  fs::remove_all(dir);
}

// A directory where a file goes: refused before any file moves.
TEST(StagedDirectory, NoFileMovesWhenOneCannotTakeItsPlace) {
  const fs::path dir = scratch(), out = dir / "res";
  fs::create_directories(out / "summary.json");
  std::ofstream(out / "flow_rates.csv") << "old";
  StagedDirectory s(out);
  std::ofstream(s.path() / "flow_rates.csv") << "new";
  std::ofstream(s.path() / "summary.json") << "{}";
  try {
    s.commit();
    ADD_FAILURE() << "a file moved onto a directory";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find((out / "summary.json").string()), std::string::npos) << e.what();
  }
  EXPECT_EQ(slurp(out / "flow_rates.csv"), "old");
  fs::remove_all(dir);
}

// A stage a killed process left (its pid gone) is removed by the next one;
// a live process's stage is not.
TEST(StagedDirectory, StagesOfDeadProcessesAreCleared) {
  const fs::path dir = scratch(), out = dir / "res";
  pid_t dead = ::fork();
  if (dead == 0) ::_exit(0);
  ASSERT_GT(dead, 0);
  int status = 0;
  ::waitpid(dead, &status, 0);  // reaped: the pid no longer names a process
  fs::create_directories(out / (".drumseg-partial-" + std::to_string(dead) + "-abcdef"));
  fs::create_directories(out / (".drumseg-partial-" + std::to_string(::getppid()) + "-abcdef"));
  {
    StagedDirectory s(out);
    s.commit();
  }
  EXPECT_EQ(names(out), std::set<std::string>{".drumseg-partial-" + std::to_string(::getppid()) + "-abcdef"});
  fs::remove_all(dir);
}

}  // namespace
}  // namespace drumseg::io
