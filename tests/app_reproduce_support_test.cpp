// What drumseg reproduce runs on: the choice of a shipped state per paper
// case, and child runs side by side.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "job_runner.h"
#include "shipped_states.h"

namespace {

using namespace drumseg::app;
namespace fs = std::filesystem;

ShippedState state(const std::string& path, double Phi, bool target, long seed, double t, double duration) {
  ShippedState s;
  s.path = path;
  s.nominal_Phi = Phi;
  s.target_fill = target;
  s.seed = seed;
  s.time = t;
  s.run_duration = duration;
  return s;
}

const drumseg::analysis::PaperCase& case_letter(char c) {
  for (const auto& pc : drumseg::analysis::paper_cases())
    if (pc.letter == c) return pc;
  throw std::logic_error("no case");
}

TEST(ShippedStates, CompleteBeatsInProgressThenThePapersPhiThenSeedThenTime) {
  const std::vector<ShippedState> states{
      state("b_counts_done", 0.73, false, 1, 130, 130), state("b_target_s2_done", 0.73, true, 2, 130, 130),
      state("b_target_s1_part", 0.73, true, 1, 90, 130), state("d_part_early", 0.95, true, 1, 40, 155),
      state("d_part_late", 0.95, true, 1, 60, 155), state("a_other_phi", 0.50, true, 1, 55, 55)};
  EXPECT_EQ(state_for_case(case_letter('B'), states)->path, "b_target_s2_done");
  EXPECT_EQ(state_for_case(case_letter('D'), states)->path, "d_part_late");
  EXPECT_EQ(state_for_case(case_letter('A'), states), nullptr);  // 0.50 is not case A's 0.48
  EXPECT_EQ(state_for_case(case_letter('C'), states), nullptr);
  std::vector<ShippedState> two{state("b_counts_done", 0.73, false, 1, 130, 130),
                                state("b_target_s1_done", 0.73, true, 1, 130, 130)};
  EXPECT_EQ(state_for_case(case_letter('B'), two)->path, "b_target_s1_done");
}

// A state stands for a case by the one rule of analysis::paper_case_near.
TEST(ShippedStates, ACaseIsMatchedWithinThePaperCaseTolerance) {
  using drumseg::analysis::kPaperCaseTolerance;
  const auto& b = case_letter('B');
  const std::vector<ShippedState> inside{state("b_near", b.Phi + 0.9 * kPaperCaseTolerance, true, 1, 130, 130)};
  const std::vector<ShippedState> outside{state("b_off", b.Phi + 1.1 * kPaperCaseTolerance, true, 1, 130, 130)};
  ASSERT_NE(state_for_case(b, inside), nullptr);
  EXPECT_EQ(state_for_case(b, inside)->path, "b_near");
  EXPECT_EQ(state_for_case(b, outside), nullptr);
}

TEST(ShippedStates, ADirectionWithoutStatesGivesNone) {
  EXPECT_TRUE(find_shipped_states("/nonexistent/drumseg/states").empty());
  const fs::path dir = fs::temp_directory_path() / ("states_" + std::to_string(::getpid()));
  fs::create_directories(dir / "in_progress");
  { std::ofstream(dir / "in_progress" / "junk.h5") << "not hdf5"; }
  EXPECT_TRUE(find_shipped_states(dir.string()).empty());
  fs::remove_all(dir);
}

struct JobDir : ::testing::Test {
  fs::path dir = fs::temp_directory_path() / ("jobs_" + std::to_string(::getpid()));
  void SetUp() override { fs::create_directories(dir); }
  void TearDown() override { fs::remove_all(dir); }
  Job shell(const std::string& name, const std::string& script) {
    return {name, {"/bin/sh", "-c", script}, (dir / (name + ".log")).string()};
  }
};

TEST_F(JobDir, ExitStatusesAndLogsOfEveryJob) {
  const std::vector<int> st = run_jobs({shell("a", "echo hello; exit 0"), shell("b", "echo oops >&2; exit 3"),
                                        shell("c", "kill -9 $$")},
                                       {});
  EXPECT_EQ(st, (std::vector<int>{0, 3, 128 + 9}));
  std::ifstream a(dir / "a.log"), b(dir / "b.log");
  std::string la, lb;
  std::getline(a, la);
  std::getline(b, lb);
  EXPECT_EQ(la, "hello");
  EXPECT_EQ(lb, "oops");
}

TEST_F(JobDir, TwoAtATimeRunTogether) {
  // a waits (up to 20 s) for the file b writes: it can only succeed when both run at once.
  const std::string flag = (dir / "flag").string();
  const std::string wait = "for i in $(seq 200); do [ -e " + flag + " ] && exit 0; sleep 0.1; done; exit 1";
  JobRunOptions two;
  two.parallel = 2;
  EXPECT_EQ(run_jobs({shell("a", wait), shell("b", "touch " + flag)}, two), (std::vector<int>{0, 0}));
}

TEST_F(JobDir, OneAtATimeRunsInOrder) {
  const std::string order = (dir / "order").string();
  const std::vector<int> st =
      run_jobs({shell("a", "sleep 0.3; echo a >> " + order), shell("b", "echo b >> " + order)}, {});
  EXPECT_EQ(st, (std::vector<int>{0, 0}));
  std::ifstream f(order);
  std::string first, second;
  f >> first >> second;
  EXPECT_EQ(first + second, "ab");
}

TEST_F(JobDir, AStopTerminatesTheRunningAndStartsNoMore) {
  std::atomic<bool> stop{false};
  JobRunOptions o;
  o.stop = &stop;
  o.progress_seconds = 0.1;
  int lines = 0;
  o.progress = [&](const std::string& line) {
    if (++lines == 3) stop = true;
    EXPECT_NE(line.find("a "), std::string::npos);
  };
  const std::vector<int> st = run_jobs({shell("a", "sleep 30"), shell("b", "exit 0")}, o);
  EXPECT_EQ(st[0], 128 + 15);  // SIGTERM
  EXPECT_EQ(st[1], -1);        // never started
}

TEST_F(JobDir, LastPercentIsTheNewestInTheLog) {
  const std::string log = (dir / "p.log").string();
  { std::ofstream(log) << "simulate: 12.5%  t = 1\nsimulate: 40.0%  t = 2\nnote\n"; }
  EXPECT_EQ(last_percent(log), "40.0%");
  EXPECT_EQ(last_percent((dir / "none.log").string()), "");
}

}  // namespace
