#include "paper_cases.h"

#include <cmath>
#include <cstdio>

namespace drumseg::app {

std::string case_name(double phi, double mu) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "phi%03ld_mu%03ld", std::lround(phi * 100), std::lround(mu * 100));
  return buf;
}

sim::SimConfig paper_case_config(const analysis::PaperCase& c, double mu, const sim::SimConfig& base) {
  sim::SimConfig s = base;
  s.name = case_name(c.Phi, mu);
  s.nominal_Phi = c.Phi;
  s.light.count = c.n_light;
  s.heavy.count = c.n_heavy;
  s.friction = mu;
  s.wall_friction = -1.0;
  return s;
}

}  // namespace drumseg::app
