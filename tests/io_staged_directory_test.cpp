// A directory of outputs written whole or not at all (io/staged_directory.h):
// nothing reaches the target before commit; an abandoned stage leaves the
// target as it was and no sibling behind; commit moves every staged file,
// keeps the target's other files and leaves no sibling.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/staged_directory.h"
#include "scratch_file.h"

namespace drumseg::io {
namespace {

namespace fs = std::filesystem;

using testing_scratch::slurp;
fs::path scratch() { return testing_scratch::scratch_dir("staged"); }

int entries(const fs::path& dir) {
  int n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

TEST(StagedDirectory, AbandonedLeavesTheTargetAsItWas) {
  const fs::path dir = scratch(), out = dir / "report";
  fs::create_directories(out / "figures");
  std::ofstream(out / "report.md") << "old";
  std::ofstream(out / "figures" / "a.png") << "old a";
  {
    StagedDirectory s(out);
    EXPECT_EQ(s.path().parent_path(), dir);
    fs::create_directories(s.path() / "figures");
    std::ofstream(s.path() / "figures" / "a.png") << "new a";
    std::ofstream(s.path() / "report.md") << "new";
    EXPECT_EQ(slurp(out / "report.md"), "old");
  }
  EXPECT_EQ(slurp(out / "report.md"), "old");
  EXPECT_EQ(slurp(out / "figures" / "a.png"), "old a");
  EXPECT_EQ(entries(dir), 1) << "no stage left beside the target";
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
    EXPECT_EQ(s.target(), out);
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
  EXPECT_EQ(entries(dir), 1);
  fs::remove_all(dir);
}

TEST(StagedDirectory, CommitCreatesAMissingTarget) {
  const fs::path dir = scratch(), out = dir / "new" / "analysis";
  fs::create_directories(dir / "new");
  StagedDirectory s(out);
  std::ofstream(s.path() / "summary.json") << "{}";
  s.commit();
  EXPECT_EQ(slurp(out / "summary.json"), "{}");
  EXPECT_EQ(entries(dir / "new"), 1);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace drumseg::io
