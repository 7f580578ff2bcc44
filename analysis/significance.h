// One rule for "significant", used by the classifier (classify.h), analyze's
// summary.json, classify --json, the report and (through those JSON files)
// the scripts in data/. A mean x with standard error se from a blocking scan
// (blocking.h) is
//   window too short  when the scan found no plateau with enough blocks:
//                     no claim either way (the error is a lower bound);
//   significant       when |x| >= k se and x != 0;
//   not significant   otherwise.
// k is ClassifierThresholds::significance (--significance), by default
// kSignificanceThreshold: the one place that number is written.
#pragma once

#include <cmath>
#include <optional>
#include <string>

namespace drumseg::analysis {

inline constexpr double kSignificanceThreshold = 3.0;  // standard errors

enum class SignificanceClaim { significant, not_significant, window_too_short };

inline SignificanceClaim significance_claim(double x, double std_error, bool window_too_short, double k) {
  if (window_too_short) return SignificanceClaim::window_too_short;
  return std::isfinite(x) && x != 0 && std::abs(x) >= k * std_error ? SignificanceClaim::significant
                                                          : SignificanceClaim::not_significant;
}

// "significant", "not significant", "window too short".
inline const char* to_string(SignificanceClaim c) {
  switch (c) {
    case SignificanceClaim::significant: return "significant";
    case SignificanceClaim::not_significant: return "not significant";
    case SignificanceClaim::window_too_short: return "window too short";
  }
  return "";
}

// The inverse of to_string; nothing for another text.
inline std::optional<SignificanceClaim> significance_claim_from(const std::string& text) {
  for (const auto c : {SignificanceClaim::significant, SignificanceClaim::not_significant,
                       SignificanceClaim::window_too_short})
    if (text == to_string(c)) return c;
  return std::nullopt;
}

}  // namespace drumseg::analysis
