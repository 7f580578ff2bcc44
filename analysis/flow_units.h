// Q̄ in the paper's units. The paper's Eq. 6, Q_z,j = sum_i q_i,z / L_z,
// leaves q_i,z ("the flow rate of the i-th grain") undefined; drumseg's Q̄
// takes q_i,z = v_z,i (flow_rate.h), which gives values 30-60 times the
// paper's. Two other readings, each a fixed weighting of the same per-box
// rates Q_z,j, are reported beside it:
//
//   volume flux: q_i,z = v_z,i V_i / V_box, the grain's share of the box's
//                volume flux (V_box = L_x L_y L_z). With the bed's mean
//                grain volume V̄ in place of each V_i (exact for one size;
//                the +-5 % spread of a poured bed moves it by the
//                covariance of size and velocity only):
//                Q̄_vf = Q̄ V̄ / V_box, its error scaled alike.
//   box mean:    q_i,z = v_z,i / N_j, the box's mean velocity: each box's
//                rate over its mean occupancy N̄_j, Q̄_bm = sum_j Q̄_j / N̄_j
//                over the boxes with N̄_j > 0 (an empty box adds nothing).
//                The weights are fixed over the window, so its error is the
//                blocking scan (blocking.h) of sum_j Q_z,j(t) / N̄_j per
//                sample.
//
// Both are extensive in the box's content in a different way: the volume
// flux of a sparse box is small (as the paper says of its top box), the box
// mean of a box holding one fast grain is that grain's velocity.
#pragma once

#include <vector>

#include "blocking.h"
#include "flow_rate.h"

namespace drumseg::analysis {

// Mean volume 4/3 pi r^3 of the grains of these radii [m^3]; NaN for none.
double mean_grain_volume(const std::vector<double>& radius);

// The volume-flux reading of Q̄ ± se. NaN for a grain volume that is not
// positive or not finite.
Estimate volume_flux_reading(double q_bar, double std_error, double grain_volume, const FlowRegions& r);

// The box-mean reading of per-sample rates `rows` (samples x boxes, row-major,
// Q_z,j of each sample) with the boxes' mean occupancies box_grains. NaN
// when there is no sample or box_grains does not match the rows' width.
Estimate box_mean_reading(const std::vector<double>& rows, const std::vector<double>& box_grains,
                               const BlockingOptions& options);

}  // namespace drumseg::analysis
