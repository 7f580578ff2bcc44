// End-to-end tests of `drumseg sweep` and `drumseg reproduce`: the job list,
// skipping finished runs, the summary table, bad input.
#include <gtest/gtest.h>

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
  EXPECT_NE(cmds[0].find("--case.target_Phi 0.3 --contact.friction 0.1 "), std::string::npos) << cmds[0];
  EXPECT_NE(cmds[5].find("--case.target_Phi 0.5 --contact.friction 0.28 "), std::string::npos) << cmds[5];
  EXPECT_NE(cmds[5].find("phi050_mu028.h5"), std::string::npos) << cmds[5];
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

TEST(SweepCli, BadInputIsOneLine) {
  TempDir dir;
  for (const std::string args : {"--Phi 1.5", "--mu -1", "--jobs 0", "--Phi 0.3:0.2:0.1", "--vary light.diameter",
                                 "--vary no.such=1", "--vary contact.friction=0.1,0.2", "--vary contact.restitution=0.9,1.5",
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
