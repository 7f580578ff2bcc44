// Steady-state detector on time series such as the mass centres z̄_h, z̄_l:
// when may averaging start?
//
// A window [t, t + W] shows "no drift beyond noise" when, for every series,
// the means of its two halves differ by at most `tolerance` combined
// standard errors, each standard error from `blocks` block means of its half
// (so that correlated noise, like the bed's bounce, is not mistaken for
// independent samples; their variance from successive differences, so that a
// trend inside a half does not widen its own error bar), plus `floor`
// (absolute, in the series' units).
// The steady time is the earliest window start t such that this window and
// every later one (starts spaced by W/4, the last one ending at the end of
// the series) show no drift.
#pragma once

#include <vector>

namespace drumseg::analysis {

struct SteadyStateOptions {
  double window = 10.0;    // W [s]
  double tolerance = 4.0;  // combined standard errors
  int blocks = 10;         // per half window
  double floor = 0.0;      // absolute allowance, series units
};

struct SteadyState {
  bool found = false;
  double time = 0.0;   // steady from here [s] (when found)
  double drift = 0.0;  // |difference of half means| / allowed, worst series, in the accepted windows
};

// `t` ascending; every series as long as `t`. Throws std::invalid_argument
// for inconsistent sizes or options; not found when the series are shorter
// than one window.
SteadyState detect_steady_state(const std::vector<double>& t, const std::vector<std::vector<double>>& series,
                                const SteadyStateOptions& options = {});

}  // namespace drumseg::analysis
