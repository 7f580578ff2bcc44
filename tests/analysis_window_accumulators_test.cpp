// The window accumulators analyze() runs (analysis/window_accumulators.h),
// fed synthetic frames with known measures: the window means of the mass
// centres, the indices and the filling, and the Eulerian frames' flow rate.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/analyze.h"
#include "analysis/window_accumulators.h"
#include "theory/geometry.h"

namespace drumseg::analysis {
namespace {

TEST(WindowAccumulators, MeansOfCentresIndicesAndFillingOverTheWindow) {
  io::GrainTable grains;
  grains.species = {sim::kLight, sim::kHeavy};
  grains.radius = {0.002, 0.002};
  grains.mass = {1e-4, 3e-4};
  grains.id = {0, 1};
  io::DrumDescription drum;
  const AnalysisOptions o;
  FlowRegions regions = o.regions;
  regions.y_max = drum.thickness;
  auto list = window_accumulators(grains, drum, o, regions, 10.0, 3.0);
  io::Frame fr;
  fr.resize(2);
  const std::vector<double> q(static_cast<size_t>(regions.count), 0.0), counts(q.size(), 1.0);
  // Two frames; the filling is finite in the first only (a frame without wall grains).
  const MassCentres c1{0.01, 0.03, -0.001, 0.002, 1, 1}, c2{0.02, 0.05, 0.003, 0.004, 1, 1};
  const SegregationIndices i1{0.2, 0.1, -0.1, 0.5}, i2{0.4, 0.3, 0.1, 0.7};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const MeasuredFilling f1{0.06, 0, 0, 40}, f2{nan, nan, nan, 0};
  for (int k = 0; k < 2; ++k) {
    fr.time = 0.05 * k;
    const WindowFrame f{fr, grains, k ? c2 : c1, k ? i2 : i1, k ? f2 : f1, q, counts, q, counts};
    for (const auto& a : list) a->add(f);
  }
  AnalysisResult r;
  r.heavy = r.light = 1;
  for (const auto& a : list) a->finish(WindowEnd{2, 1}, r);
  EXPECT_DOUBLE_EQ(r.centres.z_heavy, 0.015);
  EXPECT_DOUBLE_EQ(r.centres.z_light, 0.04);
  EXPECT_DOUBLE_EQ(r.centres.x_heavy, 0.001);
  EXPECT_DOUBLE_EQ(r.centres.x_light, 0.003);
  EXPECT_DOUBLE_EQ(r.indices.vertical, 0.3);
  EXPECT_DOUBLE_EQ(r.indices.radial, 0.2);
  EXPECT_NEAR(r.indices.eyes, 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(r.indices.eye_symmetry, 0.6);
  // The filling: the mean over the frames where it is finite, and its angle and fraction.
  EXPECT_DOUBLE_EQ(r.filling.height, 0.06);
  EXPECT_EQ(r.filling.wall_grains, 40);
  EXPECT_NEAR(r.filling.phi, theory::filling_angle_from_height(0.06, drum.radius), 1e-12);
  EXPECT_NEAR(r.filling.Phi, theory::filling_fraction(r.filling.phi), 1e-12);
  // Zero flow in every box: the Eulerian frames' Q̄ is zero.
  EXPECT_EQ(r.frames_lab.q_bar.value, 0.0);
  EXPECT_EQ(r.frames_drum.q_bar.value, 0.0);
}

}  // namespace
}  // namespace drumseg::analysis
