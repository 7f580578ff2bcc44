// Measures with known answers: mass centres, plug flow through one subregion,
// block standard errors, Q̄± bookkeeping, the stroboscopic estimate removing
// an aliased bounce exactly, bounce loops across the column's edge that Eq. 6
// counts as flux and the stroboscopic estimate (no transport) does not, a
// sinusoid that phase-averages to itself in the
// wall-force map, the measured drive per theta bin, the segregation indices
// on constructed states, the measured and nominal filling, the drum
// description (INI keys, lab/drum frame conversion).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>

#include "analysis/bed_measures.h"
#include "io/drum_description.h"
#include "analysis/flow_rate.h"
#include "analysis/segregation.h"
#include "analysis/wall_forces.h"
#include "theory/geometry.h"

namespace {

using namespace drumseg::analysis;
using namespace drumseg::io;
constexpr double kPi = std::numbers::pi;

TEST(MassCentres, PerSpeciesMeans) {
  const std::vector<int> s{0, 1, 1, 0, 1};
  const std::vector<double> x{-0.01, 0.02, 0.04, 0.03, -0.03}, z{0.01, 0.02, 0.03, 0.05, 0.04};
  const MassCentres c = mass_centres(s, x, z);
  EXPECT_DOUBLE_EQ(c.z_heavy, 0.03);
  EXPECT_DOUBLE_EQ(c.z_light, 0.03);
  EXPECT_DOUBLE_EQ(c.x_heavy, 0.01);
  EXPECT_DOUBLE_EQ(c.x_light, 0.01);
  EXPECT_EQ(c.n_heavy, 3);
  EXPECT_EQ(c.n_light, 2);
  EXPECT_TRUE(std::isnan(mass_centres({0}, {0.0}, {0.0}).z_heavy));
  EXPECT_THROW(mass_centres({0, 1}, {0.0}, {0.0, 1.0}), std::invalid_argument);
}

TEST(FlowRate, PlugFlowThroughOneSubregion) {
  const FlowRegions r;  // 25 boxes of 20 x 20 x 5 mm from z = 0
  // 7 grains in box 3 (z in [15, 20) mm) moving up at 0.1 m/s; others
  // outside in x, y or z; one in box 0 moving down.
  std::vector<double> x, y, z, vz;
  for (int k = 0; k < 7; ++k) {
    x.push_back(-0.009 + 0.003 * k);
    y.push_back(0.001 + 0.0025 * k);
    z.push_back(0.0151 + 0.0006 * k);
    vz.push_back(0.1);
  }
  const double outside[][3] = {{0.0101, 0.01, 0.017}, {0.0, 0.0201, 0.017}, {0.0, -0.0001, 0.017}, {0.0, 0.01, 0.125}};
  for (const auto& p : outside) {
    x.push_back(p[0]);
    y.push_back(p[1]);
    z.push_back(p[2]);
    vz.push_back(5.0);
  }
  x.push_back(0.0);
  y.push_back(0.01);
  z.push_back(0.0);  // the floor of box 0 is inside
  vz.push_back(-0.02);
  std::vector<double> q;
  EXPECT_EQ(local_flow_rates(r, x, y, z, vz, q), 8);
  ASSERT_EQ(q.size(), 25u);
  EXPECT_DOUBLE_EQ(q[3], 7 * 0.1 / 0.005);
  EXPECT_DOUBLE_EQ(q[0], -0.02 / 0.005);
  for (int j = 0; j < 25; ++j) {
    if (j != 0 && j != 3) {
      EXPECT_EQ(q[j], 0.0) << j;
    }
  }
  EXPECT_EQ(flow_region_index(r, 0.0, 0.01, 0.1249), 24);
  EXPECT_EQ(flow_region_index(r, -0.01, 0.0, 0.0), 0);
  EXPECT_EQ(flow_region_index(r, 0.01, 0.0, 0.0), -1);
}

TEST(FlowRate, BlockStandardError) {
  // Two blocks with means 1 and 3: sd = sqrt(2), se = sd / sqrt(2) = 1.
  EXPECT_DOUBLE_EQ(block_standard_error({1, 1, 3, 3}, 2), 1.0);
  // Remainder to the last block: blocks {2}, {4, 6} -> means 2, 5; se = 1.5.
  EXPECT_DOUBLE_EQ(block_standard_error({2, 4, 6}, 2), 1.5);
  EXPECT_TRUE(std::isinf(block_standard_error({1.0}, 10)));
  EXPECT_NEAR(block_standard_error(std::vector<double>(100, 4.2), 10), 0.0, 1e-12);
}

TEST(FlowRate, TimeAverageAndSignSums) {
  FlowRateAverage avg(3);
  avg.add({2, -1, 0.5}, {2, 3, 5});
  avg.add({4, -3, -1.5}, {4, 7, 9});
  const FlowRateEstimate e = avg.result(2);
  EXPECT_DOUBLE_EQ(e.mean[0], 3);
  EXPECT_DOUBLE_EQ(e.mean[1], -2);
  EXPECT_DOUBLE_EQ(e.mean[2], -0.5);
  EXPECT_DOUBLE_EQ(e.q_plus, 3);
  EXPECT_DOUBLE_EQ(e.q_minus, -2.5);
  EXPECT_DOUBLE_EQ(e.q_bar.value, 0.5);
  EXPECT_DOUBLE_EQ(e.column_grains, 15);
  // Block totals 1.5 and -0.5: se = |1.5 - (-0.5)| / 2 = 1.
  EXPECT_DOUBLE_EQ(e.q_bar.std_error, 1.0);
  EXPECT_EQ(e.samples, 2);
  ASSERT_EQ(e.box_grains.size(), 3u);
  EXPECT_DOUBLE_EQ(e.box_grains[0], 3);
  EXPECT_DOUBLE_EQ(e.box_grains[1], 5);
  EXPECT_DOUBLE_EQ(e.box_grains[2], 7);
  // The box mean: each box's rate over its mean occupancy, 3/3 - 2/5 - 0.5/7;
  // per sample 2/3 - 1/5 + 0.5/7 and 4/3 - 3/5 - 1.5/7, se half their gap.
  EXPECT_NEAR(e.box_mean.value, 1.0 - 0.4 - 0.5 / 7, 1e-14);
  EXPECT_NEAR(e.box_mean.std_error, std::abs((2.0 / 3 - 0.2 + 0.5 / 7) - (4.0 / 3 - 0.6 - 1.5 / 7)) / 2, 1e-14);
  EXPECT_TRUE(std::isnan(e.volume_flux.value));  // needs the grain volume, set by analyze
}

// Grains rise at u through the column while bouncing with a 4th harmonic of
// the drive, B sin(4 psi); frames every 3/4 period all see cos(4 psi) = 1, so
// the frame average of v_z aliases 4 B omega into Q̄; the stroboscopic
// estimate gives u N / L_z exactly.
TEST(FlowRate, StroboscopicEstimateRemovesAnAliasedBounce) {
  const double f = 20, w = 2 * kPi * f, u = 0.002, B = 2e-4;
  const FlowRegions regions;
  StroboscopicFlowRate strobe(regions, f);
  FlowRateAverage frames(regions.count);
  const int n = 50;
  std::vector<double> q, counts;
  for (int k = 0; k < 80; ++k) {
    Frame fr;
    fr.time = k * 0.75 / f;
    fr.phase = std::fmod(w * fr.time, 2 * kPi);
    fr.resize(n);
    for (int i = 0; i < n; ++i) {
      fr.x[i] = -0.009 + 0.018 * i / n;
      fr.y[i] = 0.01;
      fr.z[i] = 0.002 + 0.0015 * i + u * fr.time + B * std::sin(4 * w * fr.time);
      fr.vz[i] = u + 4 * B * w * std::cos(4 * w * fr.time);
    }
    const long inside = local_flow_rates(regions, fr.x, fr.y, fr.z, fr.vz, q, &counts);
    EXPECT_EQ(inside, n);
    frames.add(q, counts);
    strobe.add(fr);
  }
  const FlowRateEstimate s = strobe.result(5), a = frames.result(5);
  EXPECT_GT(s.samples, 70);
  EXPECT_NEAR(s.q_bar.value, n * u / 0.005, 1e-9 * n * u / 0.005);
  EXPECT_NEAR(s.q_bar.std_error, 0.0, 1e-6);
  // The frame estimate is off by the alias 4 B omega N / L_z, and its error bar does not show it.
  EXPECT_NEAR(a.q_bar.value, n * (u + 4 * B * w) / 0.005, 1e-6 * a.q_bar.value);
  EXPECT_LT(a.q_bar.std_error, 1e-6 * a.q_bar.value);
}

// A bed whose flight doubles its period (as the drum's beds do at Gamma =
// 2.4): every grain lands h higher after odd periods than after even ones,
// on top of a steady rise u, with one frame per period. Pairs two periods
// apart see u exactly, with no error; pairs one period apart would see
// N (u +- h f) / L_z alternating (20 +- 200 s^-1), a mean off by ~0.5 s^-1
// and a blocking scan of the alternation stopping at its spread, 10 s^-1
// against 0.
TEST(FlowRate, StroboscopicEstimateIgnoresAPeriodDoubledBounce) {
  const double f = 20, u = 0.002, h = 1e-3;
  const FlowRegions regions;
  StroboscopicFlowRate strobe(regions, f);
  const int n = 50, periods = 400;
  for (int k = 0; k < periods; ++k) {
    Frame fr;
    fr.time = k / f;
    fr.phase = 0.0;
    fr.resize(n);
    for (int i = 0; i < n; ++i) {
      fr.x[i] = -0.009 + 0.018 * i / n;
      fr.y[i] = 0.01;
      fr.z[i] = 0.002 + 0.0015 * i + u * fr.time + h * (k % 2);
    }
    strobe.add(fr);
  }
  const FlowRateEstimate s = strobe.result(10);
  EXPECT_EQ(s.samples, periods - 2);
  EXPECT_NEAR(s.q_bar.value, n * u / regions.height, 1e-9 * n * u / regions.height);
  EXPECT_NEAR(s.q_bar.std_error, 0.0, 1e-6);
  EXPECT_FALSE(s.q_bar.window_too_short);
}

// Why Eq. 6 and the grain transport can differ (data/results/science/
// transport): grains on the column's right edge run a clockwise loop each
// period, x = L_x/2 - a cos psi, z = z0 + b sin psi: inside the column while
// rising, outside while falling. No grain goes anywhere, so the stroboscopic
// Q̄ is 0; Eq. 6 over fixed boxes, sampled uniformly in the phase, counts only
// the rise: b omega / pi per grain, N b omega / (pi L_z).
TEST(FlowRate, BounceLoopsAcrossTheColumnEdgeGiveEq6FluxButNoTransport) {
  const double f = 20, w = 2 * kPi * f, a = 3e-4, b = 5e-4;
  const FlowRegions regions;
  const int n = 20, per_period = 400;
  StroboscopicOptions options;
  options.history = 2 * per_period + 10;         // the partner two periods back,
  options.phase_tolerance = kPi / per_period;  // and no nearer phase
  StroboscopicFlowRate strobe(regions, f, options);
  FlowRateAverage frames(regions.count);
  std::vector<double> q, counts;
  for (int k = 0; k < 10 * per_period; ++k) {
    Frame fr;
    fr.time = (k + 0.5) / (per_period * f);  // off the loop's crossing phases
    fr.phase = std::fmod(w * fr.time, 2 * kPi);
    fr.resize(n);
    for (int i = 0; i < n; ++i) {
      fr.x[i] = regions.half_width - a * std::cos(fr.phase);
      fr.y[i] = 0.01;
      fr.z[i] = 0.01 + 0.004 * i + b * std::sin(fr.phase);
      fr.vz[i] = b * w * std::cos(fr.phase);
    }
    local_flow_rates(regions, fr.x, fr.y, fr.z, fr.vz, q, &counts);
    frames.add(q, counts);
    strobe.add(fr);
  }
  const FlowRateEstimate s = strobe.result(5), e = frames.result(5);
  const double eq6 = n * b * w / (kPi * regions.height);  // 120 s^-1
  EXPECT_NEAR(e.q_bar.value, eq6, 1e-3 * eq6);                  // 400 phases: quadrature error ~1e-5
  EXPECT_NEAR(s.q_bar.value, 0.0, 1e-9 * eq6);
  EXPECT_GT(s.samples, 8 * per_period - 100);  // pairs from the third period on
}

TEST(FlowRate, StroboscopicNeedsAPartnerAtTheSamePhase) {
  StroboscopicFlowRate strobe(FlowRegions{}, 20.0);
  for (int k = 0; k < 10; ++k) {
    Frame fr;
    fr.time = k * 0.0123;
    fr.phase = std::fmod(2 * kPi * 20 * fr.time, 2 * kPi) + 0.5 * (k % 2);  // never within 0.05 rad twice
    fr.resize(1);
    strobe.add(fr);
  }
  EXPECT_LE(strobe.result(2).samples, 3);
  EXPECT_THROW(StroboscopicFlowRate(FlowRegions{}, 0.0), std::invalid_argument);
}

// F_n = F0 + F1 sin(psi), sampled uniformly in phase over 50 periods at one
// theta: each phase bin's mean is the bin average of the sinusoid.
TEST(WallForces, SinusoidPhaseAveragesToItself) {
  const double f = 20, F0 = 2.0, F1 = 0.7;
  const int phase_bins = 8, per_period = 64;
  WallForceMap map = make_wall_force_map(12, phase_bins, f);
  WallContactBlock b;
  for (int k = 0; k < 50 * per_period; ++k) {
    // Half a sample off the bin edges.
    const double t = (k + 0.5) / (f * per_period), psi = std::fmod(2 * kPi * f * t, 2 * kPi);
    b.time.push_back(t);
    b.phase.push_back(psi);
    b.theta.push_back(0.4);
    b.fn.push_back(F0 + F1 * std::sin(psi));
    b.ftau.push_back(-F1 * std::cos(psi));
    b.grain.push_back(0);
  }
  accumulate_wall_contacts(map, b, -1.0, 1e9, {1e-4}, 9.8);
  const int i = static_cast<int>(std::floor((0.4 + kPi) / (2 * kPi / 12)));
  const double width = 2 * kPi / phase_bins;
  for (int j = 0; j < phase_bins; ++j) {
    // Discrete bin average over the 8 sampled phases of each bin.
    double fn = 0, ft = 0;
    for (int m = 0; m < per_period / phase_bins; ++m) {
      const double psi = j * width + (m + 0.5) * 2 * kPi / per_period;
      fn += F0 + F1 * std::sin(psi);
      ft += -F1 * std::cos(psi);
    }
    fn /= per_period / phase_bins;
    ft /= per_period / phase_bins;
    EXPECT_NEAR(map.mean_fn(i, j), fn, 1e-9) << j;
    EXPECT_NEAR(map.mean_ftau(i, j), ft, 1e-9) << j;
    EXPECT_EQ(map.count[static_cast<size_t>(i * phase_bins + j)], 50 * per_period / phase_bins);
  }
  EXPECT_TRUE(std::isnan(map.mean_fn(0, 0)));
  EXPECT_EQ(map.samples, 50 * per_period);
  EXPECT_NEAR(map.periods(), 50.0 - 1.0 / per_period, 1e-9);
  // The window drops rows.
  WallForceMap late = make_wall_force_map(12, phase_bins, f);
  accumulate_wall_contacts(late, b, 1.0, 1e9, {1e-4}, 9.8);
  EXPECT_EQ(late.rows, 50 * per_period - 20 * per_period);  // t >= 1 s: the last 30 periods
  EXPECT_THROW(accumulate_wall_contacts(late, WallContactBlock{{2.0}, {0}, {0}, {0}, {0}, {3}}, 0, 1e9, {1e-4}, 9.8),
               std::runtime_error);
}

// Two grains (masses m and 2m) at theta = 0.3, one at theta = -0.3, each
// sampled 10 times: F_tau = 0.5 m_i g on the right, 9 on the left.
TEST(WallForces, MeasuredDrivePerThetaBin) {
  const double g = 9.8, m = 1e-4;
  const std::vector<double> mass{m, 2 * m, m};
  WallForceMap map = make_wall_force_map(36, 4, 20);
  WallContactBlock b;
  for (int k = 0; k < 10; ++k) {
    const double t = 0.01 * k;
    for (int grain = 0; grain < 3; ++grain) {
      b.time.push_back(t);
      b.phase.push_back(1.0);
      b.theta.push_back(grain < 2 ? 0.3 : -0.3);
      b.fn.push_back(1.0);
      b.ftau.push_back(grain < 2 ? 0.5 * mass[grain] * g : 9.0);
      b.grain.push_back(grain);
    }
  }
  accumulate_wall_contacts(map, b, 0, 1, mass, g);
  const WallDriveProfile d = wall_drive_profile(map);
  ASSERT_EQ(d.theta.size(), 18u);
  const size_t k = static_cast<size_t>(std::floor(0.3 / (2 * kPi / 36)));
  // total = (sum F_tau per sample) / (mean mass g) = 0.5 (m + 2m) g / (1.5 m g) = 1.
  EXPECT_NEAR(d.total_over_mg[k], 1.0, 1e-12);
  EXPECT_NEAR(d.per_contact_over_mg[k], 0.5, 1e-12);
  EXPECT_EQ(d.rows[k], 20);
  EXPECT_NEAR(d.right_half_total_over_mg, 1.0, 1e-12);
  EXPECT_TRUE(std::isnan(d.per_contact_over_mg[0]));
}

// Evenly spaced grains in a column of height h, heavy below: I_v = 1.
TEST(Segregation, VerticalIndexOfFlatLayers) {
  const int n = 1000;
  std::vector<int> s(n);
  std::vector<double> x(n, 0.0), z(n), r(n, 0.002);
  for (int k = 0; k < n; ++k) {
    z[k] = 0.005 + 0.04 * (k + 0.5) / n;
    s[k] = k < n / 2 ? 1 : 0;
  }
  EXPECT_DOUBLE_EQ(segregation_indices(s, x, z, r).vertical, 1.0);
  for (auto& v : s) v = 1 - v;
  EXPECT_DOUBLE_EQ(segregation_indices(s, x, z, r).vertical, -1.0);
  for (int k = 0; k < n; ++k) s[k] = k % 2;
  // Alternating: (z̄_l - z̄_h) = -spacing / ... tiny.
  EXPECT_NEAR(segregation_indices(s, x, z, r).vertical, 0.0, 0.005);
}

// Area-uniform points of a disc (sunflower): heavy the inner half.
// <r²>_h = D²/4, <r²>_l = 3 D²/4 -> I_r = 1/2.
TEST(Segregation, RadialIndexOfAHeavyCore) {
  const int n = 4000;
  const double D = 0.03, golden = kPi * (3 - std::sqrt(5.0));
  std::vector<int> s(n);
  std::vector<double> x(n), z(n), r(n, 0.002);
  for (int k = 0; k < n; ++k) {
    const double rho = D * std::sqrt((k + 0.5) / n);
    x[k] = rho * std::cos(golden * k);
    z[k] = 0.05 + rho * std::sin(golden * k);
    s[k] = k < n / 2 ? 1 : 0;
  }
  const SegregationIndices ix = segregation_indices(s, x, z, r);
  EXPECT_NEAR(ix.radial, 0.5, 0.002);
  EXPECT_NEAR(ix.vertical, 0.0, 0.02);
  EXPECT_LT(ix.eyes, -0.25);  // heavy on the axis (light above and below it in the column)
}

TEST(Segregation, EyesIndexOfTwoSymmetricLobes) {
  // A grid over the drum's inner region; heavy in two discs at (+-25 mm, 50 mm).
  std::vector<int> s;
  std::vector<double> x, z, r;
  for (int a = -20; a <= 20; ++a)
    for (int b = 5; b <= 45; ++b) {
      const double xi = 0.002 * a, zi = 0.002 * b;
      if (xi * xi + (zi - 0.05) * (zi - 0.05) > 0.04 * 0.04) continue;
      x.push_back(xi);
      z.push_back(zi);
      r.push_back(0.001);
      const bool eye = std::hypot(std::abs(xi) - 0.025, zi - 0.05) < 0.01;
      s.push_back(eye ? 1 : 0);
    }
  const SegregationIndices ix = segregation_indices(s, x, z, r);
  EXPECT_DOUBLE_EQ(ix.eye_symmetry, 1.0);
  EXPECT_GT(ix.eyes, 0.99);  // no heavy grain in the axis column
  // One lobe only: symmetry 0, so I_e = 0.
  for (size_t i = 0; i < s.size(); ++i)
    if (x[i] < 0) s[i] = 0;
  EXPECT_DOUBLE_EQ(segregation_indices(s, x, z, r).eyes, 0.0);
}

TEST(Segregation, MissingSpeciesGivesZeros) {
  const SegregationIndices ix = segregation_indices({1, 1}, {0.0, 0.01}, {0.01, 0.02}, {0.002, 0.002});
  EXPECT_EQ(ix.vertical, 0.0);
  EXPECT_EQ(ix.radial, 0.0);
  EXPECT_EQ(ix.eyes, 0.0);
}

// Two wall grains with their tops at H = 0.07 m (left and right), interior
// grains higher up (not in the wall layer): H_f = 0.07, phi = acos(1 - H/R).
TEST(Filling, HighestWallGrainsGiveTheHeight) {
  const double R = 0.05, rad = 0.002, H = 0.07;
  const double zc = H - rad, dz = zc - R, xc = std::sqrt((R - rad) * (R - rad) - dz * dz);
  const std::vector<double> x{-xc, xc, 0.0, 0.01, 0.0};
  const std::vector<double> z{zc, zc, 0.09, 0.085, 0.002};
  const std::vector<double> r(5, rad);
  const MeasuredFilling f = measured_filling(x, z, r, R);
  EXPECT_NEAR(f.height, H, 1e-12);
  EXPECT_NEAR(f.phi, std::acos(1 - H / R), 1e-12);
  EXPECT_NEAR(f.Phi, std::acos(1 - H / R) / kPi, 1e-12);
  EXPECT_EQ(f.wall_grains, 3);  // both sides and the bottom grain
  EXPECT_TRUE(std::isnan(measured_filling({0.0}, {0.05}, {rad}, R).height));
}

TEST(Filling, NominalFromVolume) {
  // Grains whose volume at packing 0.6 fills half of the drum's cross-section.
  const double R = 0.05, T = 0.02, r = 0.002;
  const double v = 4.0 / 3.0 * kPi * r * r * r;
  const int n = static_cast<int>(std::lround(0.5 * kPi * R * R * T * 0.6 / v));
  const double Phi = nominal_filling_fraction(std::vector<double>(n, r), R, T, 0.6);
  // Near a half drum the segment's area fraction (phi - sin phi cos phi)/pi
  // grows as 2 (Phi - 1/2): n rounded off gives Phi = 1/2 + (A - 1/2)/2.
  const double area = n * v / (0.6 * T) / (kPi * R * R);
  EXPECT_NEAR(Phi, 0.5 + (area - 0.5) / 2, 1e-7);
  // One grain of the volume of a bed at Phi = 1/3 (phi = pi/3): A(pi/3) =
  // (pi/3 - sin(pi/3) cos(pi/3)) / pi = 0.1955011 of the cross-section at packing 0.6.
  const double third = (kPi / 3 - std::sin(kPi / 3) * std::cos(kPi / 3)) / kPi;
  const double r_third = std::cbrt(third * kPi * R * R * 0.6 * T * 3 / (4 * kPi));
  EXPECT_NEAR(nominal_filling_fraction({r_third}, R, T, 0.6), 1.0 / 3.0, 1e-12);
  EXPECT_THROW(nominal_filling_fraction({r}, R, T, 0.0), std::invalid_argument);
}

TEST(Drum, LabAndDrumFrames) {
  DrumDescription d;  // the paper's drum, lab frame
  EXPECT_NEAR(d.amplitude(), 2.4 * 9.8 / std::pow(2 * kPi * 20, 2), 1e-15);
  const double t = 0.0123, zv = d.drum_position(t), vv = d.drum_velocity(t);
  EXPECT_NEAR(zv, d.amplitude() * std::sin(2 * kPi * 20 * t), 1e-15);
  const DrumFrameState s = to_drum_frame(d, zv, vv, 0.01, 0.015, 0.03 + zv, 0.1, 0.2, 0.3);
  EXPECT_NEAR(s.x, 0.01, 1e-15);
  EXPECT_NEAR(s.y, 0.015, 1e-15);
  EXPECT_NEAR(s.z, 0.03, 1e-15);
  EXPECT_NEAR(s.vz, 0.3 - vv, 1e-15);
  EXPECT_NEAR(s.vz_lab, 0.3, 1e-15);
  d.lab_frame = false;
  const DrumFrameState u = to_drum_frame(d, zv, vv, 0.01, 0.015, 0.03, 0.1, 0.2, 0.3);
  EXPECT_NEAR(u.z, 0.03, 1e-15);
  EXPECT_NEAR(u.vz_lab, 0.3 + vv, 1e-15);
  // Axis along x, centre elsewhere: the file's y is the drum's x.
  d.axis = 'x';
  d.centre_x = 1.0;
  d.centre_y = 2.0;
  d.centre_z = 3.0;
  const DrumFrameState a = to_drum_frame(d, 0, 0, 1.005, 2.01, 2.96, 0.1, 0.2, 0.3);
  EXPECT_NEAR(a.x, 0.01, 1e-12);
  EXPECT_NEAR(a.y, 0.015, 1e-12);
  EXPECT_NEAR(a.z, 0.01, 1e-12);
  EXPECT_DOUBLE_EQ(a.vx, 0.2);
  EXPECT_DOUBLE_EQ(a.vy, 0.1);
  EXPECT_NEAR(DrumDescription{}.phase(1.0 / 80), kPi / 2, 1e-12);
}

TEST(Drum, IniFile) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("drumseg-drum-test-" + std::to_string(std::random_device{}()) + ".ini");
  std::ofstream(path) << "# a LIGGGHTS drum\n[drum]\ncentre = 0.1, 0.01, 0.15\nradius = 0.1\nframe = drum ; moving\n"
                         "axis = x\nfrequency = 15\n";
  const DrumDescription d = read_drum_file(path.string());
  EXPECT_DOUBLE_EQ(d.centre_x, 0.1);
  EXPECT_DOUBLE_EQ(d.centre_z, 0.15);
  EXPECT_DOUBLE_EQ(d.radius, 0.1);
  EXPECT_FALSE(d.lab_frame);
  EXPECT_EQ(d.axis, 'x');
  EXPECT_DOUBLE_EQ(d.frequency, 15);
  std::ofstream(path) << "radius = 0.05\nwobble = 3\n";
  try {
    read_drum_file(path.string());
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(":2: unknown drum key 'wobble'"), std::string::npos) << e.what();
  }
  std::ofstream(path) << "radius = -1\n";
  EXPECT_THROW(read_drum_file(path.string()), std::invalid_argument);
  std::filesystem::remove(path);
}

}  // namespace
