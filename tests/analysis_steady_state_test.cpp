// Steady-state detector on series with a known answer: an exponential
// relaxation into noise, pure noise, a steady drift, a late jump.
#include "analysis/steady_state.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace drumseg::analysis {
namespace {

struct Series {
  std::vector<double> t, y;
};

// y = y_inf + a exp(-t / tau) + slope t + jump (t > t_jump) + N(0, sigma), every 0.05 s.
Series make(double duration, double a, double tau, double slope, double jump, double t_jump, double sigma,
            unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  Series s;
  for (double t = 0; t <= duration; t += 0.05) {
    s.t.push_back(t);
    s.y.push_back(0.03 + a * std::exp(-t / tau) + slope * t + (t > t_jump ? jump : 0.0) + noise(rng));
  }
  return s;
}

TEST(SteadyState, RelaxationBecomesSteadyAfterAFewTimeConstants) {
  // tau = 5 s, amplitude 10 mm, noise 0.2 mm: the transient is lost in the
  // noise of a 10 s window's half means once a e^{-t/tau} ~ 0.1 mm, t ~ 20 s.
  const Series s = make(100, 0.01, 5.0, 0, 0, 1e9, 2e-4);
  const SteadyState r = detect_steady_state(s.t, {s.y});
  ASSERT_TRUE(r.found);
  EXPECT_GT(r.time, 10.0);
  EXPECT_LT(r.time, 35.0);
  EXPECT_LE(r.drift, 1.0);
}

TEST(SteadyState, PureNoiseIsSteadyFromTheStart) {
  for (unsigned seed = 1; seed <= 20; ++seed) {  // no false alarm on 20 noise records
    const Series s = make(60, 0, 1, 0, 0, 1e9, 2e-4, seed);
    const SteadyState r = detect_steady_state(s.t, {s.y});
    ASSERT_TRUE(r.found) << "seed " << seed;
    EXPECT_LT(r.time, 2.6) << "seed " << seed;  // the first window start (granularity W/4)
  }
}

TEST(SteadyState, SteadyDriftIsNeverSteady) {
  const Series s = make(60, 0, 1, 1e-4, 0, 1e9, 2e-4);  // 0.5 mm per 5 s half window >> noise
  EXPECT_FALSE(detect_steady_state(s.t, {s.y}).found);
}

TEST(SteadyState, EverySeriesMustBeSteady) {
  const Series quiet = make(60, 0, 1, 0, 0, 1e9, 2e-4, 3);
  const Series late_jump = make(60, 0, 1, 0, 0.005, 40.0, 2e-4, 4);
  const SteadyState r = detect_steady_state(quiet.t, {quiet.y, late_jump.y});
  ASSERT_TRUE(r.found);
  EXPECT_GT(r.time, 35.0);
  EXPECT_LT(r.time, 45.0);
}

TEST(SteadyState, ShortOrBadInput) {
  const Series s = make(5, 0, 1, 0, 0, 1e9, 2e-4);
  EXPECT_FALSE(detect_steady_state(s.t, {s.y}).found);  // shorter than one window
  EXPECT_THROW(detect_steady_state(s.t, {std::vector<double>(3)}), std::invalid_argument);
  SteadyStateOptions o;
  o.blocks = 1;
  EXPECT_THROW(detect_steady_state(s.t, {s.y}, o), std::invalid_argument);
}

}  // namespace
}  // namespace drumseg::analysis
