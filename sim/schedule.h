// Outputs at whole multiples of a time interval, whatever the time step: the
// step nearest each multiple k * interval (k = 0, 1, ...) is on the
// schedule. A dt that does not divide the interval (run.dt = auto) then
// neither drifts (a fixed count of round(interval / dt) steps would put the
// k-th frame k times its rounding late) nor loses the last frame of a run;
// with an interval of a whole number of steps it is every that many steps.
#pragma once

#include <cmath>

namespace drumseg::sim {

// interval > 0, dt > 0; an interval below dt puts every step on it.
inline bool on_schedule(long step, double interval, double dt) {
  const double k = std::round(static_cast<double>(step) * dt / interval);
  return std::lround(k * interval / dt) == step;
}

}  // namespace drumseg::sim
