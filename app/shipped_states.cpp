#include "shipped_states.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <tuple>

#include "sim/checkpoint.h"
#include "sim/trajectory_reader.h"
#include "sim/trajectory_layout.h"

namespace drumseg::app {

namespace key = sim::layout::provenance;

namespace fs = std::filesystem;

namespace {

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
      const sim::SimConfig c = sim::read_config(s.path);
      s.run = c.name;
      const auto kv = sim::read_parameters(s.path);
      if (const auto it = kv.find(key::kMadeBy); it != kv.end()) s.made_by = it->second;
      s.nominal_Phi = c.nominal_Phi;
      s.target_fill = c.target_Phi > 0;
      s.seed = static_cast<long>(c.seed);
      s.run_duration = c.duration;
      s.grains = c.total_grains();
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
    const analysis::PaperCase* near = analysis::paper_case_near(s.nominal_Phi);  // within kPaperCaseTolerance
    if (!near || near->letter != c.letter) continue;
    if (!best || rank(s) < rank(*best)) best = &s;
  }
  return best;
}

}  // namespace drumseg::app
