#include "flow_field.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "blocking.h"

namespace drumseg::analysis {

FlowFieldAverage::FlowFieldAverage(std::vector<bool> heavy, double drum_radius, double frequency, double cell,
                                   const StroboscopicOptions& options)
    : heavy_(std::move(heavy)), radius_(drum_radius), frequency_(frequency), cell_(cell), options_(options) {
  if (!(drum_radius > 0)) throw std::invalid_argument("flow field: the drum radius must be > 0 m");
  if (!(cell > 0) || !(cell <= drum_radius))
    throw std::invalid_argument("flow field: the cell must be in (0, R] (R = drum radius)");
  validate_stroboscopic(frequency, options, "flow field");
  n_ = static_cast<int>(std::ceil(2 * drum_radius / cell - 1e-9));
  for (int s = 0; s < 2; ++s)
    for (auto* v : {&sum_ux_[s], &sum_uz_[s], &count_[s]}) v->assign(static_cast<size_t>(n_) * n_, 0.0);
}

void FlowFieldAverage::add(const io::Frame& fr) {
  const size_t n = fr.size();
  if (n != heavy_.size()) throw std::invalid_argument("flow field: a frame of another grain count");
  if (const Kept* a = stroboscopic_partner(kept_, fr.time, fr.phase, frequency_, options_)) {
    const double inv_dt = 1.0 / (fr.time - a->time);
    // Per half: sums for the centroid and the rigid-rotation fit, about the
    // origin first (sum r x u and sum |r|^2 shift to the centroid below).
    double m[2] = {0, 0}, sx[2] = {0, 0}, sz[2] = {0, 0}, sux[2] = {0, 0}, suz[2] = {0, 0};
    double cross[2] = {0, 0}, r2[2] = {0, 0};
    for (size_t i = 0; i < n; ++i) {
      const double x = 0.5 * (fr.x[i] + a->x[i]), z = 0.5 * (fr.z[i] + a->z[i]);
      const double ux = (fr.x[i] - a->x[i]) * inv_dt, uz = (fr.z[i] - a->z[i]) * inv_dt;
      const int h = x < 0 ? 0 : 1;
      m[h] += 1;
      sx[h] += x;
      sz[h] += z;
      sux[h] += ux;
      suz[h] += uz;
      cross[h] += x * uz - z * ux;
      r2[h] += x * x + z * z;
      const int ix = static_cast<int>(std::floor((x + radius_) / cell_));
      const int iz = static_cast<int>(std::floor(z / cell_));
      if (ix < 0 || ix >= n_ || iz < 0 || iz >= n_) continue;
      const size_t c = static_cast<size_t>(iz) * n_ + ix;
      const int s = heavy_[i] ? 1 : 0;
      sum_ux_[s][c] += ux;
      sum_uz_[s][c] += uz;
      count_[s][c] += 1;
    }
    for (int h = 0; h < 2; ++h) {
      double omega = 0.0;
      if (m[h] > 1) {
        const double cx = sx[h] / m[h], cz = sz[h] / m[h];
        // sum (r - c) x u = sum r x u - c x sum u; sum |r - c|^2 = sum |r|^2 - m |c|^2
        const double c_cross = cross[h] - (cx * suz[h] - cz * sux[h]);
        const double c_r2 = r2[h] - m[h] * (cx * cx + cz * cz);
        if (c_r2 > 0) omega = c_cross / c_r2;
      }
      omega_[h].push_back(omega);
    }
    times_.push_back(fr.time);
  }
  Kept& k = next_kept(kept_, options_.history);
  k.time = fr.time;
  k.phase = fr.phase;
  k.x.assign(fr.x.begin(), fr.x.end());
  k.z.assign(fr.z.begin(), fr.z.end());
}

FlowField FlowFieldAverage::result(double k, int min_blocks) const {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  FlowField f;
  f.nx = f.nz = n_;
  f.cell = cell_;
  f.x0 = -radius_;
  f.z0 = 0.0;
  f.pairs = static_cast<long>(times_.size());
  const size_t cells = static_cast<size_t>(n_) * n_;
  for (auto* v : {&f.ux, &f.uz, &f.ux_heavy, &f.uz_heavy, &f.ux_light, &f.uz_light, &f.heavy_share})
    v->assign(cells, kNaN);
  f.grains.assign(cells, 0.0);
  const auto ratio = [](double s, double c) { return c > 0 ? s / c : std::numeric_limits<double>::quiet_NaN(); };
  for (size_t c = 0; c < cells; ++c) {
    const double nl = count_[0][c], nh = count_[1][c], all = nl + nh;
    f.ux[c] = ratio(sum_ux_[0][c] + sum_ux_[1][c], all);
    f.uz[c] = ratio(sum_uz_[0][c] + sum_uz_[1][c], all);
    f.ux_light[c] = ratio(sum_ux_[0][c], nl);
    f.uz_light[c] = ratio(sum_uz_[0][c], nl);
    f.ux_heavy[c] = ratio(sum_ux_[1][c], nh);
    f.uz_heavy[c] = ratio(sum_uz_[1][c], nh);
    f.heavy_share[c] = ratio(nh, all);
    if (f.pairs > 0) f.grains[c] = all / static_cast<double>(f.pairs);
  }
  HalfRotation half[2];
  BlockingOptions o;
  o.min_blocks = min_blocks;
  if (times_.size() > 1 && times_.back() > times_.front())
    o.spacing = (times_.back() - times_.front()) / static_cast<double>(times_.size() - 1);
  for (int h = 0; h < 2 && f.pairs > 0; ++h) {
    double sum = 0;
    for (const double w : omega_[h]) sum += w;
    half[h].omega = sum / static_cast<double>(f.pairs);
    const BlockingError e = blocking_error(omega_[h], o);
    half[h].std_error = e.std_error;
    half[h].claim = significance_claim(half[h].omega, e.std_error, e.window_too_short, k);
  }
  f.rolls = rolls_of(half[0], half[1], k);
  return f;
}

FlowFieldRolls rolls_of(const HalfRotation& left, const HalfRotation& right, double k) {
  FlowFieldRolls r;
  r.left = left;
  r.right = right;
  r.sense = "none";
  const auto seen = [](double omega) { return omega > 0 ? "ccw" : "cw"; };
  if (left.turns() && right.turns()) {
    if (left.omega * right.omega < 0) {
      r.count = 2;
      r.mirrored = true;
      r.sense = seen(right.omega);
      const double asymmetry = left.omega + right.omega;
      const double mean_rate = 0.5 * (std::abs(left.omega) + std::abs(right.omega));
      r.symmetric = std::abs(asymmetry) < std::max(k * std::hypot(left.std_error, right.std_error), kRollSymmetry * mean_rate);
    } else {
      r.count = 1;
      r.sense = seen(right.omega);
    }
  } else if (left.turns() || right.turns()) {
    r.count = 1;
    r.sense = seen(left.turns() ? -left.omega : right.omega);  // the left half mirrored
  } else if (left.claim == SignificanceClaim::window_too_short || right.claim == SignificanceClaim::window_too_short) {
    r.sense = "undecided";
  }
  return r;
}

}  // namespace drumseg::analysis
