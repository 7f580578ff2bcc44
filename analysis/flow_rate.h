// Local flow rates along the drum's vertical centre line (paper, Eq. 6 and
// Figs. 7-9; DESIGN.md "Measuring Q̄ without drowning in the vibration").
//
// Subregions: `count` boxes (default 25) of L_x x L_y x L_z = 20 x 20 x 5 mm
// stacked from the drum bottom, x in [-half_width, half_width), y in
// [y_min, y_max) (default the full thickness [0, 0.02)), heights in
// [bottom + j L_z, bottom + (j+1) L_z). Q_z,j = sum_i v_z,i / L_z over the
// grains i in box j [s^-1]. Three estimators of Q̄, each named
// (FlowEstimator):
//   eulerian-lab:  boxes fixed in the lab at the drum's rest position, lab
//                  height z + z_vib, lab v_z + z_vib' (the paper's Eq. 6 in a
//                  code that moves the drum);
//   eulerian-drum: boxes fixed in the drum, drum-frame z and v_z;
//   transport:     the grains' net displacement over whole periods, binned by
//                  their drum-frame position (stroboscopic pairs, below): the
//                  Lagrangian drift, the roll;
//   period-mean-eulerian: Eq. 6 of the trajectories averaged over cycles of
//                  whole periods (period_mean.h): the Eulerian flux with the
//                  motion inside a period removed.
// The two Eulerian means differ by <N_col(t) z_vib'(t)> / L_z (N_col: grains
// in the column); each differs from the transport by the flux of sub-period
// loops (grains that go round a small loop once a period carry flux through
// a fixed box but do not drift): Eulerian vs Lagrangian mean flow.
//
// Time averages: Q̄_j = mean over frames of Q_z,j, Q̄⁺ = sum of the
// positive Q̄_j, Q̄⁻ = sum of the negative ones, Q̄ = Q̄⁺ + Q̄⁻ = sum_j Q̄_j.
// Standard error of Q̄: the blocking scan (blocking.h) of the per-sample
// totals sum_j Q_z,j in time order, which also gives the block length used,
// the effective number of independent samples and whether the window is too
// short for a significance claim. Frames written at a fixed fraction of the
// period alias the bounce into an Eulerian mean, which no error bar shows;
// the stroboscopic transport removes the vibration exactly:
//
// Stroboscopic estimate (transport): for each frame b, the newest earlier
// frame a of the last `history` frames whose phase equals b's within
// phase_tolerance (circularly), which is at least min_elapsed_periods
// periods older and whose distance in periods is a multiple of
// period_multiple is its partner. A vibrated bed's flight doubles its
// period (at Gamma = 2.4 the drum's beds of 1 200-2 500 grains land at
// heights alternating by 0.4-1.2 mm from one period to the next): pairs
// one period apart would count that alternation as a displacement, and the
// alternating pair series would make the blocking scan, which assumes
// positive correlations, overstate the error several times; pairs an even
// number of periods apart see the drift only. The pair's estimate is
// Q_j = sum over grains i in box j at frame a of (z_i(b) - z_i(a)) / (t_b - t_a) / L_z
// (drum-frame z: at equal phase the drum displacement is zero). Pairs are
// averaged like frames; the error from the blocking scan of the pairs. column_grains
// is the mean number of grains in all boxes (per frame, or per pair's first
// frame). box_grains: the mean number per box; volume_flux and box_mean Q̄
// in the paper's units (flow_units.h).
#pragma once

#include <deque>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "blocking.h"
#include "estimate.h"
#include "io/frame.h"
#include "stroboscopic.h"
#include "sim/trajectory_layout.h"
#include "theory/paper_parameters.h"

namespace drumseg::analysis {

enum class FlowEstimator { transport, eulerian_lab, eulerian_drum, period_mean_eulerian };
inline constexpr FlowEstimator kFlowEstimators[] = {FlowEstimator::transport, FlowEstimator::eulerian_lab,
                                                    FlowEstimator::eulerian_drum, FlowEstimator::period_mean_eulerian};
// "transport", "eulerian-lab", "eulerian-drum", "period-mean-eulerian".
const char* to_string(FlowEstimator e);
// The estimator of that name; nothing for another text.
std::optional<FlowEstimator> flow_estimator_from(const std::string& name);

// Default: the grid of the in-situ rates (sim/trajectory_layout.h); y_max
// the thickness of the paper's drum (analyze() sets the file's).
struct FlowRegions {
  int count = sim::layout::kFlowBoxes;
  double half_width = sim::layout::kFlowBoxWidth / 2;  // L_x / 2 [m]
  double y_min = 0.0;                                  // [m]
  double y_max = theory::kPaperDrumThickness;          // [m]
  double height = sim::layout::kFlowBoxHeight;         // L_z [m]
  double bottom = 0.0;                                 // z of the lowest box's floor [m]
};

// Throws std::invalid_argument for a non-positive size or count.
void validate(const FlowRegions& r);

// Box index of a drum-frame point, or -1 outside every box.
inline int flow_region_index(const FlowRegions& r, double x, double y, double z) {
  if (!(x >= -r.half_width && x < r.half_width && y >= r.y_min && y < r.y_max)) return -1;
  const double s = (z - r.bottom) / r.height;
  if (!(s >= 0.0 && s < r.count)) return -1;
  return static_cast<int>(s);
}

// Q_z,j of one frame into q (resized to r.count) from heights z and
// velocities vz of one frame of reference, and the grains per box into
// counts when given; returns the number of grains inside the boxes.
long local_flow_rates(const FlowRegions& r, const std::vector<double>& x, const std::vector<double>& y,
                      const std::vector<double>& z, const std::vector<double>& vz, std::vector<double>& q,
                      std::vector<double>* counts = nullptr);

// Q_z,j of an Eulerian estimator (eulerian_lab or eulerian_drum; transport
// and period_mean_eulerian, which have none per frame, throw std::invalid_argument) of one frame, as above.
long local_flow_rates(const FlowRegions& r, FlowEstimator e, const io::Frame& frame, std::vector<double>& q,
                      std::vector<double>* counts = nullptr);

// Standard error of the mean of `series` from `blocks` contiguous blocks of
// equal length (the remainder goes to the last blocks): sd(block means) /
// sqrt(blocks); +infinity with fewer than 2 samples or blocks < 2. Fixed
// blocks understate the error of a correlated series (blocking.h scans).
double block_standard_error(const std::vector<double>& series, int blocks);

struct FlowRateEstimate {
  std::vector<double> mean;  // Q̄_j [s^-1]
  double q_plus = 0.0;       // Q̄⁺ [s^-1]
  double q_minus = 0.0;      // Q̄⁻ [s^-1]
  // Q̄ [s^-1] with its error from the blocking scan (blocking.h; block time
  // NaN when the sample times are unknown).
  Estimate q_bar{.value = 0.0, .window_too_short = true};
  long samples = 0;       // frames or frame pairs
  long block_length = 0;  // samples per block at the scan's plateau
  double column_grains = 0;  // mean grains in the boxes
  std::vector<double> box_grains;  // N̄_j, mean grains per box
  // Q̄ in the paper's units, two readings (flow_units.h) [s^-1]; NaN: not measured.
  Estimate volume_flux{.std_error = std::numeric_limits<double>::quiet_NaN()};
  Estimate box_mean{.std_error = std::numeric_limits<double>::quiet_NaN()};
};

// Q̄⁺, Q̄⁻, Q̄ of a list of Q̄_j.
void split_signs(FlowRateEstimate& e);

// Q̄ of a minus Q̄ of b, the errors combined as if independent (hypot). An
// Eulerian estimate and the transport share the roll's slow fluctuations
// (positively correlated), which the difference cancels: the hypot then
// overstates rather than understates the difference's error.
Estimate difference(const FlowRateEstimate& a, const FlowRateEstimate& b);
// std_error and the scan's fields of e from a blocking result.
void set_error(FlowRateEstimate& e, const BlockingError& b);

// Time average of per-frame Q_z,j (the frame estimate).
class FlowRateAverage {
 public:
  explicit FlowRateAverage(int regions);
  // q: Q_z,j of the sample, counts: its grains per box; time [s] of the
  // sample, for the block time (NaN: unknown).
  void add(const std::vector<double>& q, const std::vector<double>& counts,
           double time = std::numeric_limits<double>::quiet_NaN());
  // The error from a blocking scan needing min_blocks blocks at its
  // plateau, starting from means of base_block samples (blocking.h: whole
  // vibration periods of frames written at a few phases).
  FlowRateEstimate result(int min_blocks, int base_block = 1) const;

 private:
  std::vector<double> sum_, count_sum_;
  std::vector<double> rows_;  // Q_z,j per sample, for the errors
  double first_time_ = std::numeric_limits<double>::quiet_NaN(), last_time_ = first_time_;
};

class StroboscopicFlowRate {
 public:
  StroboscopicFlowRate(const FlowRegions& regions, double frequency, const StroboscopicOptions& options = {});
  // Uses the frame's time, phase and drum-frame x, y, z.
  void add(const io::Frame& frame);
  FlowRateEstimate result(int min_blocks) const;

 private:
  struct Kept {
    double time, phase;
    std::vector<double> z;
    std::vector<int> box;
  };
  FlowRegions regions_;
  double frequency_;
  StroboscopicOptions options_;
  std::deque<Kept> kept_;
  std::vector<double> sum_, count_sum_, pair_q_, pair_count_;
  std::vector<double> rows_;  // Q_z,j per pair
  double first_time_ = std::numeric_limits<double>::quiet_NaN(), last_time_ = first_time_;  // of the pairs
};

}  // namespace drumseg::analysis
