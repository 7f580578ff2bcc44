#include "wall_forces.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace drumseg::analysis {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kPi = std::numbers::pi;

int bin_of(double value, double lo, double width, int bins) {
  int k = static_cast<int>(std::floor((value - lo) / width));
  if (k < 0) k = 0;
  if (k >= bins) k = bins - 1;
  return k;
}
}  // namespace

double WallForceMap::mean_fn(int i, int j) const {
  const size_t k = static_cast<size_t>(i * phase_bins + j);
  return count[k] ? sum_fn[k] / static_cast<double>(count[k]) : kNaN;
}
double WallForceMap::mean_ftau(int i, int j) const {
  const size_t k = static_cast<size_t>(i * phase_bins + j);
  return count[k] ? sum_ftau[k] / static_cast<double>(count[k]) : kNaN;
}
double WallForceMap::theta_centre(int i) const { return -kPi + (i + 0.5) * 2.0 * kPi / theta_bins; }
double WallForceMap::phase_centre(int j) const { return (j + 0.5) * 2.0 * kPi / phase_bins; }

WallForceMap make_wall_force_map(int theta_bins, int phase_bins, double frequency) {
  if (theta_bins < 1 || theta_bins > 10000 || phase_bins < 1 || phase_bins > 10000 || !(frequency > 0))
    throw std::invalid_argument("wall-force map: theta and phase bins must be in [1, 10000] and frequency > 0");
  WallForceMap m;
  m.theta_bins = theta_bins;
  m.phase_bins = phase_bins;
  m.frequency = frequency;
  const size_t cells = static_cast<size_t>(theta_bins) * static_cast<size_t>(phase_bins);
  m.sum_fn.assign(cells, 0.0);
  m.sum_ftau.assign(cells, 0.0);
  m.count.assign(cells, 0);
  m.theta_ftau.assign(static_cast<size_t>(theta_bins), 0.0);
  m.theta_ftau_over_mg.assign(static_cast<size_t>(theta_bins), 0.0);
  m.theta_mass.assign(static_cast<size_t>(theta_bins), 0.0);
  m.theta_count.assign(static_cast<size_t>(theta_bins), 0);
  return m;
}

void accumulate_wall_contacts(WallForceMap& m, const io::WallContactBlock& b, double t_from, double t_to,
                              const std::vector<double>& mass, double g) {
  if (!(g > 0)) throw std::invalid_argument("accumulate_wall_contacts: g must be > 0");
  m.g = g;
  const double wt = 2.0 * kPi / m.theta_bins, wp = 2.0 * kPi / m.phase_bins;
  for (size_t r = 0; r < b.size(); ++r) {
    const double t = b.time[r];
    if (!(t >= t_from && t <= t_to)) continue;
    if (m.rows == 0 || t != m.t_last) {
      ++m.samples;
      if (m.rows == 0) m.t_first = t;
    }
    m.t_last = t;
    ++m.rows;
    double theta = std::remainder(b.theta[r], 2.0 * kPi);
    if (theta >= kPi) theta -= 2.0 * kPi;
    double psi = std::fmod(b.phase[r], 2.0 * kPi);
    if (psi < 0) psi += 2.0 * kPi;
    const int i = bin_of(theta, -kPi, wt, m.theta_bins);
    const int j = bin_of(psi, 0.0, wp, m.phase_bins);
    const size_t k = static_cast<size_t>(i * m.phase_bins + j);
    m.sum_fn[k] += b.fn[r];
    m.sum_ftau[k] += b.ftau[r];
    ++m.count[k];
    const int grain = b.grain[r];
    if (grain < 0 || static_cast<size_t>(grain) >= mass.size())
      throw std::runtime_error("wall contact row with grain index " + std::to_string(grain) + " out of range [0, " +
                               std::to_string(mass.size()) + ")");
    const double mi = mass[static_cast<size_t>(grain)];
    if (!std::isfinite(mi) || !(mi > 0)) continue;
    const size_t ti = static_cast<size_t>(i);
    m.theta_ftau[ti] += b.ftau[r];
    m.theta_ftau_over_mg[ti] += b.ftau[r] / (mi * g);
    m.theta_mass[ti] += mi;
    ++m.theta_count[ti];
  }
}

WallDriveProfile wall_drive_profile(const WallForceMap& m) {
  WallDriveProfile d;
  for (int i = 0; i < m.theta_bins; ++i) {
    const double c = m.theta_centre(i);
    if (c < 0) continue;
    const size_t ti = static_cast<size_t>(i);
    const long rows = m.theta_count[ti];
    d.theta.push_back(c);
    d.rows.push_back(rows);
    if (rows == 0 || m.samples == 0) {
      d.total_over_mg.push_back(0.0);
      d.per_contact_over_mg.push_back(kNaN);
      continue;
    }
    const double mean_mass = m.theta_mass[ti] / static_cast<double>(rows);
    d.total_over_mg.push_back(m.theta_ftau[ti] / static_cast<double>(m.samples) / (mean_mass * m.g));
    d.per_contact_over_mg.push_back(m.theta_ftau_over_mg[ti] / static_cast<double>(rows));
    d.right_half_total_over_mg += d.total_over_mg.back();
  }
  return d;
}

}  // namespace drumseg::analysis
