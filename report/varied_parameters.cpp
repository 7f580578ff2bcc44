#include "varied_parameters.h"

#include <set>

#include "io/run_metadata.h"

namespace drumseg::report {

namespace provenance = io::provenance;

namespace {
bool describes_the_run_not_the_physics(const std::string& key) {
  static const std::set<std::string> kOf = {"case.name",
                                            provenance::kWallSeconds,
                                            provenance::kParticleStepsPerSecond,
                                            provenance::kLoopWallSeconds,
                                            provenance::kLoopParticleSteps,
                                            provenance::kThreads};
  if (key == "fill.method") return false;  // how the bed was made is physics; the other fill.* report how it went
  for (const char* prefix : {"fill.", "state.", "reader."})
    if (key.rfind(prefix, 0) == 0) return true;
  return kOf.count(key) > 0;
}
}  // namespace

std::vector<std::string> varied_keys(const std::vector<std::map<std::string, std::string>>& parameters) {
  std::set<std::string> keys;
  for (const auto& p : parameters)
    for (const auto& kv : p) keys.insert(kv.first);
  std::vector<std::string> out;
  for (const auto& key : keys) {
    if (describes_the_run_not_the_physics(key)) continue;
    std::set<std::string> values;
    for (const auto& p : parameters) {
      const auto it = p.find(key);
      values.insert(it == p.end() ? "" : it->second);
    }
    if (values.size() > 1) out.push_back(key);
  }
  return out;
}

}  // namespace drumseg::report
