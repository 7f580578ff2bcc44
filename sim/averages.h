// The in-situ accumulators of a run (observables.h), as configured by the
// output.* keys, fed from the Simulation at every sampled step.
#pragma once

#include <vector>

#include "config.h"
#include "observables.h"
#include "simulation.h"

namespace drumseg::sim {

// Q_z,j of the simulation's current state on a's grid and frame [1/s].
inline std::vector<double> flow_rates_now(const FlowRateAccumulator& a, const Simulation& sim) {
  return flow_rates(a.grid(), a.frame(), sim.positions(), sim.velocities(), sim.drum_position(), sim.drum_velocity());
}

struct Averages {
  explicit Averages(const SimConfig& c)
      : flow_lab(FlowRateGrid{}, FlowFrame::lab, block_time_in_double_periods(c.block_time, c.frequency)),
        flow_drum(FlowRateGrid{}, FlowFrame::drum, block_time_in_double_periods(c.block_time, c.frequency)),
        map(c.map_theta_bins, c.map_phase_bins),
        drive(c.map_phase_bins, block_time_in_double_periods(c.block_time, c.frequency), c.g) {}
  FlowRateAccumulator flow_lab, flow_drum;
  WallMapAccumulator map;
  WallDriveAccumulator drive;
  void add(const Simulation& sim) {
    flow_lab.add(sim.time(), flow_rates_now(flow_lab, sim));
    flow_drum.add(sim.time(), flow_rates_now(flow_drum, sim));
    const auto contacts = sim.wall_contacts();
    map.add(sim.phase(), contacts);
    drive.add(sim.time(), sim.phase(), contacts, sim.mass());
  }
  // Whether the step about to be taken (number `next`, ending at time t) is sampled.
  static bool sampled(const SimConfig& c, long next, double t) {
    return t >= c.average_from && next % c.average_every == 0;
  }
};

}  // namespace drumseg::sim
