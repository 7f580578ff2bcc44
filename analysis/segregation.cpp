#include "segregation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/species.h"

namespace drumseg::analysis {

SegregationIndices segregation_indices(const std::vector<int>& species, const std::vector<double>& x,
                                       const std::vector<double>& z, const std::vector<double>& radius,
                                       const SegregationGeometry& g) {
  const size_t n = species.size();
  if (x.size() != n || z.size() != n || radius.size() != n)
    throw std::invalid_argument("segregation_indices: species, x, z and radius differ in length");
  if (!(g.drum_radius > 0) || !(g.axis_half_width > 0) || !(g.lobe_outer > g.axis_half_width) || !(g.wall_band >= 0))
    throw std::invalid_argument("segregation_indices: need R > 0 and 0 < axis_half_width < lobe_outer");
  SegregationIndices out;
  if (n == 0) return out;
  const double R = g.drum_radius;
  double sx = 0, sz = 0, szz = 0;
  double zs[2] = {0, 0};
  long count[2] = {0, 0};
  for (size_t i = 0; i < n; ++i) {
    const int s = species[i] == sim::kHeavy ? sim::kHeavy : sim::kLight;  // [sim::kLight], [sim::kHeavy]
    sx += x[i];
    sz += z[i];
    szz += z[i] * z[i];
    zs[s] += z[i];
    ++count[s];
  }
  const double N = static_cast<double>(n);
  const double xc = sx / N, zc = sz / N;
  const double var_z = std::max(0.0, szz / N - zc * zc);
  if (count[0] == 0 || count[1] == 0) return out;
  const double sigma = std::sqrt(var_z);
  if (sigma > 0)
    out.vertical = std::clamp((zs[0] / count[0] - zs[1] / count[1]) / (std::sqrt(3.0) * sigma), -1.0, 1.0);

  const double a = g.axis_half_width * R, b = g.lobe_outer * R;
  double r2[2] = {0, 0};
  // Heavy and total counts in: axis column, left lobe, right lobe.
  long heavy_in[3] = {0, 0, 0}, all_in[3] = {0, 0, 0};
  for (size_t i = 0; i < n; ++i) {
    const int s = species[i] == sim::kHeavy ? sim::kHeavy : sim::kLight;  // [sim::kLight], [sim::kHeavy]
    const double dx = x[i] - xc, dz = z[i] - zc;
    r2[s] += dx * dx + dz * dz;
    const double ax = std::abs(x[i]);
    if (ax > b) continue;
    const double wz = z[i] - R;
    const double inner = R - g.wall_band * 2.0 * radius[i];
    if (inner <= 0 || x[i] * x[i] + wz * wz > inner * inner) continue;
    const int region = ax < a ? 0 : (x[i] < 0 ? 1 : 2);
    heavy_in[region] += s;
    ++all_in[region];
  }
  const double ml = r2[0] / count[0], mh = r2[1] / count[1];
  if (ml + mh > 0) out.radial = (ml - mh) / (ml + mh);

  if (all_in[0] > 0 && all_in[1] > 0 && all_in[2] > 0) {
    const double c_axis = static_cast<double>(heavy_in[0]) / all_in[0];
    const double c_left = static_cast<double>(heavy_in[1]) / all_in[1];
    const double c_right = static_cast<double>(heavy_in[2]) / all_in[2];
    const double c_lobes = static_cast<double>(heavy_in[1] + heavy_in[2]) / (all_in[1] + all_in[2]);
    out.eye_symmetry = c_left + c_right > 0 ? 1.0 - std::abs(c_left - c_right) / (c_left + c_right) : 0.0;
    if (c_lobes + c_axis > 0) out.eyes = out.eye_symmetry * (c_lobes - c_axis) / (c_lobes + c_axis);
  }
  return out;
}

}  // namespace drumseg::analysis
