#include "flow_units.h"

#include <cmath>
#include <limits>

#include "theory/buoyancy.h"

namespace drumseg::analysis {

double mean_grain_volume(const std::vector<double>& radius) {
  if (radius.empty()) return std::numeric_limits<double>::quiet_NaN();
  double sum = 0;
  for (const double r : radius) sum += theory::sphere_volume(2 * r);
  return sum / static_cast<double>(radius.size());
}

// Not measured (no grain volume, no boxes): NaN and NaN.
constexpr Estimate kNotMeasured{.std_error = std::numeric_limits<double>::quiet_NaN()};

Estimate volume_flux_reading(double q_bar, double std_error, double grain_volume, const FlowRegions& r) {
  if (!(grain_volume > 0) || !std::isfinite(grain_volume)) return kNotMeasured;
  const double factor = grain_volume / (2 * r.half_width * (r.y_max - r.y_min) * r.height);
  return {q_bar * factor, std_error * factor};
}

Estimate box_mean_reading(const std::vector<double>& rows, const std::vector<double>& box_grains,
                          const BlockingOptions& options) {
  const size_t boxes = box_grains.size();
  if (boxes == 0 || rows.empty() || rows.size() % boxes != 0) return kNotMeasured;
  std::vector<double> weight(boxes, 0.0);
  for (size_t j = 0; j < boxes; ++j)
    if (box_grains[j] > 0) weight[j] = 1.0 / box_grains[j];
  std::vector<double> series(rows.size() / boxes, 0.0);
  double sum = 0;
  for (size_t s = 0; s < series.size(); ++s) {
    for (size_t j = 0; j < boxes; ++j) series[s] += rows[s * boxes + j] * weight[j];
    sum += series[s];
  }
  return {sum / static_cast<double>(series.size()), blocking_error(series, options).std_error};
}

}  // namespace drumseg::analysis
