// Output schedules at whole multiples of an interval, for any time step.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/schedule.h"

namespace {

using drumseg::sim::on_schedule;

std::vector<long> scheduled(long steps, double interval, double dt) {
  std::vector<long> s;
  for (long k = 0; k <= steps; ++k)
    if (on_schedule(k, interval, dt)) s.push_back(k);
  return s;
}

TEST(OnSchedule, AWholeNumberOfStepsIsEveryThatMany) {
  const auto s = scheduled(10000, 0.01, 1e-5);
  ASSERT_EQ(s.size(), 11u);
  for (size_t k = 0; k < s.size(); ++k) EXPECT_EQ(s[k], static_cast<long>(1000 * k));
}

// dt = 2.2594e-5 s: 0.01 s is 442.6 steps. Every multiple gets one step,
// within dt/2 of its time, the last at the run's end, after 155 s as after
// 0.1 s (a fixed 443 steps would be 0.14 s late at 155 s and miss the
// frame at 0.1 s).
TEST(OnSchedule, ADtThatDoesNotDivideTheIntervalNeitherDriftsNorLosesTheLast) {
  const double dt = 2.2594e-5, interval = 0.01;
  const long total = std::lround(0.1 / dt);
  const auto s = scheduled(total, interval, dt);
  ASSERT_EQ(s.size(), 11u);
  EXPECT_EQ(s.back(), total);
  for (size_t k = 0; k < s.size(); ++k) EXPECT_LE(std::abs(s[k] * dt - k * interval), dt / 2 + 1e-15) << k;
  const long late = std::lround(155.0 / dt);
  long count = 0;
  for (long step = late - 5000; step <= late; ++step)
    if (on_schedule(step, interval, dt)) {
      ++count;
      const double k = std::round(step * dt / interval);
      EXPECT_LE(std::abs(step * dt - k * interval), dt / 2 + 1e-12) << step;
    }
  EXPECT_GE(count, 11);  // 5000 steps = 0.113 s: 11 or 12 multiples
  EXPECT_LE(count, 12);
}

TEST(OnSchedule, AnIntervalBelowTheStepIsEveryStep) {
  EXPECT_EQ(scheduled(50, 1e-6, 1e-5).size(), 51u);
}

}  // namespace
