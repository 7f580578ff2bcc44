// The in-situ flow rates of a drumseg file, read back with and without a
// start time: a file whose 10 eulerian-lab blocks of 1 s (from t = 2 s)
// have the known totals 0, 1, ..., 9 gives back the stored mean over all
// blocks, and from t = 5 s the mean, the block count, the span and the
// standard error of blocks 3..9 alone (a ramp: its error never levels off,
// so the window is too short); the eulerian-drum accumulator is read from its
// own group. A file of 4096 blocks of 0.1 s whose totals are an AR(1) series
// gets the closed-form error of its mean (blocking scan), where the blocks
// taken as independent would give a far smaller one. A file of format 1 (one
// mixed-frame flow rate) is read without in-situ flow rates, and its
// checkpoint is refused by --resume. The wall-drive blocks go to the file and
// into its checkpoint, and come back from both unchanged.
#include "analysis/in_situ.h"

#include <unistd.h>

#include <H5Cpp.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "sim/trajectory_layout.h"
#include "sim/trajectory_writer.h"
#include "scratch_file.h"

namespace drumseg::analysis {
namespace {

// A file whose stored blocks (of block_time seconds, from t = 2 s, 100
// samples each) have totals totals[k] in bin 0, plus 0.5 in bin 1 and -1 in
// the last bin.
std::string write_file(const std::string& name, const std::vector<double>& totals, double block_time) {
  const std::string path = testing_scratch::scratch_file(name);
  sim::SimConfig c;
  c.light.count = 1;
  c.heavy.count = 0;
  c.block_time = block_time;
  sim::Simulation s(c);
  s.add_grains(sim::kLight, {sim::Vec3(0.0, 0.01, 0.01)});
  sim::Averages av(c);
  sim::FlowRateAccumulator::State st = av.flow_lab.save();
  const size_t bins = st.sum.size(), n = totals.size();
  st.samples = 100 * static_cast<long>(n);
  st.block_samples = 0;
  st.first_time = 2.0;
  st.last_time = st.block_start = 2.0 + block_time * static_cast<double>(n);
  st.blocks.assign(n, std::vector<double>(bins, 0.0));
  st.sum.assign(bins, 0.0);
  for (size_t k = 0; k < n; ++k) {
    st.blocks[k][0] = totals[k];
    st.blocks[k][bins - 1] = -1.0;  // a constant downward bin
    st.blocks[k][1] = 0.5;
    st.sum[0] += 100.0 * totals[k];
  }
  st.sum[bins - 1] = -100.0 * static_cast<double>(n);
  st.sum[1] = 50.0 * static_cast<double>(n);
  st.block_sum.assign(bins, 0.0);
  av.flow_lab.restore(st);
  // Eulerian-drum: two blocks of total 7 each (box 5).
  sim::FlowRateAccumulator::State d = st;
  d.blocks.assign(2, std::vector<double>(bins, 0.0));
  d.blocks[0][5] = d.blocks[1][5] = 7.0;
  d.samples = 200;
  d.sum.assign(bins, 0.0);
  d.sum[5] = 1400.0;
  av.flow_drum.restore(d);
  sim::TrajectoryWriter w(path, s, true, {});
  w.write_checkpoint(s, av);
  return path;
}

std::string write_file(const std::string& name) {  // totals 0, 1, ..., 9 in blocks of 1 s
  std::vector<double> totals;
  for (int k = 0; k < 10; ++k) totals.push_back(k);
  return write_file(name, totals, 1.0);
}

double sd_over_sqrt_n(double lo, double hi) {  // of the integers lo..hi
  const double n = hi - lo + 1, mean = 0.5 * (lo + hi);
  double ss = 0;
  for (double k = lo; k <= hi; ++k) ss += (k - mean) * (k - mean);
  return std::sqrt(ss / (n - 1)) / std::sqrt(n);
}

TEST(InSituFlowRate, AllBlocksWithoutAStartTime) {
  const auto r = read_in_situ_flow_rate(write_file("drumseg_in_situ_all.h5"), FlowEstimator::eulerian_lab);
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->blocks, 10);
  EXPECT_NEAR(r->estimate.mean[0], 4.5, 1e-12);
  EXPECT_NEAR(r->estimate.q_bar.value, 4.5 + 0.5 - 1.0, 1e-12);
  EXPECT_NEAR(r->first_time, 2.0, 1e-12);
  // The ramp's error rises at every level: too short, the error from the
  // only level with 10 blocks.
  EXPECT_NEAR(r->estimate.q_bar.std_error, sd_over_sqrt_n(0, 9), 1e-9);
  EXPECT_TRUE(r->estimate.q_bar.window_too_short);
  EXPECT_EQ(r->estimate.block_length, 1);
  EXPECT_NEAR(r->estimate.q_bar.block_time, 1.0, 1e-12);
}

TEST(InSituFlowRate, BlockingScanOfShortBlocksGivesTheAr1Error) {
  // Totals x_{k+1} = a x_k + sigma eps_k: se(mean) = sigma / (sqrt(n) (1 - a))
  // for large n (exact: sqrt(var_x/n ((1+a)/(1-a) - 2a(1-a^n)/(n(1-a)^2)))).
  const double a = 0.9, sigma = 2.0;
  const long n = 4096;
  std::mt19937_64 rng(11);
  std::normal_distribution<double> eps(0.0, 1.0);
  std::vector<double> totals(static_cast<size_t>(n));
  double v = sigma / std::sqrt(1 - a * a) * eps(rng);
  for (auto& t : totals) {
    t = v;
    v = a * v + sigma * eps(rng);
  }
  const double nn = static_cast<double>(n), var_x = sigma * sigma / (1 - a * a);
  const double exact =
      std::sqrt(var_x / nn * ((1 + a) / (1 - a) - 2 * a * (1 - std::pow(a, nn)) / (nn * (1 - a) * (1 - a))));
  const auto r = read_in_situ_flow_rate(write_file("drumseg_in_situ_ar1.h5", totals, 0.1), FlowEstimator::eulerian_lab);
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->blocks, n);
  EXPECT_NEAR(r->estimate.q_bar.std_error / exact, 1.0, 0.2);
  EXPECT_FALSE(r->estimate.q_bar.window_too_short);
  EXPECT_GT(r->estimate.block_length, 10) << "longer than the correlation time 1/(1-a) = 10 blocks";
  EXPECT_NEAR(r->estimate.q_bar.block_time, 0.1 * static_cast<double>(r->estimate.block_length), 1e-9);
  // The stored blocks taken as independent: sqrt((1+a)/(1-a)) = 4.4 times too small.
  EXPECT_LT(block_standard_error(totals, static_cast<int>(n)), exact / 3);
}

TEST(InSituFlowRate, OnlyTheBlocksAfterTheStartTime) {
  const std::string path = write_file("drumseg_in_situ_from.h5");
  const auto r = read_in_situ_flow_rate(path, FlowEstimator::eulerian_lab, 5.0);
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->blocks, 7);  // blocks starting at 5, 6, ..., 11 s
  EXPECT_NEAR(r->estimate.mean[0], 6.0, 1e-12);
  EXPECT_NEAR(r->estimate.q_bar.value, 6.0 + 0.5 - 1.0, 1e-12);
  EXPECT_NEAR(r->estimate.q_plus, 6.5, 1e-12);
  EXPECT_NEAR(r->estimate.q_minus, -1.0, 1e-12);
  EXPECT_NEAR(r->first_time, 5.0, 1e-12);
  EXPECT_NEAR(r->last_time, 12.0, 1e-12);
  EXPECT_EQ(r->estimate.samples, 700);
  EXPECT_NEAR(r->estimate.q_bar.std_error, sd_over_sqrt_n(3, 9), 1e-9);
  // A start inside block 2 (4..5 s) keeps the blocks from 5 s on as well.
  EXPECT_EQ(read_in_situ_flow_rate(path, FlowEstimator::eulerian_lab, 4.5)->blocks, 7);
  // No whole block after the start: nothing.
  EXPECT_FALSE(read_in_situ_flow_rate(path, FlowEstimator::eulerian_lab, 11.5).has_value());
}

TEST(InSituFlowRate, EachEulerianEstimatorHasItsOwnGroup) {
  const std::string path = write_file("drumseg_in_situ_drum.h5");
  const auto d = read_in_situ_flow_rate(path, FlowEstimator::eulerian_drum);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->blocks, 2);
  EXPECT_NEAR(d->estimate.mean[5], 7.0, 1e-12);
  EXPECT_NEAR(d->estimate.q_bar.value, 7.0, 1e-12);
  EXPECT_EQ(d->estimate.q_bar.std_error, 0.0);
  EXPECT_FALSE(io::has_legacy_in_situ_flow_rate(path));
  EXPECT_THROW(read_in_situ_flow_rate(path, FlowEstimator::transport), std::invalid_argument);
  H5::H5File f(path, H5F_ACC_RDONLY);
  H5::Attribute a = f.openGroup(sim::layout::kFlowRateDrum).openAttribute("estimator");
  std::string name;
  a.read(a.getStrType(), name);
  EXPECT_EQ(name, "eulerian-drum");
}

// A format-1 file: its only in-situ flow rate is /observables/flow_rate
// (drum boxes, lab v_z) and its checkpoint holds the one mixed accumulator.
std::string make_format1(const std::string& name) {
  const std::string path = write_file(name);
  H5::H5File f(path, H5F_ACC_RDWR);
  f.unlink(sim::layout::kFlowRateDrum);
  f.move(sim::layout::kFlowRateLab, sim::layout::kLegacyFlowRate);
  H5::Group slot = f.openGroup(std::string(sim::layout::kCheckpoint) + "/slot0");
  for (const char* what : {"sum", "block_sum", "blocks"}) {
    slot.move(std::string("flow_eulerian_lab_") + what, std::string("flow_") + what);
    slot.unlink(std::string("flow_eulerian_drum_") + what);
  }
  slot.unlink("flow_eulerian_lab_scalars");
  slot.unlink("flow_eulerian_drum_scalars");
  return path;
}

TEST(InSituFlowRate, Format1MixedFlowRateIsIgnored) {
  const std::string path = make_format1("drumseg_in_situ_format1.h5");
  EXPECT_TRUE(io::has_legacy_in_situ_flow_rate(path));
  EXPECT_FALSE(read_in_situ_flow_rate(path, FlowEstimator::eulerian_lab).has_value());
  EXPECT_FALSE(read_in_situ_flow_rate(path, FlowEstimator::eulerian_drum).has_value());
}

TEST(InSituFlowRate, Format1CheckpointIsRefusedByResume) {
  const std::string path = make_format1("drumseg_in_situ_format1_resume.h5");
  sim::SimConfig c;
  c.light.count = 1;
  c.heavy.count = 0;
  sim::Simulation s(c);
  sim::Averages av(c);
  try {
    sim::TrajectoryWriter::resume(path, s, av);
    FAIL() << "resumed a format-1 checkpoint";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("older drumseg"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << "one line";
  }
}

// Three grains (two on the right half) sampled in 1/16 s steps: blocks of
// 0.1 s (two periods at 20 Hz) go to /observables/wall_drive as written, and
// a resume restores the completed and the open blocks exactly.
TEST(InSituWallDrive, WrittenAndResumedUnchanged) {
  const std::string path = testing_scratch::scratch_file("drumseg_in_situ_drive.h5");
  sim::SimConfig c;
  c.light.count = 3;
  c.heavy.count = 0;
  c.block_time = 0.1;
  c.map_phase_bins = 4;
  sim::Simulation s(c);
  s.add_grains(sim::kLight, {sim::Vec3(0.01, 0.01, 0.01), sim::Vec3(0.02, 0.01, 0.01), sim::Vec3(-0.01, 0.01, 0.01)});
  sim::Averages av(c);
  const std::vector<double> mass{1e-4, 2e-4, 1e-4};
  for (int k = 0; k < 7; ++k)
    av.drive.add(0.0625 * k, 1.7 * k, {{0, 0.1 * k, 1.0, 1e-4 * k}, {1, 1.0, 1.0, 3e-4}, {2, -1.0, 1.0, 1.0}}, mass);
  ASSERT_EQ(av.drive.blocks().size(), 2u);  // steps 0-2 and 3-5; step 6 open
  EXPECT_FALSE(av.drive.open_block().empty());
  {
    sim::TrajectoryWriter w(path, s, true, {});
    w.write_checkpoint(s, av);
  }
  const auto series = io::read_in_situ_wall_drive(path);
  ASSERT_TRUE(series.has_value());
  EXPECT_EQ(series->source, "in-situ");
  EXPECT_EQ(series->phase_bins, 4);
  EXPECT_DOUBLE_EQ(series->block_time, 0.1);
  EXPECT_DOUBLE_EQ(series->g, c.g);
  ASSERT_EQ(series->blocks.size(), 2u);
  for (size_t b = 0; b < 2; ++b) {
    const auto& x = series->blocks[b];
    const auto& y = av.drive.blocks()[b];
    EXPECT_EQ(x.t_start, y.t_start);
    EXPECT_EQ(x.t_end, y.t_end);
    EXPECT_EQ(x.steps, y.steps);
    EXPECT_EQ(x.contacts, y.contacts);
    EXPECT_EQ(x.friction, y.friction);
    EXPECT_EQ(x.gravity, y.gravity);
  }
  EXPECT_EQ(series->blocks[1].contacts[0] + series->blocks[1].contacts[1] + series->blocks[1].contacts[2] +
                series->blocks[1].contacts[3],
            6.0);  // two right-half grains in three steps

  sim::Simulation s2(c);
  sim::Averages back(c);
  sim::TrajectoryWriter::resume(path, s2, back);
  ASSERT_EQ(back.drive.blocks().size(), 2u);
  EXPECT_EQ(back.drive.blocks()[1].friction, av.drive.blocks()[1].friction);
  EXPECT_EQ(back.drive.open_block().t_start, av.drive.open_block().t_start);
  EXPECT_EQ(back.drive.open_block().friction, av.drive.open_block().friction);
  EXPECT_EQ(back.drive.open_block().steps, av.drive.open_block().steps);
}

}  // namespace
}  // namespace drumseg::analysis
