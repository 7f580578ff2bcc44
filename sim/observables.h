// In-situ averages, accumulated during the run so that means over hundreds
// of periods are taken uniformly over the phase (DESIGN.md, "Measuring Q̄"):
//
// - FlowRateAccumulator: the local flow rates of the paper's Section 3,
//   Q_z,j = sum_i v_z,i / L_z over the grains i whose centre lies in
//   subregion j; 25 subregions L_x x L_y x L_z = 20 x 20 x 5 mm (the grid of
//   trajectory_layout.h, which analysis/flow_rate.h uses too) stacked along
//   the drum's vertical centre line (|x| < L_x/2, all y, 5j mm <= z < 5(j+1)
//   mm), boxes and velocity in one frame (FlowFrame):
//     eulerian-lab:  boxes fixed in the lab at the drum's rest position, lab
//                    height z + z_vib and lab v_z + z_vib' (the paper's Eq. 6);
//     eulerian-drum: boxes fixed in the drum, drum-frame z and v_z.
//   Their column sums differ by <N_col(t) z_vib'(t)> / L_z (N_col: grains in
//   the column). Means per block of `block_time` seconds give the error.
// - WallMapAccumulator: sums of F_n, F_tau and counts of cylinder contacts
//   in (theta, phase) bins, theta in [-pi, pi), phase psi in [0, 2 pi).
// - WallDriveAccumulator: what the wall drive per wall grain of Eq. 4 is
//   measured from (analysis/wall_drive_measure.h): per block of block_time
//   seconds and per phase bin, over the cylinder contacts on the right half
//   (0 <= theta < pi), the sampled steps, the contacts, the sum of
//   F_tau/(m_i g) (the friction in units of that grain's weight) and the sum
//   of -sin(theta_i) (the tangential component of its weight, DESIGN.md
//   signs: the ccw tangent at theta is (cos theta, sin theta)).
//
// They take plain arrays, not a Simulation: averages.h feeds them from one,
// and the analysis reads their results without the simulation.
#pragma once

#include <algorithm>
#include <cmath>

#include <vector>

#include "contact.h"
#include "trajectory_layout.h"
#include "wall_contact.h"

namespace drumseg::sim {

struct FlowRateGrid {
  int bins = layout::kFlowBoxes;
  double lx = layout::kFlowBoxWidth;   // [m]
  double lz = layout::kFlowBoxHeight;  // [m]
};

enum class FlowFrame { lab, drum };

// "eulerian-lab" or "eulerian-drum".
const char* estimator_name(FlowFrame frame);

// Q_z,j [1/s] of grains at drum-frame positions x with drum-frame velocities
// v, the drum at z_vib = drum_position moving at z_vib' = drum_velocity.
std::vector<double> flow_rates(const FlowRateGrid& grid, FlowFrame frame, const std::vector<Vec3>& x,
                               const std::vector<Vec3>& v, double drum_position, double drum_velocity);

class FlowRateAccumulator {
 public:
  FlowRateAccumulator(FlowRateGrid grid, FlowFrame frame, double block_time);

  // One sample q (grid().bins values) taken at time t.
  void add(double t, const std::vector<double>& q);

  const FlowRateGrid& grid() const { return grid_; }
  FlowFrame frame() const { return frame_; }
  double block_time() const { return block_time_; }
  long samples() const { return samples_; }
  double first_time() const { return first_time_; }
  double last_time() const { return last_time_; }
  // Mean Q_z,j over all samples.
  std::vector<double> mean() const;
  // Means of Q_z,j over each completed block: [blocks][bins].
  const std::vector<std::vector<double>>& block_means() const { return blocks_; }

  // State for checkpoints: flat [sum..., block_sum..., blocks...].
  struct State {
    long samples, block_samples;
    double first_time, last_time, block_start;
    std::vector<double> sum, block_sum;
    std::vector<std::vector<double>> blocks;
  };
  State save() const;
  void restore(const State& s);

 private:
  FlowRateGrid grid_;
  FlowFrame frame_;
  double block_time_;
  long samples_ = 0, block_samples_ = 0;
  double first_time_ = 0.0, last_time_ = 0.0, block_start_ = 0.0;
  std::vector<double> sum_, block_sum_;
  std::vector<std::vector<double>> blocks_;
};

class WallMapAccumulator {
 public:
  WallMapAccumulator(int theta_bins, int phase_bins);
  void add(double phase, const std::vector<WallContact>& contacts);
  int theta_bins() const { return nt_; }
  int phase_bins() const { return np_; }
  long samples() const { return samples_; }
  // Row-major [theta][phase].
  const std::vector<double>& sum_fn() const { return fn_; }
  const std::vector<double>& sum_ftau() const { return ft_; }
  const std::vector<double>& count() const { return count_; }
  // Number of steps sampled in each phase bin (to turn sums into means per step).
  const std::vector<double>& phase_samples() const { return phase_samples_; }
  // Sums of the contacts' slip velocity, of the sliding ones and of the
  // sliding ones' F_n sgn(slip) [N], and the contacts they count (fewer
  // than count() in a run resumed from a checkpoint written without them).
  const std::vector<double>& sum_slip() const { return slip_; }
  const std::vector<double>& sliding() const { return sliding_; }
  const std::vector<double>& sliding_signed_fn() const { return sliding_fn_; }
  const std::vector<double>& slip_count() const { return slip_count_; }
  // Empty slip sums: none yet (an older checkpoint).
  struct SlipSums {
    std::vector<double> slip, sliding, sliding_signed_fn, count;
  };
  void restore(long samples, std::vector<double> fn, std::vector<double> ft, std::vector<double> count,
               std::vector<double> phase_samples, SlipSums slip = {});

 private:
  int nt_, np_;
  long samples_ = 0;
  std::vector<double> fn_, ft_, count_, phase_samples_, slip_, sliding_, sliding_fn_, slip_count_;
};

// One block of WallDriveAccumulator: sums per phase bin.
struct WallDriveBlock {
  double t_start = 0.0, t_end = 0.0;  // first and last sampled step [s]
  std::vector<double> steps, contacts, friction, gravity;

  explicit WallDriveBlock(int phase_bins = 0)
      : steps(phase_bins, 0.0), contacts(phase_bins, 0.0), friction(phase_bins, 0.0), gravity(phase_bins, 0.0) {}
  bool empty() const;
};

class WallDriveAccumulator {
 public:
  // Throws std::invalid_argument unless phase_bins >= 1, block_time > 0, g > 0.
  WallDriveAccumulator(int phase_bins, double block_time, double g);
  // One sampled step at `time` and drum phase psi in [0, 2 pi); mass[grain] [kg].
  // The block closes after the step that ends block_time after its first one.
  void add(double time, double phase, const std::vector<WallContact>& contacts, const std::vector<double>& mass);
  int phase_bins() const { return np_; }
  double block_time() const { return block_time_; }
  double g() const { return g_; }
  const std::vector<WallDriveBlock>& blocks() const { return blocks_; }  // completed
  const WallDriveBlock& open_block() const { return open_; }            // still filling
  void restore(std::vector<WallDriveBlock> blocks, WallDriveBlock open);

 private:
  int np_;
  double block_time_, g_;
  std::vector<WallDriveBlock> blocks_;
  WallDriveBlock open_;
};

// output.block_time rounded down to a whole even number of vibration periods
// (at least 2): a bed bouncing with period doubling (f/2, seen in the
// 30 s paper-count runs) leaves half a double period in a block of an odd
// number of periods, and the block means then alternate by +-1000 s^-1.
inline double block_time_in_double_periods(double block_time, double frequency) {
  const double two_periods = 2.0 / frequency;
  return two_periods * std::max(1.0, std::floor(block_time / two_periods + 1e-9));
}

}  // namespace drumseg::sim
