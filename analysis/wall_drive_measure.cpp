#include "wall_drive_measure.h"

#include "blocking.h"
#include "significance.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace drumseg::analysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kPi = std::numbers::pi;

// Per phase bin means per sampled step of a set of blocks, and the two
// terms in Eq. 4's normalisation.
struct Terms {
  std::vector<double> friction, gravity;  // phi x per-step sum / mean contacts per step (NaN: not sampled)
  double steps = 0, contacts = 0, mean_contacts = kNaN;
  int sampled = 0;
  double mean_friction = kNaN, mean_gravity = kNaN;
};

Terms terms_of(const std::vector<const sim::WallDriveBlock*>& blocks, int np, double phi) {
  std::vector<double> S(np, 0.0), n(np, 0.0), F(np, 0.0), G(np, 0.0);
  for (const auto* b : blocks)
    for (int p = 0; p < np; ++p) {
      S[p] += b->steps[p];
      n[p] += b->contacts[p];
      F[p] += b->friction[p];
      G[p] += b->gravity[p];
    }
  Terms t;
  t.friction.assign(np, kNaN);
  t.gravity.assign(np, kNaN);
  double sum_c = 0;
  for (int p = 0; p < np; ++p) {
    t.steps += S[p];
    t.contacts += n[p];
    if (S[p] > 0) {
      ++t.sampled;
      sum_c += n[p] / S[p];
    }
  }
  if (t.sampled == 0) return t;
  t.mean_contacts = sum_c / t.sampled;
  if (!(t.mean_contacts > 0)) return t;
  double sf = 0, sg = 0;
  for (int p = 0; p < np; ++p) {
    if (!(S[p] > 0)) continue;
    t.friction[p] = phi * F[p] / S[p] / t.mean_contacts;
    t.gravity[p] = phi * G[p] / S[p] / t.mean_contacts;
    sf += t.friction[p];
    sg += t.gravity[p];
  }
  t.mean_friction = sf / t.sampled;
  t.mean_gravity = sg / t.sampled;
  return t;
}

// Fraction of the phase interval [a, b] (within [0, 2 pi]) where the drum
// moves up, cos psi > 0: psi in [0, pi/2) or (3 pi/2, 2 pi].
double rise_fraction(double a, double b) {
  auto overlap = [&](double lo, double hi) { return std::max(0.0, std::min(b, hi) - std::max(a, lo)); };
  return (overlap(0.0, kPi / 2) + overlap(1.5 * kPi, 2 * kPi)) / (b - a);
}

BlockingError scan(const std::vector<double>& v, double block_time) {
  BlockingOptions o;
  if (block_time > 0) o.spacing = block_time;
  return blocking_error(v, o);
}

}  // namespace

WallDriveRecord::WallDriveRecord(int phase_bins, double block_time, double g) : acc_(phase_bins, block_time, g) {}

void WallDriveRecord::flush(const std::vector<double>& mass) {
  if (!pending_) return;
  for (const auto& c : step_)
    if (c.grain < 0 || static_cast<size_t>(c.grain) >= mass.size())
      throw std::runtime_error("wall contact row with grain index " + std::to_string(c.grain) + " out of range [0, " +
                               std::to_string(mass.size()) + ")");
  acc_.add(time_, phase_, step_, mass);
  step_.clear();
  pending_ = false;
}

void WallDriveRecord::add(const io::WallContactBlock& rows, double t_from, double t_to, const std::vector<double>& mass) {
  for (size_t r = 0; r < rows.size(); ++r) {
    const double t = rows.time[r];
    if (!(t >= t_from && t <= t_to)) continue;
    if (pending_ && t != time_) flush(mass);
    if (!pending_) {
      pending_ = true;
      time_ = t;
      phase_ = std::fmod(rows.phase[r], 2 * kPi);
      if (phase_ < 0) phase_ += 2 * kPi;
    }
    double theta = std::remainder(rows.theta[r], 2 * kPi);
    if (theta >= kPi) theta -= 2 * kPi;
    step_.push_back({rows.grain[r], theta, rows.fn[r], rows.ftau[r]});
  }
  // The last step stays open: the next block of rows may hold more of it.
}

WallDriveSeries WallDriveRecord::finish(const std::vector<double>& mass) {
  flush(mass);
  WallDriveSeries s;
  s.phase_bins = acc_.phase_bins();
  s.block_time = acc_.block_time();
  s.g = acc_.g();
  s.source = "wall contacts";
  s.blocks = acc_.blocks();
  return s;
}

WallDriveMeasure measure_wall_drive(const WallDriveSeries& series, double phi, double mu, double gamma, double t_from,
                                    double t_to) {
  WallDriveMeasure m;
  m.phi = phi;
  m.mu = mu;
  m.gamma = gamma;
  m.source = series.source;
  m.phase_bins = series.phase_bins;
  if (std::isfinite(phi)) {
    m.eq4 = theory::drive_terms_over_mg(phi, mu, gamma);
  } else {
    m.eq4 = {kNaN, kNaN, kNaN};
  }
  const int np = series.phase_bins;
  std::vector<const sim::WallDriveBlock*> used;
  for (const auto& b : series.blocks) {
    if (b.t_start < t_from || b.t_end > t_to) continue;
    if (b.steps.size() != static_cast<size_t>(np) || b.contacts.size() != static_cast<size_t>(np) ||
        b.friction.size() != static_cast<size_t>(np) || b.gravity.size() != static_cast<size_t>(np))
      throw std::invalid_argument("wall-drive block with " + std::to_string(b.steps.size()) +
                                  " phase bins; the series has " + std::to_string(np));
    used.push_back(&b);
  }
  m.blocks = static_cast<long>(used.size());
  m.phase_centre.resize(np);
  for (int p = 0; p < np; ++p) m.phase_centre[p] = (p + 0.5) * 2 * kPi / np;
  m.phase_friction.assign(np, kNaN);
  m.phase_gravity.assign(np, kNaN);
  if (used.empty()) return m;
  m.t_first = used.front()->t_start;
  m.t_last = used.back()->t_end;

  const Terms all = terms_of(used, np, phi);
  m.steps = all.steps;
  m.contacts = all.contacts;
  m.phase_bins_sampled = all.sampled;
  m.mean_contacts = all.mean_contacts;
  m.friction.value = all.mean_friction;
  m.gravity.value = all.mean_gravity;
  m.total.value = m.friction.value + m.gravity.value;
  m.phase_friction = all.friction;
  m.phase_gravity = all.gravity;
  if (all.sampled > 0 && std::isfinite(m.friction.value)) {
    double fr = 0, fd = 0, gr = 0, gd = 0;
    for (int p = 0; p < np; ++p) {
      if (std::isnan(all.friction[p])) continue;
      const double up = rise_fraction(p * 2 * kPi / np, (p + 1) * 2 * kPi / np);
      fr += up * all.friction[p];
      fd += (1 - up) * all.friction[p];
      gr += up * all.gravity[p];
      gd += (1 - up) * all.gravity[p];
    }
    m.friction_rise = fr / all.sampled;
    m.friction_descent = fd / all.sampled;
    m.gravity_rise = gr / all.sampled;
    m.gravity_descent = gd / all.sampled;
  }

  std::vector<double> f, g, t;
  for (const auto* b : used) {
    const Terms one = terms_of({b}, np, phi);
    if (!std::isfinite(one.mean_friction)) continue;
    f.push_back(one.mean_friction);
    g.push_back(one.mean_gravity);
    t.push_back(one.mean_friction + one.mean_gravity);
  }
  m.friction.std_error = scan(f, series.block_time).std_error;
  m.gravity.std_error = scan(g, series.block_time).std_error;
  m.total = with_error(m.total.value, scan(t, series.block_time));
  return m;
}

DriveVerdict wall_drive_verdict(const WallDriveMeasure& m, double significance) {
  const SignificanceClaim claim = significance_claim(m.total.value, m.total.std_error, m.total.window_too_short, significance);
  if (claim == SignificanceClaim::window_too_short) return DriveVerdict::window_too_short;
  const theory::Direction eq4 = eq4_drive_direction(m);
  if (claim != SignificanceClaim::significant || eq4 == theory::Direction::none) return DriveVerdict::undecided;
  return measured_drive_direction(m) == eq4 ? DriveVerdict::agree : DriveVerdict::disagree;
}

theory::Direction measured_drive_direction(const WallDriveMeasure& m) {
  return std::isfinite(m.total.value) ? theory::direction_of(m.total.value) : theory::Direction::none;
}

theory::Direction eq4_drive_direction(const WallDriveMeasure& m) {
  return std::isfinite(m.eq4.total()) ? theory::direction_of(m.eq4.total()) : theory::Direction::none;
}

const char* to_string(DriveVerdict v) {
  switch (v) {
    case DriveVerdict::agree: return "agree";
    case DriveVerdict::disagree: return "disagree";
    case DriveVerdict::undecided: return "undecided";
    case DriveVerdict::window_too_short: return "window too short";
  }
  return "";
}

std::optional<DriveVerdict> drive_verdict_from(const std::string& text) {
  for (const DriveVerdict v :
       {DriveVerdict::agree, DriveVerdict::disagree, DriveVerdict::undecided, DriveVerdict::window_too_short})
    if (text == to_string(v)) return v;
  return std::nullopt;
}

}  // namespace drumseg::analysis
