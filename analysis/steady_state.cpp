#include "steady_state.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace drumseg::analysis {

namespace {

struct MeanError {
  double mean, error;
};

// Mean of y[a, b) and its standard error from `blocks` block means, the
// block variance from successive differences (von Neumann): a slow trend
// inside the half then barely widens the error bar that is to detect it.
MeanError block_mean(const std::vector<double>& y, size_t a, size_t b, int blocks) {
  const size_t n = b - a, per = n / static_cast<size_t>(blocks);
  double sum = 0.0;
  for (size_t i = a; i < b; ++i) sum += y[i];
  const double mean = sum / static_cast<double>(n);
  std::vector<double> m(static_cast<size_t>(blocks), 0.0);
  for (int k = 0; k < blocks; ++k) {
    for (size_t i = a + k * per; i < a + (k + 1) * per; ++i) m[k] += y[i];
    m[k] /= static_cast<double>(per);
  }
  double ss = 0.0;
  for (int k = 1; k < blocks; ++k) ss += (m[k] - m[k - 1]) * (m[k] - m[k - 1]);
  const double variance = ss / (2.0 * (blocks - 1));
  return {mean, std::sqrt(variance / blocks)};
}
}  // namespace

SteadyState detect_steady_state(const std::vector<double>& t, const std::vector<std::vector<double>>& series,
                                const SteadyStateOptions& o) {
  if (!(o.window > 0) || !(o.tolerance > 0) || o.blocks < 2 || !(o.floor >= 0))
    throw std::invalid_argument("steady state: window and tolerance must be > 0, blocks >= 2, floor >= 0");
  for (const auto& y : series)
    if (y.size() != t.size()) throw std::invalid_argument("steady state: a series differs in length from t");
  SteadyState result;
  if (t.empty() || t.back() - t.front() < o.window) return result;

  // Window starts from the end backwards; the steady time is the earliest
  // start of an unbroken run of drift-free windows reaching the end.
  const double step = o.window / 4.0;
  double worst = 0.0;
  for (double start = t.back() - o.window; start >= t.front() - 1e-12; start -= step) {
    const size_t a = std::lower_bound(t.begin(), t.end(), start) - t.begin();
    const size_t b = std::upper_bound(t.begin(), t.end(), start + o.window) - t.begin();
    const size_t mid = a + (b - a) / 2;
    if (mid - a < static_cast<size_t>(2 * o.blocks)) break;  // too few samples to judge
    double window_worst = 0.0;
    for (const auto& y : series) {
      const MeanError h1 = block_mean(y, a, mid, o.blocks), h2 = block_mean(y, mid, b, o.blocks);
      const double allowed = o.tolerance * std::hypot(h1.error, h2.error) + o.floor;
      const double ratio = allowed > 0 ? std::abs(h1.mean - h2.mean) / allowed : (h1.mean == h2.mean ? 0.0 : 1e300);
      window_worst = std::max(window_worst, ratio);
    }
    if (window_worst > 1.0) break;
    worst = std::max(worst, window_worst);
    result.found = true;
    result.time = t[a];
  }
  result.drift = worst;
  return result;
}

}  // namespace drumseg::analysis
