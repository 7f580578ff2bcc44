// The blocking error of the mean against closed forms: an AR(1) series
// x_{t+1} = a x_t + σ ε_t (ε standard normal, x_0 from the stationary law
// N(0, σ²/(1-a²))) has
//   Var(x̄) = σ_x²/n [1 + 2 Σ_{k=1}^{n-1} (1 - k/n) a^k]
//          = σ_x²/n [(1+a)/(1-a) - 2a(1-a^n)/(n(1-a)²)]  ->  σ²/(n(1-a)²)
// for large n, while treating each sample as independent (fixed blocks of
// one sample: what the in-situ error did with its 1 s blocks) gives
// σ_x/√n, too small by sqrt((1+a)/(1-a)). White noise: σ/√n. A window much
// shorter than the correlation time is flagged.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "analysis/blocking.h"
#include "analysis/flow_rate.h"

namespace {

using namespace drumseg::analysis;
using namespace drumseg::io;

std::vector<double> ar1(double a, double sigma, long n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> eps(0.0, 1.0);
  std::vector<double> x(static_cast<size_t>(n));
  double v = sigma / std::sqrt(1 - a * a) * eps(rng);
  for (auto& xi : x) {
    xi = v;
    v = a * v + sigma * eps(rng);
  }
  return x;
}

double ar1_exact_std_error(double a, double sigma, long n) {
  const double nn = static_cast<double>(n);
  const double var_x = sigma * sigma / (1 - a * a);
  return std::sqrt(var_x / nn * ((1 + a) / (1 - a) - 2 * a * (1 - std::pow(a, nn)) / (nn * (1 - a) * (1 - a))));
}

TEST(BlockingLevels, PairAveragesAndDropsAnOddLastValue) {
  // {1,3,5,7,9}: s² = 40/4 = 10, e_0 = sqrt(10/5); level 1 {2, 6} (9 dropped):
  // s² = 8, e_1 = sqrt(8/2) = 2; level 2 would hold one value.
  const auto lv = blocking_levels({1, 3, 5, 7, 9});
  ASSERT_EQ(lv.size(), 2u);
  EXPECT_EQ(lv[0].block_length, 1);
  EXPECT_EQ(lv[0].blocks, 5);
  EXPECT_DOUBLE_EQ(lv[0].std_error, std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(lv[0].uncertainty, std::sqrt(2.0) / std::sqrt(8.0));
  EXPECT_EQ(lv[1].block_length, 2);
  EXPECT_EQ(lv[1].blocks, 2);
  EXPECT_DOUBLE_EQ(lv[1].std_error, 2.0);
  EXPECT_TRUE(blocking_levels({4.0}).empty());
}

TEST(BlockingError, Ar1WithinTwentyPercentWhereOneSampleBlocksUnderestimate) {
  const double a = 0.95, sigma = 0.3;  // correlation time 1/(1-a) = 20 samples
  const long n = 1 << 16;
  const auto x = ar1(a, sigma, n, 7);
  const double exact = ar1_exact_std_error(a, sigma, n);
  EXPECT_NEAR(exact, sigma / (std::sqrt(static_cast<double>(n)) * (1 - a)), 0.01 * exact);  // large-n form
  const BlockingError e = blocking_error(x, {.min_blocks = 10, .base_block = 1, .spacing = 0.1});
  EXPECT_NEAR(e.std_error / exact, 1.0, 0.2);
  EXPECT_FALSE(e.window_too_short);
  EXPECT_EQ(e.samples, n);
  EXPECT_GE(e.blocks, 10);
  EXPECT_GT(e.block_length, 20) << "blocks longer than the correlation time";
  EXPECT_DOUBLE_EQ(e.block_time, 0.1 * static_cast<double>(e.block_length));
  // n_eff ~ n (1-a)/(1+a); the 20 % on se allows a factor 1/1.2² .. 1/0.8².
  const double n_eff = static_cast<double>(n) * (1 - a) / (1 + a);
  EXPECT_GT(e.effective_samples, n_eff / 1.44);
  EXPECT_LT(e.effective_samples, n_eff / 0.64);
  // One-sample blocks: sqrt((1+a)/(1-a)) = 6.2 times too small.
  const double naive = block_standard_error(x, static_cast<int>(n));
  EXPECT_LT(naive, exact / 4);
  EXPECT_GT(naive, exact / 9);
}

TEST(BlockingError, WhiteNoiseGivesSigmaOverRootN) {
  const double sigma = 2.0;
  const long n = 4096;
  const auto x = ar1(0.0, sigma, n, 3);
  const BlockingError e = blocking_error(x);
  const double exact = sigma / std::sqrt(static_cast<double>(n));
  EXPECT_NEAR(e.std_error / exact, 1.0, 0.1);
  EXPECT_FALSE(e.window_too_short);
  EXPECT_NEAR(e.effective_samples / static_cast<double>(n), 1.0, 0.25);
  EXPECT_TRUE(std::isnan(e.block_time)) << "no spacing given";
}

TEST(BlockingError, ConstantSeriesHasNoErrorAndAllSamplesIndependent) {
  const BlockingError e = blocking_error(std::vector<double>(64, 1.5));
  EXPECT_DOUBLE_EQ(e.mean, 1.5);
  EXPECT_DOUBLE_EQ(e.std_error, 0.0);
  EXPECT_DOUBLE_EQ(e.effective_samples, 64.0);
  EXPECT_FALSE(e.window_too_short);
}

TEST(BlockingError, WindowShorterThanTheCorrelationIsFlagged) {
  // One slow turn-over over the window (plus small noise): the error rises
  // at every level.
  const long n = 400;
  std::vector<double> x = ar1(0.0, 0.05, n, 5);
  for (long i = 0; i < n; ++i) x[static_cast<size_t>(i)] += std::sin(2 * std::numbers::pi * static_cast<double>(i) / n);
  EXPECT_TRUE(blocking_error(x).window_too_short);
  // AR(1) with 1.5 independent samples in the window (a = 0.99, n = 300):
  // the rule flags ~97 % of such windows; 20 seeds, at least 17 flagged.
  int flagged = 0;
  for (unsigned seed = 1; seed <= 20; ++seed) flagged += blocking_error(ar1(0.99, 1.0, 300, seed)).window_too_short;
  EXPECT_GE(flagged, 17);
  // Fewer samples than min_blocks, and fewer than 2.
  EXPECT_TRUE(blocking_error(ar1(0.0, 1.0, 8, 2)).window_too_short);
  const BlockingError one = blocking_error({3.0});
  EXPECT_TRUE(one.window_too_short);
  EXPECT_TRUE(std::isinf(one.std_error));
  EXPECT_DOUBLE_EQ(one.mean, 3.0);
}

TEST(BlockingError, BaseBlocksOfWholePeriodsRemoveAFastOscillation) {
  // AR(1) plus an oscillation of 4 samples' period, 30 times its noise: the
  // pair averages of the scan do not cancel it at level 1, the error falls
  // from level 0 and the rule stops there with the oscillation's spread. Means
  // over 4 samples cancel it exactly, leaving the AR(1) error of 4-sample
  // means of the series, close to the AR(1) closed form.
  const double a = 0.9, sigma = 0.1;
  const long n = 1 << 15;
  std::vector<double> x = ar1(a, sigma, n, 9);
  for (long i = 0; i < n; ++i) x[static_cast<size_t>(i)] += 30 * sigma * std::cos(std::numbers::pi / 2 * static_cast<double>(i) + 0.3);
  const double exact = ar1_exact_std_error(a, sigma, n);
  EXPECT_GT(blocking_error(x).std_error, 2 * exact) << "no base blocks: the oscillation";
  const BlockingError e = blocking_error(x, {.min_blocks = 10, .base_block = 4});
  EXPECT_NEAR(e.std_error / exact, 1.0, 0.2);
  EXPECT_FALSE(e.window_too_short);
  EXPECT_EQ(e.block_length % 4, 0);
  EXPECT_THROW(blocking_error(x, {.min_blocks = 10, .base_block = 0}), std::invalid_argument);
}

TEST(BlockingError, RejectsBadOptions) {
  EXPECT_THROW(blocking_error({1, 2, 3}, {.min_blocks = 1}), std::invalid_argument);
  EXPECT_THROW(blocking_error({1, 2, 3}, {.min_blocks = 10, .base_block = 1, .spacing = 0.0}), std::invalid_argument);
}

}  // namespace
