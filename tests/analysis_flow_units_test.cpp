// Q̄ in the paper's units (analysis/flow_units.h): the two readings of its
// Eq. 6 against closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "analysis/flow_rate.h"
#include "analysis/flow_units.h"

namespace drumseg::analysis {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(FlowUnits, MeanGrainVolume) {
  EXPECT_NEAR(mean_grain_volume({1.0, 2.0}), 4.0 / 3.0 * kPi * 4.5, 1e-12);
  EXPECT_TRUE(std::isnan(mean_grain_volume({})));
}

// A 4 mm grain fills 1/59.7 of a 20 x 20 x 5 mm box: drumseg's Q̄ = 29 +- 10
// s^-1 reads as 0.486 +- 0.168 of volume flux.
TEST(FlowUnits, VolumeFluxOfAFourMillimetreGrainInThePapersBox) {
  const double v = 4.0 / 3.0 * kPi * 0.002 * 0.002 * 0.002;
  const Estimate q = volume_flux_reading(29.0, 10.0, v, FlowRegions{});
  EXPECT_NEAR(q.value, 29.0 * v / 2e-6, 1e-12);
  EXPECT_NEAR(q.value, 0.486, 5e-4);
  EXPECT_NEAR(q.std_error, 10.0 * v / 2e-6, 1e-12);
  EXPECT_TRUE(std::isnan(volume_flux_reading(29.0, 10.0, 0.0, FlowRegions{}).value));
  EXPECT_TRUE(std::isnan(volume_flux_reading(29.0, 10.0, NAN, FlowRegions{}).value));
}

// Columns of 1, 4 and 9 grains fixed in boxes 0, 2 and 5, all moving up at
// u (an Eulerian frame needs no consistent motion): drumseg's Q̄ is 14 u / L_z,
// the volume flux 14 u V / (V_box L_z), and the box mean u / L_z per
// occupied box, 3 u / L_z, whatever the occupancies.
TEST(FlowUnits, BoxMeanCountsEachOccupiedBoxOnce) {
  const FlowRegions r;
  const double u = 0.003;
  std::vector<double> x, y, z, vz;
  const int box_of[] = {0, 2, 5}, grains_in[] = {1, 4, 9};
  for (int b = 0; b < 3; ++b)
    for (int i = 0; i < grains_in[b]; ++i) {
      x.push_back(-0.009 + 0.002 * i);
      y.push_back(0.01);
      z.push_back((box_of[b] + 0.5) * r.height);
      vz.push_back(u);
    }
  FlowRateAverage avg(r.count);
  std::vector<double> q, counts;
  for (int k = 0; k < 20; ++k) {
    EXPECT_EQ(local_flow_rates(r, x, y, z, vz, q, &counts), 14);
    avg.add(q, counts, 0.01 * k);
  }
  const FlowRateEstimate e = avg.result(2);
  EXPECT_NEAR(e.q_bar.value, 14 * u / r.height, 1e-12);
  EXPECT_DOUBLE_EQ(e.box_grains[2], 4);
  EXPECT_DOUBLE_EQ(e.box_grains[1], 0);
  EXPECT_NEAR(e.box_mean.value, 3 * u / r.height, 1e-12);
  EXPECT_NEAR(e.box_mean.std_error, 0.0, 1e-12);
  const double v = mean_grain_volume(std::vector<double>(14, 0.002));
  EXPECT_NEAR(volume_flux_reading(e.q_bar.value, e.q_bar.std_error, v, r).value, 14 * u * v / (2e-6 * r.height), 1e-12);
}

TEST(FlowUnits, BoxMeanOfMismatchedRowsIsNotMeasured) {
  EXPECT_TRUE(std::isnan(box_mean_reading({1, 2, 3}, {1, 1}, BlockingOptions{}).value));
  EXPECT_TRUE(std::isnan(box_mean_reading({}, {1, 1}, BlockingOptions{}).value));
}

}  // namespace
}  // namespace drumseg::analysis
