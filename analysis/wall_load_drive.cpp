#include "wall_load_drive.h"

#include <cmath>

namespace drumseg::analysis {

std::optional<theory::WallLoadMap> right_half_load_map(const WallForceMap& map, double mean_mass) {
  if (map.rows == 0 || map.theta_bins % 2 != 0) return std::nullopt;
  const int half = map.theta_bins / 2;  // bins [half, theta_bins) cover theta in [0, pi)
  theory::WallLoadMap load{half, map.phase_bins,
                           std::vector<double>(static_cast<size_t>(half) * map.phase_bins, 0.0)};
  for (int k = 0; k < half; ++k) {
    const size_t i = static_cast<size_t>(half + k);
    const bool weighed = i < map.theta_count.size() && map.theta_count[i] > 0 && map.theta_mass[i] > 0;
    const double m = weighed ? map.theta_mass[i] / static_cast<double>(map.theta_count[i]) : mean_mass;
    for (int p = 0; p < map.phase_bins; ++p) {
      const double fn = map.mean_fn(half + k, p);
      load.load[static_cast<size_t>(p) * half + k] = std::isfinite(fn) && m > 0 ? fn / (m * map.g) : 0.0;
    }
  }
  return load;
}

std::optional<WallLoadDrive> wall_load_drive(const WallForceMap& map, double phi, double mu, double mean_mass) {
  std::optional<theory::WallLoadMap> load = right_half_load_map(map, mean_mass);
  if (!load) return std::nullopt;
  WallLoadDrive d;
  d.phi = phi;
  d.mu = mu;
  d.terms = theory::measured_load_drive_over_mg(*load, phi, mu);
  d.whole_period = theory::measured_load_drive_over_mg(*load, phi, mu, theory::DrivePhases::whole_period);
  d.zero_crossings = theory::measured_load_zero_crossings(*load, mu, 512);
  d.load = std::move(*load);
  return d;
}

}  // namespace drumseg::analysis
