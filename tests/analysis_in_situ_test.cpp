// The in-situ flow rates of a drumseg file, read back with and without a
// start time: a file whose 10 blocks of 1 s (from t = 2 s) have the known
// totals 0, 1, ..., 9 gives back the stored mean over all blocks, and from
// t = 5 s the mean, the block count, the span and the standard error of
// blocks 3..9 alone.
#include "analysis/in_situ.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "sim/trajectory_writer.h"

namespace drumseg::analysis {
namespace {

std::string write_file(const std::string& name) {
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  sim::SimConfig c;
  c.light.count = 1;
  c.heavy.count = 0;
  c.block_time = 1.0;
  sim::Simulation s(c);
  s.add_grains(sim::kLight, {sim::Vec3(0.0, 0.01, 0.01)});
  sim::Averages av(c);
  sim::FlowRateAccumulator::State st = av.flow.save();
  const size_t bins = st.sum.size();
  st.samples = 1000;  // 100 per block
  st.block_samples = 0;
  st.first_time = 2.0;
  st.last_time = st.block_start = 12.0;
  st.blocks.assign(10, std::vector<double>(bins, 0.0));
  for (size_t k = 0; k < 10; ++k) {
    st.blocks[k][0] = static_cast<double>(k);  // total of block k = k
    st.blocks[k][bins - 1] = -1.0;             // a constant downward bin
    st.blocks[k][1] = 0.5;
  }
  st.sum.assign(bins, 0.0);
  st.sum[0] = 100.0 * 45.0;  // mean 4.5 over all blocks
  st.sum[bins - 1] = -1000.0;
  st.sum[1] = 500.0;
  st.block_sum.assign(bins, 0.0);
  av.flow.restore(st);
  sim::TrajectoryWriter w(path, s, true, {});
  w.write_checkpoint(s, av);
  return path;
}

double sd_over_sqrt_n(double lo, double hi) {  // of the integers lo..hi
  const double n = hi - lo + 1, mean = 0.5 * (lo + hi);
  double ss = 0;
  for (double k = lo; k <= hi; ++k) ss += (k - mean) * (k - mean);
  return std::sqrt(ss / (n - 1)) / std::sqrt(n);
}

TEST(InSituFlowRate, AllBlocksWithoutAStartTime) {
  const auto r = read_in_situ_flow_rate(write_file("drumseg_in_situ_all.h5"));
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->blocks, 10);
  EXPECT_NEAR(r->estimate.mean[0], 4.5, 1e-12);
  EXPECT_NEAR(r->estimate.q_bar, 4.5 + 0.5 - 1.0, 1e-12);
  EXPECT_NEAR(r->first_time, 2.0, 1e-12);
  EXPECT_NEAR(r->estimate.std_error, sd_over_sqrt_n(0, 9), 1e-9);
}

TEST(InSituFlowRate, OnlyTheBlocksAfterTheStartTime) {
  const std::string path = write_file("drumseg_in_situ_from.h5");
  const auto r = read_in_situ_flow_rate(path, 5.0);
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->blocks, 7);  // blocks starting at 5, 6, ..., 11 s
  EXPECT_NEAR(r->estimate.mean[0], 6.0, 1e-12);
  EXPECT_NEAR(r->estimate.q_bar, 6.0 + 0.5 - 1.0, 1e-12);
  EXPECT_NEAR(r->estimate.q_plus, 6.5, 1e-12);
  EXPECT_NEAR(r->estimate.q_minus, -1.0, 1e-12);
  EXPECT_NEAR(r->first_time, 5.0, 1e-12);
  EXPECT_NEAR(r->last_time, 12.0, 1e-12);
  EXPECT_EQ(r->estimate.samples, 700);
  EXPECT_NEAR(r->estimate.std_error, sd_over_sqrt_n(3, 9), 1e-9);
  // A start inside block 2 (4..5 s) keeps the blocks from 5 s on as well.
  EXPECT_EQ(read_in_situ_flow_rate(path, 4.5)->blocks, 7);
  // No whole block after the start: nothing.
  EXPECT_FALSE(read_in_situ_flow_rate(path, 11.5).has_value());
}

}  // namespace
}  // namespace drumseg::analysis
