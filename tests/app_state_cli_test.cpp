// `drumseg state` and `simulate --from-state`: a run continued from its
// saved state reaches bitwise the positions of the same run extended by
// --resume (the state keeps positions, velocities, spins, forces and every
// tangential spring); a state that does not fit the config's grains or drum
// is refused in one line naming the key; the state's config is the base and
// given keys override it; config_from_state and state_mismatch on their own.
#include <gtest/gtest.h>

#include <H5Cpp.h>

#include <algorithm>
#include <vector>

#include "cli_runner.h"
#include "sim/state.h"
#include "sim/trajectory_layout.h"
#include "sim/trajectory_reader.h"

namespace drumseg {
namespace {

using testing::Result;
using testing::TempDir;
using testing::run_drumseg;

const std::string kSmall = "--light.count 60 --heavy.count 60 --output.frame_interval 0.01 --quiet";

std::vector<float> last_positions(const std::string& path, double* time = nullptr) {
  H5::H5File f(path, H5F_ACC_RDONLY);
  H5::Group pos = f.openGroup(sim::layout::kPosition);
  H5::DataSet ds = pos.openDataSet("value");
  hsize_t dims[3];
  ds.getSpace().getSimpleExtentDims(dims);
  std::vector<float> all(dims[0] * dims[1] * dims[2]);
  ds.read(all.data(), H5::PredType::NATIVE_FLOAT);
  if (time) {
    H5::DataSet t = pos.openDataSet("time");
    std::vector<double> times(dims[0]);
    t.read(times.data(), H5::PredType::NATIVE_DOUBLE);
    *time = times.back();
  }
  return std::vector<float>(all.end() - static_cast<long>(dims[1] * dims[2]), all.end());
}

TEST(StateCli, ContinuedRunEqualsTheExtendedRunBitwise) {
  TempDir dir;
  const auto a = (dir / "a.h5").string(), b = (dir / "b.h5").string(), s = (dir / "s.h5").string(),
             c = (dir / "c.h5").string();
  ASSERT_EQ(run_drumseg(dir, "simulate " + kSmall + " --contact.friction 0.41 --duration 0.2 --out " + a).code, 0);
  std::filesystem::copy_file(a, b);
  const Result st = run_drumseg(dir, "state " + a + " --out " + s + " --made-by 'the test'");
  ASSERT_EQ(st.code, 0) << st.err;
  ASSERT_EQ(run_drumseg(dir, "simulate --quiet --resume --duration 0.3 --out " + b).code, 0);
  const Result r = run_drumseg(dir, "simulate --quiet --from-state " + s + " --duration 0.1 --out " + c);
  ASSERT_EQ(r.code, 0) << r.err;
  double tb = 0, tc = 0;
  const auto xb = last_positions(b, &tb), xc = last_positions(c, &tc);
  EXPECT_NEAR(tc, 0.3, 1e-9);
  EXPECT_EQ(tb, tc);
  ASSERT_EQ(xb.size(), xc.size());
  EXPECT_TRUE(std::equal(xb.begin(), xb.end(), xc.begin())) << "continued run differs from the extended run";
  const auto p = sim::read_parameters(c);
  EXPECT_EQ(p.at("state.made_by"), "the test");
  EXPECT_NEAR(std::stod(p.at("state.time")), 0.2, 1e-9);
  EXPECT_NEAR(std::stod(p.at("run.duration")), 0.3, 1e-9) << "stored: the end time";
  EXPECT_NEAR(std::stod(p.at("contact.friction")), 0.41, 1e-12) << "the state's config is the base (not the default 0.28)";
  // The state file is small: no frames, chunks of about its datasets' size
  // (a 1024-row chunk for one row of the open wall-drive block alone took
  // 1.3 MB), the grain arrays deflated. 120 grains: 0.32 MB, mostly the
  // empty wall-force maps (2 470 grains: 0.8 MB).
  EXPECT_LT(std::filesystem::file_size(s), std::filesystem::file_size(a));
  EXPECT_LT(std::filesystem::file_size(s), 500000u);
  // A killed continued run resumes like any run (its stored duration is absolute).
  EXPECT_EQ(run_drumseg(dir, "simulate --quiet --resume --out " + c).code, 0);
}

TEST(StateCli, GivenKeysOverrideTheStateAndMismatchesAreOneLine) {
  TempDir dir;
  const auto a = (dir / "a.h5").string(), s = (dir / "s.h5").string();
  ASSERT_EQ(run_drumseg(dir, "simulate " + kSmall + " --duration 0.05 --out " + a).code, 0);
  ASSERT_EQ(run_drumseg(dir, "state " + a + " --out " + s).code, 0);
  const Result again = run_drumseg(dir, "state " + a + " --out " + s);
  EXPECT_EQ(again.code, 2);
  EXPECT_NE(again.err.find("--force"), std::string::npos) << again.err;

  const auto g = (dir / "gamma.h5").string();
  ASSERT_EQ(run_drumseg(dir, "simulate --quiet --from-state " + s + " --vibration.gamma 3 --duration 0.02 --out " + g).code, 0);
  EXPECT_EQ(sim::read_parameters(g).at("vibration.gamma"), "3");
  EXPECT_EQ(sim::read_parameters(g).at("light.count"), "60");

  const Result bad = run_drumseg(dir, "simulate --quiet --from-state " + s + " --light.count 61 --duration 0.02 --out " +
                                          (dir / "bad.h5").string());
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("light.count = 61 in the config, 60 in the state"), std::string::npos) << bad.err;
  EXPECT_EQ(std::count(bad.err.begin(), bad.err.end(), '\n'), 1) << bad.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.h5"));
  const Result radius = run_drumseg(dir, "simulate --quiet --from-state " + s + " --drum.radius 0.06 --duration 0.02 --out " +
                                             (dir / "r.h5").string());
  EXPECT_EQ(radius.code, 2);
  EXPECT_NE(radius.err.find("drum.radius"), std::string::npos) << radius.err;
  const Result no_duration = run_drumseg(dir, "simulate --quiet --from-state " + s + " --out " + (dir / "n.h5").string());
  EXPECT_EQ(no_duration.code, 2);
  EXPECT_NE(no_duration.err.find("--duration"), std::string::npos) << no_duration.err;
  const Result both = run_drumseg(dir, "simulate --quiet --from-state " + s + " --resume --out " + a);
  EXPECT_EQ(both.code, 2);
}

TEST(State, MismatchNamesTheFirstDifferingKey) {
  sim::SimConfig a, b;
  EXPECT_EQ(sim::state_mismatch(a, b), "");
  b.friction = 0.1;
  b.gamma = 3.0;
  EXPECT_EQ(sim::state_mismatch(a, b), "") << "physics may change";
  b.heavy.diameter = 0.0041;
  EXPECT_NE(sim::state_mismatch(a, b).find("heavy.diameter"), std::string::npos);
  b = a;
  b.drum_thickness = 0.021;
  EXPECT_NE(sim::state_mismatch(a, b).find("drum.thickness"), std::string::npos);
}

TEST(State, ConfigFromStateTakesOnlyTheGivenKeys) {
  sim::SimConfig state, given;
  state.light.count = 123;
  state.friction = 0.28;
  given.friction = 0.1;
  given.gamma = 3.0;
  const sim::SimConfig c = sim::config_from_state(state, given, {"contact.friction", "out", "threads"});
  EXPECT_EQ(c.light.count, 123);
  EXPECT_DOUBLE_EQ(c.friction, 0.1);
  EXPECT_DOUBLE_EQ(c.gamma, state.gamma) << "not given: the state's";
}

}  // namespace
}  // namespace drumseg
