// Numbers in report.json: NaN as null, an infinite standard error (fewer
// than 2 blocks) as the string "inf"; read back the same way.
#pragma once

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>

namespace drumseg::report {

inline nlohmann::ordered_json json_number(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}
inline nlohmann::ordered_json json_se(double v) {
  return std::isinf(v) && v > 0 ? nlohmann::ordered_json("inf") : json_number(v);
}
// j[key] as a number: NaN when absent or null, +inf for "inf".
inline double number_of(const nlohmann::json& j, const char* key) {
  if (!j.contains(key) || j[key].is_null()) return std::numeric_limits<double>::quiet_NaN();
  if (j[key].is_string())
    return j[key].get<std::string>() == "inf" ? std::numeric_limits<double>::infinity()
                                              : std::numeric_limits<double>::quiet_NaN();
  return j[key].get<double>();
}

}  // namespace drumseg::report
