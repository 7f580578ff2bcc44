#include "wall_slip.h"

#include <cmath>
#include <numbers>

namespace drumseg::analysis {

std::optional<WallSlip> wall_slip(const InSituWallMapRecord& r, double phi, double mu, double mean_mass, double g) {
  const size_t bins = r.count.size();
  if (r.slip_count.size() != bins || r.sum_slip.size() != bins || r.sliding.size() != bins ||
      r.sliding_signed_fn.size() != bins || r.theta_bins % 2 != 0 || r.phase_bins < 1 || !(mean_mass > 0))
    return std::nullopt;
  double counted = 0;
  for (const double c : r.slip_count) counted += c;
  if (!(counted > 0)) return std::nullopt;
  const int half = r.theta_bins / 2, np = r.phase_bins;  // theta bins [half, theta_bins): [0, pi)
  WallSlip w;
  w.phi = phi;
  w.mu = mu;
  w.signed_sliding_load = {half, np, std::vector<double>(static_cast<size_t>(half) * np, 0.0)};
  w.sliding = w.slip = w.signed_sliding_load.load;
  struct Sums {
    double sliding = 0, slip = 0, contacts = 0;
  } parts[4];  // lower rise, lower descent, upper rise, upper descent
  for (int k = 0; k < half; ++k)
    for (int p = 0; p < np; ++p) {
      const size_t from = static_cast<size_t>(half + k) * np + p, to = static_cast<size_t>(p) * half + k;
      const double n = r.slip_count[from];
      if (!(n > 0)) continue;
      w.signed_sliding_load.load[to] = r.sliding_signed_fn[from] / n / (mean_mass * g);
      w.sliding[to] = r.sliding[from] / n;
      w.slip[to] = r.sum_slip[from] / n;
      const bool upper = (k + 0.5) * std::numbers::pi / half > std::numbers::pi / 2;
      const bool rise = std::cos((p + 0.5) * 2 * std::numbers::pi / np) > 0;
      Sums& s = parts[(upper ? 2 : 0) + (rise ? 0 : 1)];
      s.sliding += r.sliding[from];
      s.slip += r.sum_slip[from];
      s.contacts += n;
    }
  WallSlipPart* out[4] = {&w.lower_rise, &w.lower_descent, &w.upper_rise, &w.upper_descent};
  for (int q = 0; q < 4; ++q) {
    out[q]->contacts = parts[q].contacts;
    if (parts[q].contacts > 0) {
      out[q]->sliding = parts[q].sliding / parts[q].contacts;
      out[q]->slip = parts[q].slip / parts[q].contacts;
    }
  }
  w.drive_over_mg = theory::slip_weighted_drive_over_mg(w.signed_sliding_load, phi, mu);
  return w;
}

}  // namespace drumseg::analysis
