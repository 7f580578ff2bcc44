// Stroboscopic pairs of frames (flow_rate.h's transport, flow_field.h): a
// frame's partner is the newest kept earlier frame at the same phase within
// phase_tolerance (circularly), at least min_elapsed_periods periods older
// and a multiple of period_multiple periods older (the bed's flight doubles
// its period: flow_rate.h says why 2).
#pragma once

#include <algorithm>
#include <cmath>
#include <deque>
#include <numbers>

namespace drumseg::analysis {

struct StroboscopicOptions {
  double phase_tolerance = 0.05;     // [rad]
  int history = 256;                 // frames kept as candidate partners
  double min_elapsed_periods = 1.5;  // partner at least this many periods older
  int period_multiple = 2;           // and a multiple of this many periods older (1: any)
};

// Throws std::invalid_argument for a frequency <= 0 or options out of range
// (phase_tolerance <= 0, history < 1, min_elapsed_periods < 0,
// period_multiple < 1); `who` names the caller in the message.
void validate_stroboscopic(double frequency, const StroboscopicOptions& options, const char* who);

// The partner of a frame at (time, phase) among `kept` (oldest first; each
// with members time and phase), or nullptr.
template <class Kept>
const Kept* stroboscopic_partner(const std::deque<Kept>& kept, double time, double phase, double frequency,
                                 const StroboscopicOptions& o) {
  const double two_pi = 2.0 * std::numbers::pi;
  const double min_dt = o.min_elapsed_periods / frequency;
  for (auto it = kept.rbegin(); it != kept.rend(); ++it) {
    if (time - it->time < min_dt || time - it->time <= 0) continue;
    double d = std::fmod(std::abs(phase - it->phase), two_pi);
    d = std::min(d, two_pi - d);
    const long periods = std::lround((time - it->time) * frequency);
    if (d <= o.phase_tolerance && periods % o.period_multiple == 0) return &*it;
  }
  return nullptr;
}

// A slot for the newest frame at the back of `kept`: the oldest one's,
// recycled (its vectors keep their memory), once `history` are kept.
template <class Kept>
Kept& next_kept(std::deque<Kept>& kept, int history) {
  if (static_cast<int>(kept.size()) >= history) {
    Kept k = std::move(kept.front());
    kept.pop_front();
    kept.push_back(std::move(k));
  } else {
    kept.emplace_back();
  }
  return kept.back();
}

}  // namespace drumseg::analysis
