// The estimates made from the in-situ averages a drumseg run stores
// (io/in_situ_records.h reads them): the two Eulerian flow rates and the
// wall-force map. They cover the run's own window, not the analysis window.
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
#include "io/in_situ_records.h"
#include "wall_forces.h"

namespace drumseg::analysis {

using io::InSituFlowRecord;
using io::InSituWallMapRecord;

struct InSituFlowRate {
  FlowRateEstimate estimate;
  double first_time = 0.0, last_time = 0.0, block_time = 0.0;  // block_time: of the stored blocks
  long blocks = 0;  // stored blocks used
  std::vector<double> rows;  // their means, blocks x bins
};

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

// The record as a WallForceMap of a drum at `frequency`; the per-theta drive
// sums use mean_mass [kg] (the map does not know which grain touched).
WallForceMap wall_force_map_of(const InSituWallMapRecord& record, double frequency, double mean_mass, double g);
// The two above in one call.
std::optional<WallForceMap> read_in_situ_wall_map(const std::string& path, double frequency, double mean_mass,
                                                  double g);

}  // namespace drumseg::analysis
