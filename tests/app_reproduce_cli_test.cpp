// `drumseg reproduce` end to end on a small state: the case continues from
// the state found in --states (its time and maker in the run and in the
// report's first screen), a rerun skips the complete run, and bad input is
// one line with exit 2.
#include <gtest/gtest.h>

#include "cli_runner.h"
#include "sim/checkpoint.h"
#include "sim/trajectory_reader.h"
#include "sim/trajectory_writer.h"

namespace drumseg {
namespace {

using testing::TempDir;
using testing::run_drumseg;
using testing::slurp;

TEST(ReproduceCli, ContinuesTheShippedStateOfACaseAndSaysSoInTheReport) {
  TempDir dir;
  // A bed at case A's nominal Phi (few grains: the test is about the plumbing).
  ASSERT_EQ(run_drumseg(dir, "simulate --light.count 50 --heavy.count 50 --case.nominal_Phi 0.48 --case.name A_small "
                             "--duration 0.1 --output.frame_interval 0.05 --quiet --out " + (dir / "run.h5").string())
                .code,
            0);
  std::filesystem::create_directories(dir / "states");
  ASSERT_EQ(run_drumseg(dir, "state " + (dir / "run.h5").string() + " --made-by 'test bed' --out " +
                                 (dir / "states" / "A_small.h5").string())
                .code,
            0);
  const std::string args = "reproduce --cases A --duration 0.1 --states " + (dir / "states").string() + " --out " +
                           (dir / "out").string();
  const auto r = run_drumseg(dir, args);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("case A: continues"), std::string::npos) << r.err;
  const std::string run = (dir / "out" / "runs" / "phi048_mu028.h5").string();
  const auto params = sim::read_parameters(run);
  ASSERT_TRUE(params.count("state.time"));
  EXPECT_NEAR(std::stod(params.at("state.time")), 0.1, 1e-9);
  EXPECT_EQ(params.at("state.made_by"), "test bed");
  EXPECT_NEAR(std::stod(params.at("state.run_duration")), 0.1, 1e-9);  // the state's run was complete
  EXPECT_NEAR(sim::checkpoint_time(run), 0.2, 1e-9);  // 0.1 s of the state + 0.1 s here
  const std::string md = slurp(dir / "out" / "report" / "report.md");
  const auto panel = md.find("## The paper's four cases");
  ASSERT_NE(panel, std::string::npos);
  EXPECT_LT(panel, md.find("## Figures"));
  EXPECT_NE(md.find("continued from the state at t = 0.1 s of the run made by test bed"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "report" / "figures" / "panel_0.png"));
  // The committed long runs (data/results/ensembles, today's poured beds and
  // measures: no caveat note), after the figures: every pour of every case.
  const auto long_runs = md.find("## Long runs committed with drumseg");
  ASSERT_NE(long_runs, std::string::npos);
  EXPECT_LT(md.find("## Figures"), long_runs);
  EXPECT_NE(md.find("| A_s1 | 1204 | 0.516 |", long_runs), std::string::npos) << md.substr(long_runs, 2000);
  EXPECT_NE(md.find("| D_s5 |", long_runs), std::string::npos);
  EXPECT_EQ(md.find("old mixed in-situ estimator"), std::string::npos) << "no result made with the old measures";
  // The child's progress counts this run's steps: it ends at 100 %, however late the state's clock.
  const std::string log = slurp(dir / "out" / "runs" / "phi048_mu028.log");
  const auto pct = log.rfind("%  t = ");
  ASSERT_NE(pct, std::string::npos) << log;
  EXPECT_EQ(log.substr(log.rfind(' ', pct) + 1, pct - log.rfind(' ', pct) - 1), "100.0") << log;
  EXPECT_NE(log.find("t = 0.200 / 0.200 s"), std::string::npos) << log;

  const auto again = run_drumseg(dir, args);
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_NE(again.err.find("case A: already complete, skipped"), std::string::npos) << again.err;
}

TEST(ReproduceCli, BadInputIsOneLineWithExit2) {
  TempDir dir;
  for (const std::string args : {"--cases AX", "--cases ''", "--full --from-scratch", "--jobs 0",
                                 "--states /nonexistent/states"}) {
    const auto r = run_drumseg(dir, "reproduce --out " + (dir / "o").string() + " " + args);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
  }
}

}  // namespace
}  // namespace drumseg
