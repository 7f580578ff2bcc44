// End-to-end tests of `drumseg sweep` and `drumseg reproduce`: the job list,
// skipping finished runs, the summary table, bad input.
#include <gtest/gtest.h>

#include <fstream>
#include <set>

#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_runner.h"

namespace drumseg {
namespace {

using testing::Result;
using testing::TempDir;
using testing::run_drumseg;

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);)
    if (!l.empty()) out.push_back(l);
  return out;
}

TEST(SweepCli, EmitJobsPrintsOneCommandPerRun) {
  TempDir dir;
  const Result r = run_drumseg(dir, "sweep --Phi 0.3:0.5:0.1 --mu 0.1,0.28 --duration 2 --emit-jobs --out " +
                                        (dir / "sw").string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto cmds = lines(r.out);
  ASSERT_EQ(cmds.size(), 6u);
  EXPECT_NE(cmds[0].find("--case.target_Phi 0.3 --case.nominal_Phi -1 --contact.friction 0.1 "), std::string::npos) << cmds[0];
  EXPECT_NE(cmds[5].find("--case.target_Phi 0.5 --case.nominal_Phi -1 --contact.friction 0.28 "), std::string::npos) << cmds[5];
  EXPECT_NE(cmds[5].find("phi050_mu028.h5"), std::string::npos) << cmds[5];
  EXPECT_NE(cmds[5].find(" --case.nominal_Phi -1 "), std::string::npos) << "0.5 is no paper case: " << cmds[5];
  for (const auto& c : cmds) EXPECT_NE(c.find(" simulate "), std::string::npos);
}

TEST(SweepCli, EmittedJobsCarryTheSimulationKeysGivenToTheSweep) {
  TempDir dir;
  const Result r = run_drumseg(dir, "sweep --Phi 0.3 --mu 0.28 --duration 2 --drum.radius 0.02 --run.seed 7 "
                                    "--emit-jobs --out " + (dir / "sw").string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto cmds = lines(r.out);
  ASSERT_EQ(cmds.size(), 1u);
  EXPECT_NE(cmds[0].find(" --drum.radius '0.02'"), std::string::npos) << cmds[0];
  EXPECT_NE(cmds[0].find(" --run.seed '7'"), std::string::npos) << cmds[0];
  EXPECT_EQ(cmds[0].find("--drum.thickness"), std::string::npos) << "defaults are not repeated: " << cmds[0];
  EXPECT_EQ(cmds[0].find("--run.duration", cmds[0].find("--run.duration") + 1), std::string::npos)
      << "keys the sweep sets per run appear once: " << cmds[0];
}

TEST(SweepCli, VaryGivesTheProductOfItsValues) {
  TempDir dir;
  const Result r = run_drumseg(dir, "sweep --Phi 0.73 --mu 0.28 --duration 2 --vary light.diameter=0.004,0.0042 "
                                    "--vary contact.restitution=0.9,0.8,0.7 --run.seed 3 --emit-jobs --out " +
                                        (dir / "sw").string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto cmds = lines(r.out);
  ASSERT_EQ(cmds.size(), 6u) << r.out;
  std::set<std::string> pairs;
  for (const auto& c : cmds) {
    const auto d = c.find(" --light.diameter '"), e = c.find(" --contact.restitution '");
    ASSERT_NE(d, std::string::npos) << c;
    ASSERT_NE(e, std::string::npos) << c;
    pairs.insert(c.substr(d + 19, c.find('\'', d + 19) - d - 19) + "/" + c.substr(e + 24, c.find('\'', e + 24) - e - 24));
    EXPECT_NE(c.find(" --run.seed '3'"), std::string::npos) << c;
  }
  EXPECT_EQ(pairs, (std::set<std::string>{"0.004/0.9", "0.004/0.8", "0.004/0.7", "0.0042/0.9", "0.0042/0.8",
                                          "0.0042/0.7"}));
  EXPECT_NE(r.out.find("phi073_mu028_light.diameter-0.0042_contact.restitution-0.8.h5"), std::string::npos) << r.out;
}

TEST(SweepCli, SetsGiveOneRunPerLineAndCase) {
  TempDir dir;
  const auto design = dir / "design.txt";
  std::ofstream(design) << "# a design of two points\n"
                           "light.diameter=0.0042 contact.friction=0.15 contact.restitution=0.6\n\n"
                           "light.diameter=0.0040 contact.restitution=0.9   # grain friction at --mu\n";
  const Result r = run_drumseg(dir, "sweep --Phi 0.48,0.73 --mu 0.28 --duration 2 --sets " + design.string() +
                                        " --vary run.seed=1,2 --emit-jobs --out " + (dir / "sw").string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto cmds = lines(r.out);
  ASSERT_EQ(cmds.size(), 8u) << r.out;  // 2 sets x 2 seeds x 2 Phi
  EXPECT_NE(cmds[0].find("phi048_mu028_set01_run.seed-1.h5"), std::string::npos) << cmds[0];
  EXPECT_NE(cmds[7].find("phi073_mu028_set02_run.seed-2.h5"), std::string::npos) << cmds[7];
  // Each run is the paper case of its Phi, not that of a --config it starts from.
  EXPECT_NE(cmds[0].find(" --case.nominal_Phi 0.48 "), std::string::npos) << cmds[0];
  EXPECT_NE(cmds[7].find(" --case.nominal_Phi 0.73 "), std::string::npos) << cmds[7];
  for (size_t k = 0; k < 4; ++k) {  // set 1: its own grain friction, the rim at mu
    EXPECT_NE(cmds[k].find(" --light.diameter '0.0042'"), std::string::npos) << cmds[k];
    EXPECT_NE(cmds[k].find(" --contact.friction '0.15'"), std::string::npos) << cmds[k];
    EXPECT_EQ(cmds[k].find("--contact.friction 0.28"), std::string::npos) << cmds[k];
    EXPECT_NE(cmds[k].find(" --contact.wall_friction 0.28 "), std::string::npos) << cmds[k];
  }
  for (size_t k = 4; k < 8; ++k) {  // set 2: mu for both
    EXPECT_NE(cmds[k].find(" --contact.restitution '0.9'"), std::string::npos) << cmds[k];
    EXPECT_NE(cmds[k].find(" --contact.friction 0.28 --contact.wall_friction -1 "), std::string::npos) << cmds[k];
  }
}

// With run.dt = auto each set is checked, and run, at the step of its own
// contacts: stiffer and smaller grains than the base's need a shorter one.
TEST(SweepCli, SetsWithStifferGrainsTakeTheirOwnAutoStep) {
  TempDir dir;
  const auto design = dir / "design.txt";
  std::ofstream(design) << "light.youngs=1e8 heavy.youngs=1e8 wall.youngs=1e8 light.diameter=0.0038\n";
  const Result r = run_drumseg(dir, "sweep --Phi 0.48 --mu 0.28 --duration 2 --run.dt auto --sets " + design.string() +
                                        " --emit-jobs --out " + (dir / "sw").string());
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_EQ(lines(r.out).size(), 1u) << r.out;
  EXPECT_NE(r.out.find(" --run.dt 'auto'"), std::string::npos) << r.out;
}

TEST(SweepCli, BadSetsNameTheFileLineAndKey) {
  TempDir dir;
  const auto design = dir / "design.txt";
  for (const auto& [text, says] : std::vector<std::pair<std::string, std::string>>{
           {"light.diameter=0.004\ncontact.restitution=1.5\n", "design.txt:2: contact.restitution"},
           {"no.such=1\n", "design.txt:1: unknown simulation key 'no.such'"},
           {"contact.wall_friction=0.1\n", "contact.wall_friction is set by the sweep itself"},
           {"run.seed=1 run.seed=2\n", "run.seed given twice"},
           {"light.diameter\n", "expected KEY=VALUE"},
           {"# only a comment\n", "no parameter set"},
           {"run.seed=4\n", "run.seed is also in --sets"}}) {
    std::ofstream(design) << text;
    const Result r = run_drumseg(dir, "sweep --emit-jobs --vary run.seed=1,2 --sets " + design.string() + " --out " +
                                          (dir / "sw").string());
    EXPECT_EQ(r.code, 2) << text;
    EXPECT_EQ(lines(r.err).size(), 1u) << text << ": " << r.err;
    EXPECT_NE(r.err.find(says), std::string::npos) << text << ": " << r.err;
  }
  const Result missing = run_drumseg(dir, "sweep --emit-jobs --sets " + (dir / "none.txt").string() + " --out " +
                                              (dir / "sw").string());
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("cannot read the file"), std::string::npos) << missing.err;
}

TEST(SweepCli, BadInputIsOneLine) {
  TempDir dir;
  for (const std::string args : {"--Phi 1.5", "--mu -1", "--jobs 0", "--Phi 0.3:0.2:0.1", "--vary light.diameter",
                                 "--vary no.such=1", "--vary contact.wall_friction=0.1,0.2", "--vary contact.restitution=0.9,1.5",
                                 "--vary run.seed=1 --vary run.seed=2"}) {
    const Result r = run_drumseg(dir, "sweep --emit-jobs --out " + (dir / "sw").string() + " " + args);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_EQ(lines(r.err).size(), 1u) << args << ": " << r.err;
  }
}

// A stop request while a run's drum is filling: the sweep says so and exits
// 130, with no message of HDF5's from the worker thread's failed probe of
// the run's (not yet written) file.
TEST(SweepCli, AStopDuringTheFillEndsCleanly) {
  TempDir dir;
  const auto err = dir / "stderr";
  const std::string cmd = "'" + std::string(DRUMSEG_EXE) + "' sweep --Phi 0.8 --mu 0.28 --duration 1 --average-from 0.5 --out '" +
                          (dir / "sw").string() + "' 2>'" + err.string() + "' & pid=$!; " +
                          "for k in $(seq 600); do grep -q pouring '" + err.string() + "' && break; sleep 0.05; done; " +
                          "kill -INT $pid; wait $pid";
  const int status = std::system(cmd.c_str());
  const std::string text = testing::slurp(err);
  EXPECT_EQ(WIFEXITED(status) ? WEXITSTATUS(status) : -1, 130) << text;
  EXPECT_NE(text.find("sweep: interrupted; rerun the same command to continue"), std::string::npos) << text;
  EXPECT_EQ(text.find("HDF5"), std::string::npos) << text;
  EXPECT_FALSE(std::filesystem::exists(dir / "sw" / "phi080_mu028.h5"));
}

TEST(SweepCliSlow, RunsSkipsWhatIsDoneAndWritesTheTable) {
  TempDir dir;
  const std::string args = "sweep --Phi 0.3 --mu 0.28 --duration 0.1 --average-from 0.02 --quiet --out " +
                           (dir / "sw").string();
  const Result first = run_drumseg(dir, args);
  ASSERT_EQ(first.code, 0) << first.err;
  ASSERT_EQ(lines(first.out).size(), 1u) << first.out;
  const auto table = nlohmann::json::parse(testing::slurp(dir / "sw" / "sweep.json"));
  ASSERT_EQ(table.size(), 1u);
  EXPECT_EQ(table[0].at("name"), "phi030_mu028");
  EXPECT_NEAR(table[0].at("target_Phi").get<double>(), 0.3, 1e-12);
  EXPECT_GT(table[0].at("grains").at("total").get<int>(), 200);  // summary.json's names
  EXPECT_TRUE(table[0].at("Qbar").is_number());
  // Nothing left to do: no job emitted, and a rerun skips the finished run.
  const Result emit = run_drumseg(dir, args + " --emit-jobs");
  EXPECT_TRUE(lines(emit.out).empty()) << emit.out;
  const Result again = run_drumseg(dir, "sweep --Phi 0.3 --mu 0.28 --duration 0.1 --average-from 0.02 --out " +
                                            (dir / "sw").string());
  EXPECT_NE(again.err.find("already complete, skipped"), std::string::npos) << again.err;
}

}  // namespace
}  // namespace drumseg
