// Verlet neighbour list with skin, built from a cell list, O(N) per build.
//
// Invariants:
// - Every grain belongs to exactly one cell of the build (indices clamped to
//   the grid, so grains outside the box still land in a border cell).
// - The list is a half list: pair (i, j) appears once, in row i with i < j,
//   and rows are sorted by j. It holds every pair closer than
//   r_i + r_j + skin at build time, hence every touching pair until some
//   grain has moved more than skin/2 since (needs_rebuild()).
// - Each pair carries its tangential spring. A rebuild keeps the spring of
//   every pair that is still listed; new pairs start with a zero spring.
#pragma once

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

  bool needs_rebuild(const std::vector<Vec3>& x) const;
  void build(const std::vector<Vec3>& x, const std::vector<double>& radius);

  int rows() const { return static_cast<int>(offset_.size()) - 1; }
  int row_begin(int i) const { return offset_[i]; }
  int row_end(int i) const { return offset_[i + 1]; }
  int partner(int k) const { return partner_[k]; }
  Vec3& spring(int k) { return spring_[k]; }
  const Vec3& spring(int k) const { return spring_[k]; }
  int size() const { return static_cast<int>(partner_.size()); }
  long builds() const { return builds_; }

  // The whole state, for checkpoints (restore() replaces it).
  struct State {
    std::vector<int> offset, partner;
    std::vector<Vec3> spring, x_ref;
  };
  State save() const { return {offset_, partner_, spring_, x_ref_}; }
  void restore(State s);

 private:
  Box box_;
  double cell_size_;
  double skin_;
  int nx_, ny_, nz_;
  std::vector<int> offset_{0}, partner_;
  std::vector<Vec3> spring_, x_ref_;
  long builds_ = 0;
  // Scratch of the cell list, kept to avoid reallocation.
  std::vector<int> cell_of_, cell_start_, cell_items_;
  std::vector<int> new_offset_, new_partner_;
  std::vector<Vec3> new_spring_;

  int cell_index(const Vec3& p, int& cx, int& cy, int& cz) const;
};

}  // namespace drumseg::sim
