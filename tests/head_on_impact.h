// Binary impacts for the time step's test and bench/time_step_scan: a
// config from simulate's options, the bed's contact types with Hertz's time,
// a head-on impact (its duration and restitution) and an oblique one on the
// plate (its rebound, for the tangential mode).
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include <boost/program_options.hpp>

#include "sim/config.h"
#include "sim/contact.h"
#include "sim/simulation.h"

namespace drumseg::sim {

// A config from simulate's options, as the command line finishes it (run.dt = auto resolved).
inline SimConfig config_from_options(const std::vector<std::string>& args) {
  namespace po = boost::program_options;
  SimConfig c;
  po::options_description d = sim_options(c);
  std::vector<const char*> argv{"drumseg"};
  for (const auto& a : args) argv.push_back(a.c_str());
  po::variables_map vm;
  po::store(po::parse_command_line(static_cast<int>(argv.size()), argv.data(), d), vm);
  po::notify(vm);
  finish_options(c, vm);
  return c;
}

struct Impact {
  double contact_time, restitution;
};

// A head-on impact at speed v of a grain (species s, radius r) on a
// partner: another grain (species t, radius rt) moving against it at half
// the speed each, or, with rt = 0, the front plate. Gravity and friction
// off; the contact's duration (crossings of zero gap, interpolated within
// the step) and its restitution (speed out / speed in).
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

// The binary contact types of a bed at one end of its size spreads (end -1:
// each species' smallest grains, +1: its largest): grain pairs and
// grain-plate, each with Hertz's contact time 2.8683 (m*^2 / (R* E*^2 v))^(1/5)
// at speed v.
struct ContactType {
  std::string name;
  Species s, t;
  double r, rt;  // radii; rt = 0: the plate
  double m_star, r_star, e_star;
  double hertz_time(double v) const { return 2.8683 * std::pow(m_star * m_star / (r_star * e_star * e_star * v), 0.2); }
};

inline std::vector<ContactType> contact_types(const SimConfig& c, int end) {
  const double rl = (1.0 + end * c.light.diameter_spread) * c.light.diameter / 2;
  const double rh = (1.0 + end * c.heavy.diameter_spread) * c.heavy.diameter / 2;
  const double ml = c.light.density * 4.0 / 3.0 * M_PI * rl * rl * rl;
  const double mh = c.heavy.density * 4.0 / 3.0 * M_PI * rh * rh * rh;
  const Material plate = c.plate_material();
  return {
      {"light-light", kLight, kLight, rl, rl, ml / 2, rl / 2, effective_youngs(c.light.material, c.light.material)},
      {"heavy-heavy", kHeavy, kHeavy, rh, rh, mh / 2, rh / 2, effective_youngs(c.heavy.material, c.heavy.material)},
      {"light-heavy", kLight, kHeavy, rl, rh, reduced(ml, mh), reduced(rl, rh),
       effective_youngs(c.light.material, c.heavy.material)},
      {"light-plate", kLight, kLight, rl, 0.0, ml, rl, effective_youngs(c.light.material, plate)},
      {"heavy-plate", kHeavy, kHeavy, rh, 0.0, mh, rh, effective_youngs(c.heavy.material, plate)},
  };
}

// A grain (species s, radius r, no spin) hits the front plate at speed v,
// tan(angle) = v_t / v_n, with the config's friction; gravity off. Its
// rebound: the centre's tangential speed and the contact point's
// (v_t + r w), both over v; NaN if it never touched the plate.
struct ObliqueRebound {
  double centre, contact_point;
};

inline ObliqueRebound oblique_plate_impact(const SimConfig& base, Species s, double r, double v, double tan_angle) {
  SimConfig c = base;
  c.g = 0.0;
  Simulation sim(c);
  const double vn = v / std::sqrt(1.0 + tan_angle * tan_angle), vt = vn * tan_angle;
  sim.add_grains(s, {Vec3(0, 0.01, 0.05)}, {r}, {Vec3(vt, -vn, 0)});
  DynamicState st = sim.save();
  st.x[0].y() = r + 1e-4;
  sim.restore(st);
  bool touched = false;
  for (int k = 0; k < 200000; ++k) {
    sim.step();
    const double gap = sim.positions()[0].y() - r;
    if (gap <= 0) touched = true;
    if (touched && gap > 0) break;
  }
  if (!touched) return {std::nan(""), std::nan("")};
  // The contact point is at -r y; its velocity v + w x (-r y) has x part v_x + r w_z.
  const Vec3 u = sim.velocities()[0], w = sim.angular_velocities()[0];
  return {u.x() / v, (u.x() + r * w.z()) / v};
}

}  // namespace drumseg::sim
