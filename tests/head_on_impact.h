// A head-on impact at speed v of a grain (species s, radius r) on a
// partner: another grain (species t, radius rt) moving against it at half
// the speed each, or, with rt = 0, the front plate. Gravity and friction
// off; the contact's duration (crossings of zero gap, interpolated within
// the step) and its restitution (speed out / speed in). Shared by the time
// step's test and bench/time_step_scan.
#pragma once

#include <cmath>

#include "sim/simulation.h"

namespace drumseg::sim {

struct Impact {
  double contact_time, restitution;
};

inline Impact head_on_impact(const SimConfig& base, Species s, double r, Species t, double rt, double v) {
  SimConfig c = base;
  c.g = 0.0;
  c.friction = c.wall_friction = c.plate_friction = 0.0;
  Simulation sim(c);
  const double y0 = 0.01, gap0 = 1e-4;
  sim.add_grains(s, {Vec3(0, y0, 0.05)}, {r}, {Vec3(0, rt > 0 ? 0.5 * v : -v, 0)});
  if (rt > 0) {
    sim.add_grains(t, {Vec3(0, y0 + r + rt + gap0, 0.05)}, {rt}, {Vec3(0, -0.5 * v, 0)});
  } else {  // start just off the plate
    DynamicState st = sim.save();
    st.x[0].y() = r + gap0;
    sim.restore(st);
  }
  auto gap = [&] {
    return rt > 0 ? (sim.positions()[1] - sim.positions()[0]).norm() - r - rt : sim.positions()[0].y() - r;
  };
  double prev = gap(), t_in = -1, t_out = -1;
  for (int k = 0; k < 100000 && t_out < 0; ++k) {
    sim.step();
    const double g = gap(), time = sim.time() - c.dt * g / (g - prev);
    if (prev > 0 && g <= 0) t_in = time;
    if (prev <= 0 && g > 0) t_out = time;
    prev = g;
  }
  const double v_out = rt > 0 ? sim.velocities()[0].y() - sim.velocities()[1].y() : sim.velocities()[0].y();
  return {t_out - t_in, std::abs(v_out) / v};
}

}  // namespace drumseg::sim
