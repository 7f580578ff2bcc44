#include "plate_view.h"

#include <algorithm>

namespace drumseg::report {

plots::Snapshot front_plate_view(const std::string& title, const std::vector<double>& x, const std::vector<double>& y,
                                 const std::vector<double>& z, const std::vector<bool>& heavy,
                                 const std::vector<double>& radius) {
  plots::Snapshot s;
  s.title = title;
  double r_max = 0.0;
  for (const double r : radius) r_max = std::max(r_max, r);
  for (size_t k = 0; k < x.size() && k < y.size() && k < z.size() && k < heavy.size() && k < radius.size(); ++k) {
    if (y[k] - radius[k] > 2.0 * r_max) continue;
    s.x.push_back(x[k]);
    s.z.push_back(z[k]);
    s.heavy.push_back(heavy[k]);
    s.radius.push_back(radius[k]);
  }
  return s;
}

}  // namespace drumseg::report
