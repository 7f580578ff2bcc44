// write_report (report/write_report.h) replaces an earlier report whole or
// not at all: a report that fails while writing leaves the earlier one as it
// was, byte for byte, with nothing beside it; one that succeeds replaces it
// and removes the figures the new one does not draw, keeping other files.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "analysis_synthetic.h"
#include "report/write_report.h"
#include "scratch_file.h"

namespace drumseg::report {
namespace {

namespace fs = std::filesystem;

using testing_scratch::slurp;

struct Scratch {
  fs::path path = testing_scratch::scratch_dir("write-report");
  ~Scratch() { fs::remove_all(path); }
  fs::path operator/(const std::string& name) const { return path / name; }
};

// Every file under dir, relative, with its bytes.
std::map<std::string, std::string> tree(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files[fs::relative(e.path(), dir).string()] = slurp(e.path());
  return files;
}

// The names whose bytes differ or that only one tree has.
std::vector<std::string> differences(const std::map<std::string, std::string>& a,
                                     const std::map<std::string, std::string>& b) {
  std::vector<std::string> names;
  for (const auto& [name, bytes] : a)
    if (!b.count(name) || b.at(name) != bytes) names.push_back(name);
  for (const auto& [name, bytes] : b)
    if (!a.count(name)) names.push_back(name);
  return names;
}

int entries(const fs::path& dir) {
  int n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

TEST(WriteReport, AFailedReportLeavesTheEarlierOneWhole) {
  const Scratch dir;
  using namespace analysis;
  synthetic::Spec ccw;
  ccw.pattern = synthetic::Pattern::ccw_two_eye;
  ccw.grains = 200;
  ccw.duration = 4.0;
  ccw.Phi = 0.65;
  synthetic::Trajectory a(ccw);
  synthetic::write_case(a, (dir / "ccw.h5").string(), "ccw073", 0.73, false);
  synthetic::Spec cw = ccw;
  cw.pattern = synthetic::Pattern::cw_two_eye;
  cw.Phi = 0.9;
  cw.seed = 11;
  synthetic::Trajectory b(cw);
  synthetic::write_case(b, (dir / "cw.h5").string(), "cw095", 0.95, true);  // with a wall-force map

  ReportOptions o;
  o.animation = false;
  o.warn = [](const std::string&) {};
  const fs::path out = dir / "rep";
  write_report({(dir / "ccw.h5").string(), (dir / "cw.h5").string()}, out.string(), o);
  std::ofstream(out / "notes.txt") << "the user's";
  const auto before = tree(out);
  ASSERT_TRUE(before.count("figures/fig6_wall_force_maps.png"));

  // Fails after every figure and section is made, at the writing.
  ReportOptions failing = o;
  failing.note = [](const std::string& m) {
    if (m.rfind("writing", 0) == 0) throw std::runtime_error("disk full");
  };
  EXPECT_THROW(write_report({(dir / "ccw.h5").string()}, out.string(), failing), std::runtime_error);
  EXPECT_EQ(differences(tree(out), before), std::vector<std::string>{}) << "the earlier report is untouched";
  EXPECT_EQ(entries(dir.path), 3) << "ccw.h5, cw.h5, rep: no stage left beside it";

  // Succeeds: the one-run report replaces it; the map it has no run for goes.
  write_report({(dir / "ccw.h5").string()}, out.string(), o);
  const auto after = tree(out);
  EXPECT_NE(after.at("report.md"), before.at("report.md"));
  EXPECT_EQ(after.count("figures/fig6_wall_force_maps.png"), 0u);
  EXPECT_EQ(after.at("notes.txt"), "the user's");
  EXPECT_EQ(entries(dir.path), 3);
}

}  // namespace
}  // namespace drumseg::report
