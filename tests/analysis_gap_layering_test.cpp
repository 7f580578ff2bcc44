// The layering contrast across the gap on profiles with known answers:
// centres on discrete planes (sqrt(n/k - 1) exactly, > 1.4 with a small
// jitter), uniform random centres (noise alone, E[contrast^2] = (n-1)/M),
// the margins and the bin count.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "analysis/gap_layering.h"

namespace {

using namespace drumseg::analysis;
constexpr double kT = 0.02;  // T_c [m]

// `per_plane` centres on each of six planes 3.2 mm apart from y = 2 mm (a
// crystal of six layers across the gap), Gaussian jitter sigma.
std::vector<double> planes(int per_plane, double sigma, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> jitter(0, sigma);
  std::vector<double> y;
  for (int k = 0; k < 6; ++k)
    for (int i = 0; i < per_plane; ++i) y.push_back(0.002 + 0.0032 * k + (sigma > 0 ? jitter(rng) : 0.0));
  return y;
}

TEST(GapLayering, DefaultBins) {
  EXPECT_EQ(gap_layering_bins(kT), 52);  // 13 mm in 0.25 mm bins
  EXPECT_EQ(gap_layering_bins(kT, {0.0, 0.001}), 20);
}

TEST(GapLayering, CentresOnPlanesGiveTheExactContrast) {
  // Planes at 5.2, 8.4, 11.6 and 14.8 mm fall in 4 distinct bins of the
  // 52; those at 2 and 18 mm lie in the margins.
  const std::vector<double> y = planes(100, 0.0, 1);
  EXPECT_NEAR(gap_layering_contrast(y, kT), std::sqrt(52.0 / 4 - 1), 1e-12);
}

TEST(GapLayering, SharpLayersWithJitterAreAboveACrystalsThreshold) {
  const double c = gap_layering_contrast(planes(400, 1e-4, 2), kT);  // sigma = d/40
  EXPECT_GT(c, 1.4);
  // Layers smeared over a grain radius are not.
  EXPECT_LT(gap_layering_contrast(planes(400, 2e-3, 3), kT), 0.6);
}

TEST(GapLayering, UniformCentresGiveTheNoiseOfTheirCount) {
  // M centres uniform in the span and 300 in the margins (ignored): the
  // counts of the n = 52 bins are multinomial, E[s^2] = (M/n)(1 - 1/n), so
  // contrast ~ sqrt((n - 1)/M) (0.160 for M = 2000), less 1/(4(n-1)) for
  // the mean of a square root.
  const int M = 2000, n = 52, seeds = 400;
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> inside(0.0035, kT - 0.0035), plate(0, 0.0035);
  double sum = 0;
  for (int s = 0; s < seeds; ++s) {
    std::vector<double> y;
    for (int i = 0; i < M; ++i) y.push_back(inside(rng));
    for (int i = 0; i < 150; ++i) {
      y.push_back(plate(rng));
      y.push_back(kT - plate(rng));
    }
    sum += gap_layering_contrast(y, kT);
  }
  const double expected = std::sqrt((n - 1.0) / M) * (1 - 1 / (4.0 * (n - 1)));
  EXPECT_NEAR(sum / seeds, expected, 0.02 * expected);
}

TEST(GapLayering, NoCentreInTheSpanAndBadOptions) {
  EXPECT_TRUE(std::isnan(gap_layering_contrast({0.001, 0.019}, kT)));
  EXPECT_THROW(gap_layering_contrast({0.01}, kT, {-0.001, 2.5e-4}), std::invalid_argument);
  EXPECT_THROW(gap_layering_contrast({0.01}, kT, {0.0035, 0.0}), std::invalid_argument);
  // A drum too thin for the margins has no profile.
  EXPECT_EQ(gap_layering_bins(kT, {0.0099, 2.5e-4}), 0);
  EXPECT_TRUE(std::isnan(gap_layering_contrast({0.01}, kT, {0.0099, 2.5e-4})));
}

}  // namespace
