// The in-situ averages a drumseg run stores (sim/observables.h, names from
// sim/trajectory_layout.h): the two Eulerian flow rates
// /observables/flow_rate_eulerian_{lab,drum} (mean Q_z,j over the run's
// averaging window, sampled every few steps uniformly over the phase, and
// the means per block of block_time seconds; the blocks after a given time
// can be chosen, e.g. after the steady-state time) and
// /observables/wall_force_map (sums of F_n, F_tau and counts per
// [theta][phase] bin). They cover the run's own window (attributes
// first_time .. last_time), not the analysis window.
//
// Flow: Q̄_j = mean, Q̄± and Q̄ as in flow_rate.h; se(Q̄) from the blocking
// scan (blocking.h) of the stored blocks' totals sum_j (block mean)_j, in
// time order, spacing block_time (the stored blocks are short, 2 periods by
// default, so that the scan can pair them up to the roll's correlation
// time); +infinity with fewer than 2 blocks. The grains per box are not stored (set_box_grains). Map: the sums as a WallForceMap (t_first,
// t_last from the flow group; per-theta drive sums use the mean grain mass,
// the in-situ map not knowing which grain touched).
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "flow_rate.h"
#include "wall_drive_measure.h"
#include "wall_forces.h"

namespace drumseg::analysis {

struct InSituFlowRate {
  FlowRateEstimate estimate;
  double first_time = 0.0, last_time = 0.0, block_time = 0.0;  // block_time: of the stored blocks
  long blocks = 0;  // stored blocks used
  std::vector<double> rows;  // their means, blocks x bins
};

// What one in-situ flow-rate group stores.
struct InSituFlowRecord {
  std::vector<double> mean;  // [bins], over the run's whole averaging window
  long samples = 0;
  double first_time = 0.0, last_time = 0.0, block_time = 0.0;
  std::vector<std::vector<double>> blocks;  // [blocks][bins] means per block
};

// The group of one Eulerian estimator (FlowEstimator::eulerian_lab or
// eulerian_drum; transport throws std::invalid_argument). Nothing when the
// file has none or it holds no sample.
std::optional<InSituFlowRecord> read_in_situ_flow_record(const std::string& path, FlowEstimator estimator);

// The flow rate of a record. With from_time after the run's first sample:
// only the whole blocks that start at or after from_time (the mean, Q̄± and
// the error from those blocks; first_time/last_time their span), nothing
// when no block does. min_blocks: the blocking scan's (blocking.h).
std::optional<InSituFlowRate> in_situ_flow_rate(const InSituFlowRecord& record,
                                                double from_time = -std::numeric_limits<double>::infinity(),
                                                int min_blocks = BlockingOptions{}.min_blocks);

// The occupancies the file does not store, from the frames' estimate of
// the same boxes: box_grains, column_grains and the box-mean reading of Q̄
// (flow_units.h, over the stored blocks).
void set_box_grains(InSituFlowRate& r, const std::vector<double>& box_grains, int min_blocks);

// The two above in one call.
std::optional<InSituFlowRate> read_in_situ_flow_rate(const std::string& path, FlowEstimator estimator,
                                                     double from_time = -std::numeric_limits<double>::infinity(),
                                                     int min_blocks = BlockingOptions{}.min_blocks);

// True when the file holds format 1's single in-situ flow rate (drum-fixed
// boxes summing lab v_z: frames mixed box by box), which readers ignore.
bool has_legacy_in_situ_flow_rate(const std::string& path);

// What /observables/wall_force_map stores: sums per [theta][phase] bin
// (row-major), and the span of the flow rates it was sampled with.
struct InSituWallMapRecord {
  int theta_bins = 0, phase_bins = 0;
  long samples = 0;
  std::vector<double> sum_fn, sum_ftau, count;
  // Format 3 on (empty before): sums of the slip velocity, of the sliding
  // contacts and of their F_n sgn(slip) over slip_count contacts
  // (sim/wall_contact.h).
  std::vector<double> sum_slip, sliding, sliding_signed_fn, slip_count;
  double t_first = 0.0, t_last = 0.0;
};

// Nothing when the file has no in-situ map or it holds no sample.
std::optional<InSituWallMapRecord> read_in_situ_wall_map_record(const std::string& path);
// The record as a WallForceMap of a drum at `frequency`; the per-theta drive
// sums use mean_mass [kg] (the map does not know which grain touched).
WallForceMap wall_force_map_of(const InSituWallMapRecord& record, double frequency, double mean_mass, double g);
// The two above in one call.
std::optional<WallForceMap> read_in_situ_wall_map(const std::string& path, double frequency, double mean_mass,
                                                  double g);

// The blocks of /observables/wall_drive (wall_drive_measure.h); nothing
// when the file has none (written before the drive was accumulated) or no
// block completed.
std::optional<WallDriveSeries> read_in_situ_wall_drive(const std::string& path);

}  // namespace drumseg::analysis
