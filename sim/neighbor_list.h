// Verlet neighbour list with skin, built from a cell list, O(N) per build.
//
// Invariants:
// - Every grain belongs to exactly one cell of the build (indices clamped to
//   the grid, so grains outside the box still land in a border cell).
// - The grains are split into `slabs` slabs along x at build time: slab
//   boundaries at the x quantiles of the grains (equal counts), every inner
//   slab at least one cell (the largest listed distance) wide.
// - The list is a half list: pair (i, j) appears once, in the row of the
//   grain that comes first in (slab, index) order, and rows are sorted by
//   partner. It holds every pair closer than r_i + r_j + skin at build
//   time, hence every touching pair until some grain has moved more than
//   skin/2 since (needs_rebuild()). So a row of slab s has its partners in
//   slabs s and s + 1 only: the rows of all even (or all odd) slabs touch
//   disjoint sets of grains and can be worked on at the same time. With one
//   slab, row i holds the partners j > i.
// - Each pair carries its tangential spring, as seen from its row's grain
//   (the partner's view is its negative). A rebuild keeps the spring of
//   every pair that is still listed, whichever row it moves to; new pairs
//   start with a zero spring.
#pragma once

#include <span>
#include <vector>

#include "contact.h"

namespace drumseg::sim {

// Axis-aligned box the cell grid covers.
struct Box {
  Vec3 lo, hi;
};

class NeighborList {
 public:
  NeighborList(Box box, double max_diameter, double skin);

  // True when a grain has moved more than skin/2 since the last build, the
  // number of grains changed or restore() found rows that do not fit the slabs.
  bool needs_rebuild(const std::vector<Vec3>& x) const;
  // The squared displacement beyond which a rebuild is needed, and the
  // positions of the last build (for a check fused into another loop).
  double rebuild_distance2() const { return 0.25 * skin_ * skin_; }
  const std::vector<Vec3>& reference_positions() const { return x_ref_; }
  bool stale() const { return stale_ || x_ref_.empty(); }

  // Builds the list for `slabs` >= 1 slabs, on up to `threads` threads (the
  // result does not depend on `threads`).
  void build(const std::vector<Vec3>& x, const std::vector<double>& radius, int slabs = 1, int threads = 1);
  // The same build by the threads of the enclosing OpenMP team: all of them
  // call it (it has barriers); `slabs` >= 1.
  void build_in_team(const std::vector<Vec3>& x, const std::vector<double>& radius, int slabs);

  int rows() const { return static_cast<int>(offset_.size()) - 1; }
  int row_begin(int i) const { return offset_[i]; }
  int row_end(int i) const { return offset_[i + 1]; }
  int partner(int k) const { return partner_[k]; }
  Vec3& spring(int k) { return spring_[k]; }
  const Vec3& spring(int k) const { return spring_[k]; }
  int size() const { return static_cast<int>(partner_.size()); }
  // The arrays behind row_begin/partner/spring, for the force loop.
  const int* offsets() const { return offset_.data(); }
  const int* partners() const { return partner_.data(); }
  const int* rows_of() const { return row_of_.data(); }  // the row each entry is in
  Vec3* springs() { return spring_.data(); }
  long builds() const { return builds_; }

  int slabs() const { return static_cast<int>(slab_start_.size()) - 1; }
  int slab_of(int i) const { return slab_of_[i]; }
  // The grains whose rows belong to slab s, ascending.
  std::span<const int> slab_grains(int s) const {
    return {slab_grains_.data() + slab_start_[s], slab_grains_.data() + slab_start_[s + 1]};
  }

  // The whole state, for checkpoints. restore() replaces it and derives the
  // slabs (`slabs` of them) from the saved build positions; rows saved for
  // another slab count make the list stale (rebuilt before use, springs kept).
  // Offsets that do not split the entries into rows, a partner that is not a
  // row or springs of another length throw std::invalid_argument.
  struct State {
    std::vector<int> offset, partner;
    std::vector<Vec3> spring, x_ref;
  };
  State save() const { return {offset_, partner_, spring_, x_ref_}; }
  void restore(State s, int slabs = 1);
  // The same list for grains renumbered old -> new_index[old] (a
  // permutation): each pair stays in the row of the same grain, rows sorted
  // by partner again, springs kept. A list of another numbering restores
  // stale (its rows do not fit the slabs) and keeps its springs at the build.
  static State renumbered(const State& s, const std::vector<int>& new_index);

  // The grains in the order of the cell grid with x slowest (then z, then y;
  // ascending index within a cell): neighbours in space come near each other
  // in this order, and the slabs along x become contiguous ranges of it.
  std::vector<int> spatial_order(const std::vector<Vec3>& x) const;

 private:
  Box box_;
  double cell_size_;
  double skin_;
  int nx_, ny_, nz_;
  std::vector<int> offset_{0}, partner_, row_of_;
  std::vector<Vec3> spring_, x_ref_;
  long builds_ = 0;
  bool stale_ = false;
  std::vector<int> slab_of_, slab_start_{0, 0}, slab_grains_;
  // Scratch of the build, kept to avoid reallocation.
  std::vector<int> cell_of_, cell_start_, cell_items_;
  std::vector<Vec3> cell_x_;
  std::vector<double> cell_r_;
  std::vector<long> cell_key_;
  std::vector<int> new_offset_, new_partner_, new_row_of_;
  std::vector<Vec3> new_spring_;
  std::vector<std::vector<int>> thread_partner_;
  std::vector<std::vector<Vec3>> thread_spring_;

  int cell_index(const Vec3& p, int& cx, int& cy, int& cz) const;
  // The serial start of a build: cells, slabs and buffers for `team` threads.
  void prepare_build(const std::vector<Vec3>& x, const std::vector<double>& radius, int slabs, int team);
  void assign_slabs(const std::vector<Vec3>& x, int slabs);
  bool rows_fit_slabs() const;
  // Rows of grains [lo, hi) appended to `partner`/`spring`, lengths into new_offset_[i + 1].
  void build_rows(const std::vector<Vec3>& x, const std::vector<double>& radius, int lo, int hi,
                  std::vector<int>& partner, std::vector<Vec3>& spring);
  // The old spring of pair (i, j) as seen from i (zero for a new pair).
  Vec3 old_spring(int i, int j, int& k_old, int k_old_end) const;
};

}  // namespace drumseg::sim
