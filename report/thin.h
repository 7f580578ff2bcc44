// At most max_points (>= 2) of a series, evenly spaced over it, the first
// and last kept: the figures' and the animation's data stay small.
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

namespace drumseg::report {

template <class T>
std::vector<T> thin(const std::vector<T>& v, size_t max_points) {
  if (v.size() <= max_points) return v;
  std::vector<T> out;
  const double step = static_cast<double>(v.size() - 1) / static_cast<double>(max_points - 1);
  for (size_t k = 0; k < max_points; ++k) out.push_back(v[static_cast<size_t>(std::lround(k * step))]);
  return out;
}

}  // namespace drumseg::report
