#include "state.h"

#include <cmath>

namespace drumseg::sim {

namespace {
bool same(double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(std::abs(a), std::abs(b)); }
}  // namespace

std::string state_mismatch(const SimConfig& state, const SimConfig& run) {
  const auto s = to_key_values(state), r = to_key_values(run);
  for (const char* key : {"light.count", "heavy.count", "light.diameter", "heavy.diameter", "light.diameter_spread",
                          "heavy.diameter_spread", "light.density",
                          "heavy.density", "drum.radius", "drum.thickness"}) {
    const double a = std::stod(s.at(key)), b = std::stod(r.at(key));
    if (!same(a, b))
      return std::string(key) + " = " + r.at(key) + " in the config, " + s.at(key) +
             " in the state (allowed: the state's grains and drum)";
  }
  // The state's grains were made by its fill: a run cannot say otherwise.
  if (s.at("fill.method") != r.at("fill.method"))
    return "fill.method = " + r.at("fill.method") + " in the config, " + s.at("fill.method") +
           " in the state (allowed: the state's grains and drum)";
  return "";
}

SimConfig config_from_state(const SimConfig& state, const SimConfig& given, const std::set<std::string>& given_keys) {
  auto kv = to_key_values(state);
  const auto g = to_key_values(given);
  for (const auto& key : given_keys)
    if (g.count(key)) kv[key] = g.at(key);
  return from_key_values(kv);
}

}  // namespace drumseg::sim
