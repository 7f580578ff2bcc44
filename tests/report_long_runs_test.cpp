// The committed long runs in a report: read from one report.json or one per
// case, and never shown when their folder says (a "> " caveat opening its
// verdict.md or README.md) that they were made with an older model or measure.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "report/document.h"
#include "report/long_runs.h"

namespace drumseg::report {
namespace {

namespace fs = std::filesystem;

const fs::path kEnsembles = fs::path(DRUMSEG_SOURCE_DIR) / "data" / "results" / "ensembles";

struct Shown {
  std::string markdown, warnings;
};

Shown section_of(const fs::path& dir, const fs::path& out) {
  Document doc;
  Shown s;
  fs::create_directories(out / "figures");
  long_runs_section(doc, out, dir.string(), 3.0, [&](const std::string& w) { s.warnings += w + "\n"; });
  s.markdown = doc.markdown();
  return s;
}

fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("drumseg-long-runs-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

TEST(LongRuns, TheCommittedEnsemblesAreShownOneRowPerPour) {
  const fs::path out = scratch("out");
  const Shown s = section_of(kEnsembles, out);
  EXPECT_TRUE(s.warnings.empty()) << s.warnings;
  EXPECT_NE(s.markdown.find("## Long runs committed with drumseg"), std::string::npos);
  EXPECT_NE(s.markdown.find("4 report.json, 20 runs"), std::string::npos) << s.markdown.substr(0, 600);
  for (const char* run : {"| A_s1 |", "| B_s3 |", "| C_s5 |", "| D_s2 |"})
    EXPECT_NE(s.markdown.find(run), std::string::npos) << run;
  fs::remove_all(out);
}

TEST(LongRuns, ResultsWhoseFolderSaysTheyAreOldAreNotShown) {
  const fs::path dir = scratch("old"), out = scratch("old-out");
  fs::create_directories(dir / "A");
  fs::copy_file(kEnsembles / "A" / "report.json", dir / "A" / "report.json");
  std::ofstream(dir / "README.md") << "# Runs\n";
  EXPECT_NE(section_of(dir, out).markdown.find("| A_s1 |"), std::string::npos) << "without a caveat: shown";
  std::ofstream(dir / "README.md") << "> **Note - old mixed in-situ estimator.** made by format 1\n\n# Runs\n";
  const Shown s = section_of(dir, out);
  EXPECT_EQ(s.markdown.find("Long runs"), std::string::npos) << s.markdown;
  EXPECT_NE(s.warnings.find("long runs not shown"), std::string::npos) << s.warnings;
  EXPECT_NE(s.warnings.find("old mixed in-situ estimator"), std::string::npos) << s.warnings;
  fs::remove_all(dir);
  fs::remove_all(out);
}

// The folder the old defaults' report came from says so, and stays out.
TEST(LongRuns, TheOldScienceFolderIsNotShown) {
  const fs::path out = scratch("science-out");
  const Shown s = section_of(fs::path(DRUMSEG_SOURCE_DIR) / "data" / "results" / "science", out);
  EXPECT_EQ(s.markdown.find("Long runs"), std::string::npos);
  EXPECT_NE(s.warnings.find("long runs not shown"), std::string::npos);
  fs::remove_all(out);
}

}  // namespace
}  // namespace drumseg::report
