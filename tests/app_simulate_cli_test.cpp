// End-to-end tests of `drumseg simulate`: a short run writes a readable H5MD
// file and XDMF sidecar; bad input fails with one line and exit 2; outputs
// are never overwritten without --force; a run killed with SIGKILL leaves a
// readable file and --resume finishes it bitwise equal to an uninterrupted run.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <H5Cpp.h>

#include <algorithm>
#include <chrono>
#include <thread>
#include <vector>

#include "cli_runner.h"
#include "sim/trajectory_layout.h"
#include "sim/trajectory_writer.h"

namespace drumseg {
namespace {

using testing::Result;
using testing::TempDir;
using testing::run_drumseg;
namespace fs = std::filesystem;

// Small, fast case: 60 + 60 grains.
const std::string kSmall =
    "--light.count 60 --heavy.count 60 --output.frame_interval 0.01 --output.wall_sample_interval 0.0025 --quiet";

std::vector<float> last_positions(const std::string& path, long* frames = nullptr) {
  H5::H5File f(path, H5F_ACC_RDONLY);
  H5::DataSet ds = f.openDataSet(std::string(sim::layout::kPosition) + "/value");
  hsize_t dims[3];
  ds.getSpace().getSimpleExtentDims(dims);
  if (frames) *frames = static_cast<long>(dims[0]);
  std::vector<float> all(dims[0] * dims[1] * dims[2]);
  ds.read(all.data(), H5::PredType::NATIVE_FLOAT);
  return std::vector<float>(all.end() - static_cast<long>(dims[1] * dims[2]), all.end());
}

int root_int_attr(const std::string& path, const char* name) {
  H5::H5File f(path, H5F_ACC_RDONLY);
  int v = -1;
  f.openGroup("/").openAttribute(name).read(H5::PredType::NATIVE_INT, &v);
  return v;
}

TEST(SimulateCli, ShortRunWritesH5mdAndXdmf) {
  TempDir dir;
  const auto out = (dir / "run.h5").string();
  const Result r = run_drumseg(dir, "simulate " + kSmall + " --duration 0.1 --out " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  long frames = 0;
  const auto x = last_positions(out, &frames);
  EXPECT_EQ(frames, 11);  // t = 0, 0.01, ..., 0.1
  EXPECT_EQ(x.size(), 120u * 3);
  EXPECT_EQ(root_int_attr(out, sim::layout::kCompleteAttr), 1);
  H5::H5File f(out, H5F_ACC_RDONLY);
  hsize_t rows = 0;
  f.openDataSet(std::string(sim::layout::kWallContacts) + "/theta").getSpace().getSimpleExtentDims(&rows);
  EXPECT_GT(rows, 40u) << "40 samples, grains touch the cylinder in each";
  EXPECT_TRUE(f.nameExists("/h5md"));
  EXPECT_TRUE(f.nameExists(sim::layout::kSpecies));
  const std::string xdmf = testing::slurp(dir / "run.xdmf");
  EXPECT_NE(xdmf.find("CollectionType=\"Temporal\""), std::string::npos);
  EXPECT_NE(xdmf.find("run.h5:/particles/grains/position/value"), std::string::npos);
}

// Time to result of an extended run counts both segments: the file's wall
// seconds grow with the extension (a quarter of the first segment's length,
// so a total that kept only the last segment would shrink) and its
// particle-steps are those of the whole run.
TEST(SimulateCli, ExtendedRunKeepsTheWallTimeOfEverySegment) {
  TempDir dir;
  const auto out = (dir / "run.h5").string();
  ASSERT_EQ(run_drumseg(dir, "simulate " + kSmall + " --duration 0.4 --out " + out).code, 0);
  const auto first = sim::read_parameters(out);
  const double wall1 = std::stod(first.at("run.wall_seconds"));
  const Result r = run_drumseg(dir, "simulate --quiet --resume --duration 0.5 --out " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto both = sim::read_parameters(out);
  EXPECT_GT(std::stod(both.at("run.wall_seconds")), wall1);
  const double steps = std::stod(both.at("run.loop_particle_steps"));
  EXPECT_NEAR(steps, 120.0 * 0.5 / 1e-5, 1.0);
  EXPECT_NEAR(std::stod(both.at("run.particle_steps_per_second")), steps / std::stod(both.at("run.wall_seconds")),
              1e-6 * steps);
}

// --resume extends a run and never cuts it: a duration below the time the
// file has reached is refused (one line naming the key and the allowed
// range, exit 2, the file still complete and unchanged); resuming a run
// already at its duration says so and leaves its frames as they were.
TEST(SimulateCli, ResumeNeverShortensARunAndSaysWhenNothingIsLeft) {
  TempDir dir;
  const auto out = (dir / "run.h5").string();
  ASSERT_EQ(run_drumseg(dir, "simulate " + kSmall + " --duration 0.2 --out " + out).code, 0);
  long frames = 0;
  const auto x = last_positions(out, &frames);
  ASSERT_EQ(frames, 21);

  Result r = run_drumseg(dir, "simulate --resume --duration 0.1 --out " + out);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("run.duration"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(">= 0.2"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  long after = 0;
  EXPECT_EQ(last_positions(out, &after), x);
  EXPECT_EQ(after, 21);
  EXPECT_EQ(root_int_attr(out, sim::layout::kCompleteAttr), 1);
  EXPECT_EQ(sim::read_parameters(out).at("run.duration"), "0.2");

  r = run_drumseg(dir, "simulate --resume --out " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("is complete at t = 0.2 s; nothing to run"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("particle-steps/s"), std::string::npos) << "no rate for a run that made no step: " << r.err;
  EXPECT_EQ(last_positions(out, &after), x);
  EXPECT_EQ(after, 21);
  EXPECT_EQ(root_int_attr(out, sim::layout::kCompleteAttr), 1);
}

TEST(SimulateCli, NeverOverwritesWithoutForce) {
  TempDir dir;
  const auto out = (dir / "run.h5").string();
  std::ofstream(out) << "precious";
  Result r = run_drumseg(dir, "simulate " + kSmall + " --duration 0.01 --out " + out);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--force"), std::string::npos) << r.err;
  EXPECT_EQ(testing::slurp(out), "precious");
  r = run_drumseg(dir, "simulate " + kSmall + " --duration 0.01 --force --out " + out);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(testing::slurp(out), "precious");
}

TEST(SimulateCli, BadInputIsOneLineNamingTheKey) {
  TempDir dir;
  const auto out = (dir / "x.h5").string();
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--contact.restitution 1.5", "contact.restitution"},
      {"--contact.restitution 0", "contact.restitution"},
      {"--contact.friction -0.1", "contact.friction"},
      {"--run.dt 1e-3", "run.dt"},
      {"--light.count 5000 --heavy.count 5000", "cannot fit"},
      {"--light.count -3", "light.count"},
      {"--contact.tangential coulomb", "contact.tangential"},
      {"--no.such.key 1", "no.such.key"},
      {"--threads 0", "--threads"},
      // Text that is not a value of the key's type names the key and range.
      {"--run.seed -1", "run.seed = '-1' is not an integer; allowed: [0, 1.8e+19]"},
      {"--light.count abc", "light.count = 'abc' is not an integer; allowed: [0, 1e+08]"},
      {"--light.count 2.5", "light.count = '2.5' is not an integer"},
      {"--light.count 99999999999", "light.count = '99999999999' is not an integer; allowed: [0, 1e+08]"},
      {"--run.dt abc", "run.dt = 'abc' is not a finite number; allowed: (0, 1]"},
      {"--run.dt inf", "run.dt = 'inf' is not a finite number"},
      {"--config " + dir.path().string(), "--config: '" + dir.path().string() + "' is a directory"},
  };
  for (const auto& [args, key] : cases) {
    const Result r = run_drumseg(dir, "simulate --quiet --out " + out + " " + args);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_NE(r.err.find(key), std::string::npos) << args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
  std::ofstream(dir / "case.ini") << "[contact]\nrestitution = 0.9\nbogus = 1\n";
  const Result r = run_drumseg(dir, "simulate --quiet --out " + out + " --config " + (dir / "case.ini").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("contact.bogus"), std::string::npos) << r.err;
}

TEST(SimulateCliSlow, KilledRunIsReadableAndResumesToTheSameResult) {
  TempDir dir;
  const std::string args = "simulate " + kSmall + " --duration 3 --output.checkpoint_interval 0.05 --out ";
  const auto ref = (dir / "ref.h5").string(), cut = (dir / "cut.h5").string();
  ASSERT_EQ(run_drumseg(dir, args + ref).code, 0);

  // Start the same run and SIGKILL it part way.
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", (std::string("exec '") + DRUMSEG_EXE + "' " + args + cut).c_str(), nullptr);
    _exit(127);
  }
  // HDF5 locks the file while it is written, so wait for it to appear and
  // then for about a third of the run.
  for (int k = 0; k < 400 && !fs::exists(cut); ++k) std::this_thread::sleep_for(std::chrono::milliseconds(25));
  std::this_thread::sleep_for(std::chrono::milliseconds(800));
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run finished before it could be killed";

  long frames_after_kill = 0;
  EXPECT_NO_THROW(last_positions(cut, &frames_after_kill));
  EXPECT_GE(frames_after_kill, 10);
  EXPECT_LT(frames_after_kill, 301);
  EXPECT_EQ(root_int_attr(cut, sim::layout::kCompleteAttr), 0);
  EXPECT_GT(std::stod(sim::read_parameters(cut).at("run.loop_wall_seconds")), 0.0)
      << "the loop's wall time is kept at every checkpoint";

  const Result resumed = run_drumseg(dir, "simulate --quiet --resume --out " + cut);
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  long frames_ref = 0, frames_cut = 0;
  EXPECT_EQ(last_positions(cut, &frames_cut), last_positions(ref, &frames_ref));
  EXPECT_EQ(frames_cut, frames_ref);
  EXPECT_EQ(frames_ref, 301);
  // The in-situ averages are continued, not restarted.
  auto flow_mean = [](const std::string& path) {
    H5::H5File f(path, H5F_ACC_RDONLY);
    std::vector<double> m(25);
    f.openDataSet(std::string(sim::layout::kFlowRate) + "/mean").read(m.data(), H5::PredType::NATIVE_DOUBLE);
    return m;
  };
  EXPECT_EQ(flow_mean(cut), flow_mean(ref));
}

// A stop request during the fill (a pour of 2 x 1200 grains takes tens of
// seconds) ends the run within a pour batch: exit 130, no file.
TEST(SimulateCliSlow, StopDuringTheFillExitsAt130AndWritesNothing) {
  TempDir dir;
  const auto out = (dir / "fill.h5").string();
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string cmd = std::string("exec '") + DRUMSEG_EXE +
                            "' simulate --light.count 1200 --heavy.count 1200 --duration 1 --out " + out +
                            " 2> " + (dir / "err.txt").string();
    execl("/bin/sh", "sh", "-c", cmd.c_str(), nullptr);
    _exit(127);
  }
  for (int k = 0; k < 400 && testing::slurp(dir / "err.txt").find("pouring") == std::string::npos; ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  const auto t_stop = std::chrono::steady_clock::now();
  kill(pid, SIGTERM);
  int status = 0;
  waitpid(pid, &status, 0);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_stop).count();
  ASSERT_TRUE(WIFEXITED(status)) << "killed by a signal instead of exiting";
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_LT(seconds, 20.0) << "the stop waited for the whole fill";
  EXPECT_FALSE(fs::exists(out));
  EXPECT_NE(testing::slurp(dir / "err.txt").find("interrupted while filling"), std::string::npos);
}

}  // namespace
}  // namespace drumseg
