#include "neighbor_list.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace drumseg::sim {

NeighborList::NeighborList(Box box, double max_diameter, double skin)
    : box_(box), cell_size_(max_diameter + skin), skin_(skin) {
  if (!(max_diameter > 0.0) || !(skin > 0.0))
    throw std::invalid_argument("NeighborList: diameter and skin must be > 0");
  const Vec3 ext = box_.hi - box_.lo;
  // Cells at least as wide as the cutoff; at most 256 per axis for huge boxes.
  cell_size_ = std::max({cell_size_, ext.x() / 256.0, ext.y() / 256.0, ext.z() / 256.0});
  nx_ = std::max(1, static_cast<int>(ext.x() / cell_size_));
  ny_ = std::max(1, static_cast<int>(ext.y() / cell_size_));
  nz_ = std::max(1, static_cast<int>(ext.z() / cell_size_));
}

int NeighborList::cell_index(const Vec3& p, int& cx, int& cy, int& cz) const {
  const Vec3 ext = box_.hi - box_.lo;
  auto clamp_cell = [](double u, int n) {
    const int c = static_cast<int>(std::floor(u * n));
    return std::clamp(c, 0, n - 1);
  };
  cx = clamp_cell((p.x() - box_.lo.x()) / ext.x(), nx_);
  cy = clamp_cell((p.y() - box_.lo.y()) / ext.y(), ny_);
  cz = clamp_cell((p.z() - box_.lo.z()) / ext.z(), nz_);
  return (cz * ny_ + cy) * nx_ + cx;
}

bool NeighborList::needs_rebuild(const std::vector<Vec3>& x) const {
  if (x_ref_.size() != x.size()) return true;
  const double limit2 = 0.25 * skin_ * skin_;
  for (size_t i = 0; i < x.size(); ++i)
    if ((x[i] - x_ref_[i]).squaredNorm() > limit2) return true;
  return false;
}

void NeighborList::build(const std::vector<Vec3>& x, const std::vector<double>& radius) {
  const int n = static_cast<int>(x.size());
  const int ncells = nx_ * ny_ * nz_;
  // Counting sort of grains into cells (ascending index within a cell).
  cell_of_.resize(n);
  cell_start_.assign(ncells + 1, 0);
  for (int i = 0; i < n; ++i) {
    int cx, cy, cz;
    cell_of_[i] = cell_index(x[i], cx, cy, cz);
    ++cell_start_[cell_of_[i] + 1];
  }
  for (int c = 0; c < ncells; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_items_.resize(n);
  {
    std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (int i = 0; i < n; ++i) cell_items_[fill[cell_of_[i]]++] = i;
  }

  new_offset_.assign(1, 0);
  new_partner_.clear();
  new_spring_.clear();
  // Rows of grains that existed at the last build keep their springs.
  const int old_rows = static_cast<int>(offset_.size()) - 1;
  for (int i = 0; i < n; ++i) {
    const size_t row_start = new_partner_.size();
    int cx, cy, cz;
    cell_index(x[i], cx, cy, cz);
    for (int dz = -1; dz <= 1; ++dz) {
      const int z = cz + dz;
      if (z < 0 || z >= nz_) continue;
      for (int dy = -1; dy <= 1; ++dy) {
        const int y = cy + dy;
        if (y < 0 || y >= ny_) continue;
        for (int dx = -1; dx <= 1; ++dx) {
          const int xx = cx + dx;
          if (xx < 0 || xx >= nx_) continue;
          const int c = (z * ny_ + y) * nx_ + xx;
          for (int k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
            const int j = cell_items_[k];
            if (j <= i) continue;
            const double cut = radius[i] + radius[j] + skin_;
            if ((x[i] - x[j]).squaredNorm() < cut * cut) new_partner_.push_back(j);
          }
        }
      }
    }
    std::sort(new_partner_.begin() + static_cast<long>(row_start), new_partner_.end());
    // Carry springs over from the old row (both rows sorted: one merge pass).
    int k_old = i < old_rows ? offset_[i] : 0;
    const int k_old_end = i < old_rows ? offset_[i + 1] : 0;
    for (size_t k = row_start; k < new_partner_.size(); ++k) {
      while (k_old < k_old_end && partner_[k_old] < new_partner_[k]) ++k_old;
      const bool kept = k_old < k_old_end && partner_[k_old] == new_partner_[k];
      new_spring_.push_back(kept ? spring_[k_old] : Vec3::Zero());
    }
    new_offset_.push_back(static_cast<int>(new_partner_.size()));
  }
  offset_.swap(new_offset_);
  partner_.swap(new_partner_);
  spring_.swap(new_spring_);
  x_ref_ = x;
  ++builds_;
}

void NeighborList::restore(State s) {
  offset_ = std::move(s.offset);
  partner_ = std::move(s.partner);
  spring_ = std::move(s.spring);
  x_ref_ = std::move(s.x_ref);
}

}  // namespace drumseg::sim
