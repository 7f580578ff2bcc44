#include "shipped_states.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <tuple>

#include "sim/checkpoint.h"
#include "sim/trajectory_reader.h"

namespace drumseg::app {

namespace fs = std::filesystem;

namespace {

double number_or(const std::map<std::string, std::string>& kv, const std::string& key, double fallback) {
  const auto it = kv.find(key);
  if (it == kv.end()) return fallback;
  try {
    return std::stod(it->second);
  } catch (const std::exception&) {
    return fallback;
  }
}

std::string text_or(const std::map<std::string, std::string>& kv, const std::string& key) {
  const auto it = kv.find(key);
  return it == kv.end() ? std::string() : it->second;
}

void add_states_in(const fs::path& dir, std::vector<ShippedState>& out) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.is_regular_file() && e.path().extension() == ".h5") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    try {
      ShippedState s;
      s.path = f.string();
      s.time = sim::checkpoint_time(s.path);
      const auto kv = sim::read_parameters(s.path);
      s.run = text_or(kv, "case.name");
      s.made_by = text_or(kv, "state.made_by");
      s.nominal_Phi = number_or(kv, "case.nominal_Phi", -1);
      s.target_fill = number_or(kv, "case.target_Phi", -1) > 0;
      s.seed = std::lround(number_or(kv, "run.seed", 0));
      s.run_duration = number_or(kv, "run.duration", 0);
      s.grains = std::lround(number_or(kv, "light.count", 0) + number_or(kv, "heavy.count", 0));
      out.push_back(std::move(s));
    } catch (const std::exception&) {
      // not a drumseg file with a checkpoint: not a state
    }
  }
}

}  // namespace

std::vector<ShippedState> find_shipped_states(const std::string& dir) {
  std::vector<ShippedState> states;
  add_states_in(dir, states);
  add_states_in(fs::path(dir) / "in_progress", states);
  return states;
}

const ShippedState* state_for_case(const analysis::PaperCase& c, const std::vector<ShippedState>& states) {
  const ShippedState* best = nullptr;
  // Smaller is better: complete, paper's Phi, low seed, late time.
  auto rank = [](const ShippedState& s) { return std::make_tuple(!s.complete(), !s.target_fill, s.seed, -s.time); };
  for (const auto& s : states) {
    if (std::abs(s.nominal_Phi - c.Phi) > 0.005) continue;
    if (!best || rank(s) < rank(*best)) best = &s;
  }
  return best;
}

}  // namespace drumseg::app
