// Order and sideways segregation of the bed over the averaging window:
// per frame the layering across the gap (gap_layering.h), the mean q6 and
// crystalline fraction (bond_order.h) and the lateral segregation index
//   I_x = (x̄_h - x̄_l) / R,
// x̄_s the mean x of species s's grains (> 0: heavy grains to the right;
// the paper's steady states have I_x ~ 0), each averaged over the window's
// frames with the standard error of the blocking scan (blocking.h), its
// base block the frames per whole period (frames written at a few phases
// carry the bounce).
//
// The bond order costs ~1 µs per grain and frame: it is measured on at most
// M = bond_order_frames frames of the window, the first frame at or after
// each of the times t_0 + k (t_to - t_0) / (M - 1), k = 0..M-1, t_0 the
// window's first frame (every frame when they are sparser), and its scan
// starts from single frames when frames were skipped (their phases are then
// no longer a whole period's).
#pragma once

#include <limits>
#include <vector>

#include "blocking.h"
#include "bond_order.h"
#include "io/frame.h"
#include "gap_layering.h"

namespace drumseg::analysis {

// (x̄_h - x̄_l) / R of one frame; NaN when a species has no grains.
double lateral_segregation_index(const std::vector<int>& species, const std::vector<double>& x, double drum_radius);

struct BedStructureOptions {
  GapLayeringOptions layering;
  BondOrderOptions bond_order;
  int bond_order_frames = 200;  // at most this many window frames get the bond order (>= 1)
};

// Throws std::invalid_argument naming the option out of range.
void validate(const BedStructureOptions& options);

struct BedStructure {
  BlockingError gap_layering_contrast, mean_q6, crystalline_fraction, lateral_segregation_index;
  double bond_order_grains = 0;  // grains counted by the bond order (away from the walls), mean per frame
  int layering_bins = 0;  // 0: the drum is too thin for the layering's margins
  BedStructureOptions options;
};

class BedStructureAverage {
 public:
  // Throws std::invalid_argument for bad options.
  BedStructureAverage(const BedStructureOptions& options, double drum_radius, double thickness, double t_to);
  // One frame of the window, in time order.
  void add(const io::Frame& frame, const io::GrainTable& grains);
  // The window means and errors: min_blocks as blocking.h's, frames_per_cycle
  // the base block of the series of every frame (1 when unknown).
  BedStructure result(int min_blocks, int frames_per_cycle) const;

 private:
  BedStructureOptions options_;
  double radius_, thickness_, t_to_;
  double t_from_ = 0, bond_order_interval_ = 0;  // the grid, from the first frame
  long next_bond_order_ = 0;  // the grid point the next bond order waits for
  bool skipped_ = false;
  std::vector<double> time_, contrast_, lateral_;
  std::vector<double> bond_time_, q6_, crystalline_, counted_;
};

}  // namespace drumseg::analysis
