#include "blocking.h"

#include <cmath>
#include <stdexcept>

namespace drumseg::analysis {

std::vector<BlockingLevel> blocking_levels(const std::vector<double>& series) {
  std::vector<BlockingLevel> out;
  std::vector<double> x = series;
  for (long length = 1; x.size() >= 2; length *= 2) {
    const double n = static_cast<double>(x.size());
    double mean = 0;
    for (const double v : x) mean += v;
    mean /= n;
    double ss = 0;
    for (const double v : x) ss += (v - mean) * (v - mean);
    const double e = std::sqrt(ss / (n - 1) / n);
    out.push_back({length, static_cast<long>(x.size()), e, e / std::sqrt(2 * (n - 1))});
    for (size_t i = 0; 2 * i + 1 < x.size(); ++i) x[i] = 0.5 * (x[2 * i] + x[2 * i + 1]);
    x.resize(x.size() / 2);
  }
  return out;
}

BlockingError blocking_error(const std::vector<double>& series, const BlockingOptions& o) {
  if (o.min_blocks < 2)
    throw std::invalid_argument("blocking: min_blocks = " + std::to_string(o.min_blocks) + " must be >= 2");
  if (o.base_block < 1)
    throw std::invalid_argument("blocking: base_block = " + std::to_string(o.base_block) + " must be >= 1");
  if (!std::isnan(o.spacing) && !(o.spacing > 0))
    throw std::invalid_argument("blocking: the sample spacing must be > 0 s");
  BlockingError r;
  r.samples = static_cast<long>(series.size());
  if (!series.empty()) {
    double s = 0;
    for (const double v : series) s += v;
    r.mean = s / static_cast<double>(series.size());
  }
  std::vector<double> base;
  const size_t b = static_cast<size_t>(o.base_block);
  for (size_t i = 0; i + b <= series.size(); i += b) {
    double m = 0;
    for (size_t k = 0; k < b; ++k) m += series[i + k];
    base.push_back(m / static_cast<double>(b));
  }
  const std::vector<BlockingLevel> levels = blocking_levels(base);
  if (levels.empty()) return r;
  const BlockingLevel* used = nullptr;
  for (size_t k = 0; k + 1 < levels.size() && levels[k].blocks >= o.min_blocks; ++k) {
    if (levels[k + 1].std_error - levels[k].std_error <= levels[k].uncertainty) {
      used = &levels[k];
      break;
    }
  }
  r.window_too_short = used == nullptr;
  if (!used) {
    used = &levels[0];
    for (const BlockingLevel& l : levels)
      if (l.blocks >= o.min_blocks && l.std_error > used->std_error) used = &l;
  }
  r.std_error = used->std_error;
  r.block_length = used->block_length * o.base_block;
  r.blocks = used->blocks;
  if (!std::isnan(o.spacing)) r.block_time = static_cast<double>(r.block_length) * o.spacing;
  const double e0 = levels[0].std_error;
  const double n0 = static_cast<double>(levels[0].blocks);
  r.effective_samples = r.std_error > 0 ? n0 * (e0 * e0) / (r.std_error * r.std_error) : n0;
  return r;
}

}  // namespace drumseg::analysis
