// The period-mean Eulerian estimate of Q̄ (FlowEstimator::period_mean_eulerian,
// flow_rate.h): Eq. 6 of the trajectories with the motion inside a period
// removed. The window's frames are cut into consecutive cycles of k frames
// that span a whole number of vibration periods (frames_per_cycle; 5 frames
// of 0.02 s = 2 periods at 20 Hz); each grain's drum-frame position is
// averaged over each cycle, and between cycles g and g+1
//   Q_j = sum over grains i in box j by their cycle-g mean position of
//         (z̄_i(g+1) - z̄_i(g)) / (k dt) / L_z.
// A grain that bounces once a period, or goes round a small loop, has the
// same mean position every cycle and carries no flux; its drift does. The
// cycle pairs are averaged like frames (flow_rate.h), the error from the
// blocking scan of their totals, spacing k dt.
//
// Beside it, paired cycle by cycle: the frames' Eulerian totals sum_j Q_z,j
// (eulerian-lab and eulerian-drum) averaged over cycle g minus the
// period-mean total of g -> g+1; the blocking scan of those differences
// gives their error, smaller than the two errors combined when the two share
// the roll's slow fluctuations. It is the flux of the motion inside a period.
//
// No estimate (samples 0, `unavailable` says why in one line) when the
// frames are not equally spaced or no cycle of up to kMaxCycleFrames frames
// spans a whole number of periods, at most kMaxCyclePeriods.
#pragma once

#include <string>
#include <vector>

#include "flow_rate.h"
#include "io/frame.h"

namespace drumseg::analysis {

// The fewest frames k in [1, max_frames], `spacing` seconds apart, whose
// span k spacing is a whole number (>= 1) of periods 1/frequency within 1e-3
// of a period; 0 when none is. (64: the blocking scan's base block of
// analyze, a few phases a period; a period-mean cycle has up to
// kMaxCycleFrames frames, frames at many phases, and spans at most
// kMaxCyclePeriods periods: longer cycles would smooth the roll itself.)
int frames_per_cycle(double spacing, double frequency, int max_frames = 64);
inline constexpr int kMaxCycleFrames = 1024;
inline constexpr int kMaxCyclePeriods = 4;

struct PeriodMeanEstimate {
  FlowRateEstimate estimate;  // samples: cycle pairs
  int frames_per_cycle = 0;
  std::string unavailable;  // why there is no estimate (empty when there is)
  bool frames_unfit = false;  // the frame times cannot be cut into cycles (unavailable says how)
  // The frames' Eulerian totals minus the period-mean one, paired cycle by cycle.
  Estimate lab_minus{.value = 0.0}, drum_minus{.value = 0.0};
};

class PeriodMeanFlowRate {
 public:
  PeriodMeanFlowRate(const FlowRegions& regions, double frequency);
  // Uses the frame's time and drum-frame x, y, z; lab_total and drum_total
  // are its Eulerian sum_j Q_z,j (for the paired differences).
  void add(const io::Frame& frame, double lab_total, double drum_total);
  PeriodMeanEstimate result(int min_blocks) const;

 private:
  void close_cycle();

  FlowRegions regions_;
  double frequency_;
  std::string unavailable_;
  double first_time_ = 0, spacing_ = 0;
  long frames_ = 0;
  int k_ = 0;
  int in_cycle_ = 0;
  std::vector<double> sx_, sy_, sz_;        // position sums of the open cycle
  double lab_sum_ = 0, drum_sum_ = 0;       // its Eulerian totals' sums
  std::vector<double> prev_z_;              // mean z of the last closed cycle
  std::vector<int> prev_box_;               // its grains' boxes
  double prev_lab_ = 0, prev_drum_ = 0, prev_time_ = 0;
  bool have_prev_ = false;
  FlowRateAverage average_;
  std::vector<double> lab_minus_, drum_minus_;  // paired differences, per cycle pair
};

}  // namespace drumseg::analysis
