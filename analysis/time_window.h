// A run's time span and its averaging window, as summary.json and
// report.json write them ("time_s": first, last, from, to, window_source;
// serialised in json_fields.h).
#pragma once

#include <optional>
#include <string>

namespace drumseg::analysis {

// How the window's start was chosen: given, the steady-state time
// (analyze_file) or the middle of the file (no steady state found, or not
// looked for).
enum class WindowSource { given, steady_state, second_half };
// "given", "steady state", "second half".
const char* to_string(WindowSource w);
// The inverse of to_string; nothing for another text.
std::optional<WindowSource> window_source_from(const std::string& text);

struct TimeWindow {
  double first = 0, last = 0, from = 0, to = 0;  // [s]
  std::optional<WindowSource> source;            // nothing: not written (an older report.json)
};

}  // namespace drumseg::analysis
