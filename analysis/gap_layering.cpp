#include "gap_layering.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace drumseg::analysis {

void validate(const GapLayeringOptions& o) {
  if (!(o.margin >= 0)) throw std::invalid_argument("layering margin = " + std::to_string(o.margin) + " m must be >= 0");
  if (!(o.bin_width > 0))
    throw std::invalid_argument("layering bin_width = " + std::to_string(o.bin_width) + " m must be > 0");
}

int gap_layering_bins(double thickness, const GapLayeringOptions& o) {
  validate(o);
  const double span = thickness - 2 * o.margin;
  if (!(span >= o.bin_width)) return 0;
  return static_cast<int>(std::lround(span / o.bin_width));
}

double gap_layering_contrast(const std::vector<double>& y, double thickness, const GapLayeringOptions& o) {
  const int n = gap_layering_bins(thickness, o);
  if (n == 0) return std::numeric_limits<double>::quiet_NaN();
  const double lo = o.margin, hi = thickness - o.margin;
  const double width = (hi - lo) / n;
  std::vector<long> count(static_cast<size_t>(n), 0);
  long total = 0;
  for (const double v : y) {
    if (!(v >= lo && v < hi)) continue;
    const int k = std::min(n - 1, static_cast<int>((v - lo) / width));
    ++count[static_cast<size_t>(k)];
    ++total;
  }
  if (total == 0) return std::numeric_limits<double>::quiet_NaN();
  const double mean = static_cast<double>(total) / n;
  double ss = 0;
  for (const long c : count) ss += (c - mean) * (c - mean);
  return std::sqrt(ss / n) / mean;
}

}  // namespace drumseg::analysis
