#include "neighbor_list.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace drumseg::sim {

namespace {
// row_of[k] = i for the entries [offset[i], offset[i + 1]) of rows [lo, hi).
void mark_rows(const std::vector<int>& offset, int lo, int hi, std::vector<int>& row_of) {
  for (int i = lo; i < hi; ++i) std::fill(row_of.begin() + offset[i], row_of.begin() + offset[i + 1], i);
}
}  // namespace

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
  if (stale_ || x_ref_.size() != x.size()) return true;
  const double limit2 = rebuild_distance2();
  for (size_t i = 0; i < x.size(); ++i)
    if ((x[i] - x_ref_[i]).squaredNorm() > limit2) return true;
  return false;
}

void NeighborList::assign_slabs(const std::vector<Vec3>& x, int slabs) {
  const int n = static_cast<int>(x.size());
  slab_of_.assign(n, 0);
  if (slabs > 1 && n > 0) {
    std::vector<double> xs(n), bound(slabs - 1);
    for (int i = 0; i < n; ++i) xs[i] = x[i].x();
    auto from = xs.begin();
    for (int s = 1; s < slabs; ++s) {  // equal counts: the (s n / slabs)-th smallest x
      const auto at = xs.begin() + static_cast<long>(s) * n / slabs;
      std::nth_element(from, at, xs.end());
      bound[s - 1] = *at;
      from = at;
    }
    for (int s = 1; s + 1 < slabs; ++s) bound[s] = std::max(bound[s], bound[s - 1] + cell_size_);
    for (int i = 0; i < n; ++i)
      slab_of_[i] = static_cast<int>(std::upper_bound(bound.begin(), bound.end(), x[i].x()) - bound.begin());
  }
  slab_start_.assign(slabs + 1, 0);
  for (int i = 0; i < n; ++i) ++slab_start_[slab_of_[i] + 1];
  for (int s = 0; s < slabs; ++s) slab_start_[s + 1] += slab_start_[s];
  slab_grains_.resize(n);
  std::vector<int> fill(slab_start_.begin(), slab_start_.end() - 1);
  for (int i = 0; i < n; ++i) slab_grains_[fill[slab_of_[i]]++] = i;
}

Vec3 NeighborList::old_spring(int i, int j, int& k_old, int k_old_end) const {
  while (k_old < k_old_end && partner_[k_old] < j) ++k_old;
  if (k_old < k_old_end && partner_[k_old] == j) return spring_[k_old];
  // The pair may have been listed in j's row: the spring as seen from j.
  if (j < rows()) {
    const auto b = partner_.begin() + offset_[j], e = partner_.begin() + offset_[j + 1];
    const auto it = std::lower_bound(b, e, i);
    if (it != e && *it == i) return -spring_[it - partner_.begin()];
  }
  return Vec3::Zero();
}

void NeighborList::build_rows(const std::vector<Vec3>& x, const std::vector<double>& radius, int lo, int hi,
                              std::vector<int>& partner, std::vector<Vec3>& spring) {
  partner.clear();
  spring.clear();
  const int old_rows = rows();
  const int* start = cell_start_.data();
  const int* items = cell_items_.data();
  const long* key = cell_key_.data();
  const Vec3* pos = cell_x_.data();
  const double* rad = cell_r_.data();
  for (int i = lo; i < hi; ++i) {
    const size_t row_start = partner.size();
    const long key_i = static_cast<long>(slab_of_[i]) * x.size() + i;
    const Vec3 xi = x[i];
    const double ri = radius[i] + skin_;
    const int c = cell_of_[i], cx = c % nx_, cy = c / nx_ % ny_, cz = c / (nx_ * ny_);
    // The three cells dx = -1, 0, 1 of a (y, z) row are one range of the cell order.
    const int x_lo = std::max(cx - 1, 0), x_hi = std::min(cx + 1, nx_ - 1);
    for (int z = std::max(cz - 1, 0); z <= std::min(cz + 1, nz_ - 1); ++z)
      for (int y = std::max(cy - 1, 0); y <= std::min(cy + 1, ny_ - 1); ++y) {
        const int row = (z * ny_ + y) * nx_;
        const int k0 = start[row + x_lo], k1 = start[row + x_hi + 1];
        // Every candidate written at the end, the end moved on only for a
        // listed one: no branch on outcomes a predictor cannot learn.
        size_t end = partner.size();
        partner.resize(end + static_cast<size_t>(k1 - k0));
        int* out = partner.data();
        for (int k = k0; k < k1; ++k) {
          const double cut = ri + rad[k];
          // The pair belongs to the row of the grain first in (slab, index) order.
          const bool listed = (key[k] > key_i) & ((xi - pos[k]).squaredNorm() < cut * cut);
          out[end] = items[k];
          end += listed;
        }
        partner.resize(end);
      }
    std::sort(partner.begin() + static_cast<long>(row_start), partner.end());
    // Springs from the old rows (row i sorted like the new one: one merge pass).
    int k_old = i < old_rows ? offset_[i] : 0;
    const int k_old_end = i < old_rows ? offset_[i + 1] : 0;
    for (size_t k = row_start; k < partner.size(); ++k) spring.push_back(old_spring(i, partner[k], k_old, k_old_end));
    new_offset_[i + 1] = static_cast<int>(partner.size() - row_start);
  }
}

void NeighborList::build(const std::vector<Vec3>& x, const std::vector<double>& radius, int slabs, int threads) {
  if (slabs < 1) throw std::invalid_argument("NeighborList: slabs must be >= 1");
  const int nt = std::max(1, std::min(threads, static_cast<int>(x.size()) / 256 + 1));
#pragma omp parallel num_threads(nt) if (nt > 1)
  build_in_team(x, radius, slabs);
}

void NeighborList::prepare_build(const std::vector<Vec3>& x, const std::vector<double>& radius, int slabs, int team) {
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
  assign_slabs(x, slabs);
  // Positions, radii and (slab, index) keys in cell order, for the row search.
  cell_x_.resize(n);
  cell_r_.resize(n);
  cell_key_.resize(n);
  for (int k = 0; k < n; ++k) {
    const int j = cell_items_[k];
    cell_x_[k] = x[j];
    cell_r_[k] = radius[j];
    cell_key_[k] = static_cast<long>(slab_of_[j]) * n + j;
  }

  thread_partner_.resize(team);
  thread_spring_.resize(team);
  new_offset_.assign(n + 1, 0);
}

// Each thread builds the rows of a contiguous range of grains into its own
// buffer; the buffers are then copied in order, so the list is the same for
// any number of threads.
void NeighborList::build_in_team(const std::vector<Vec3>& x, const std::vector<double>& radius, int slabs) {
  const int n = static_cast<int>(x.size());
  const int t = omp_get_thread_num(), team = omp_get_num_threads();
#pragma omp single
  prepare_build(x, radius, slabs, team);
  const int lo = static_cast<int>(static_cast<long>(n) * t / team);
  const int hi = static_cast<int>(static_cast<long>(n) * (t + 1) / team);
  // The thread's buffers as locals while it fills them: vector objects side by
  // side in thread_partner_ share a cache line, and every push_back would
  // pull it from the other core.
  std::vector<int> partner = std::move(thread_partner_[t]);
  std::vector<Vec3> spring = std::move(thread_spring_[t]);
  build_rows(x, radius, lo, hi, partner, spring);
#pragma omp barrier
#pragma omp single
  {
    for (int i = 0; i < n; ++i) new_offset_[i + 1] += new_offset_[i];
    new_partner_.resize(new_offset_[n]);
    new_spring_.resize(new_offset_[n]);
    new_row_of_.resize(new_offset_[n]);
  }
  std::copy(partner.begin(), partner.end(), new_partner_.begin() + new_offset_[lo]);
  std::copy(spring.begin(), spring.end(), new_spring_.begin() + new_offset_[lo]);
  mark_rows(new_offset_, lo, hi, new_row_of_);
  thread_partner_[t] = std::move(partner);
  thread_spring_[t] = std::move(spring);
#pragma omp barrier
#pragma omp single
  {
    offset_.swap(new_offset_);
    partner_.swap(new_partner_);
    spring_.swap(new_spring_);
    row_of_.swap(new_row_of_);
    x_ref_ = x;
    stale_ = false;
    ++builds_;
  }
}

bool NeighborList::rows_fit_slabs() const {
  if (rows() != static_cast<int>(x_ref_.size())) return false;
  for (int i = 0; i < rows(); ++i)
    for (int k = row_begin(i); k < row_end(i); ++k) {
      const int j = partner_[k];  // in [0, rows()): restore() checked
      const int si = slab_of_[i], sj = slab_of_[j];
      if (sj < si || sj > si + 1 || (sj == si && j <= i)) return false;
    }
  return true;
}

void NeighborList::restore(State s, int slabs) {
  if (slabs < 1) throw std::invalid_argument("NeighborList: slabs must be >= 1");
  offset_ = std::move(s.offset);
  partner_ = std::move(s.partner);
  spring_ = std::move(s.spring);
  x_ref_ = std::move(s.x_ref);
  if (offset_.empty()) offset_.assign(1, 0);
  const int entries = static_cast<int>(partner_.size());
  bool ordered = offset_.front() == 0 && offset_.back() == entries && spring_.size() == partner_.size();
  for (int i = 0; ordered && i < rows(); ++i) ordered = offset_[i] <= offset_[i + 1];
  for (int k = 0; ordered && k < entries; ++k) ordered = partner_[k] >= 0 && partner_[k] < rows();
  if (!ordered) throw std::invalid_argument("neighbour list: the row offsets, partners or springs do not fit together");
  row_of_.resize(entries);
  mark_rows(offset_, 0, rows(), row_of_);
  assign_slabs(x_ref_, slabs);
  stale_ = !rows_fit_slabs();
}

NeighborList::State NeighborList::renumbered(const State& s, const std::vector<int>& new_index) {
  const int n = static_cast<int>(new_index.size());
  State out;
  if (s.offset.size() != static_cast<size_t>(n) + 1) {  // no list of these grains: nothing to keep but x_ref
    out.offset.assign(1, 0);
    return out;
  }
  for (int o = 0; o < n; ++o)
    if (s.offset[o] < 0 || s.offset[o] > s.offset[o + 1] || s.offset[o + 1] > static_cast<int>(s.partner.size()))
      throw std::invalid_argument("neighbour list: bad row offsets");
  if (s.spring.size() != s.partner.size()) throw std::invalid_argument("neighbour list: springs do not match the pairs");
  for (const int j : s.partner)
    if (j < 0 || j >= n) throw std::invalid_argument("neighbour list: a partner index is out of range");
  std::vector<int> old_of(n);
  for (int o = 0; o < n; ++o) old_of[new_index[o]] = o;
  out.offset.assign(n + 1, 0);
  for (int p = 0; p < n; ++p) out.offset[p + 1] = out.offset[p] + s.offset[old_of[p] + 1] - s.offset[old_of[p]];
  out.partner.resize(s.partner.size());
  out.spring.resize(s.spring.size());
  std::vector<std::pair<int, Vec3>> row;
  for (int p = 0; p < n; ++p) {
    const int o = old_of[p];
    row.clear();
    for (int k = s.offset[o]; k < s.offset[o + 1]; ++k) row.emplace_back(new_index[s.partner[k]], s.spring[k]);
    std::sort(row.begin(), row.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (size_t q = 0; q < row.size(); ++q) {
      out.partner[out.offset[p] + q] = row[q].first;
      out.spring[out.offset[p] + q] = row[q].second;
    }
  }
  if (s.x_ref.size() == static_cast<size_t>(n)) {
    out.x_ref.resize(n);
    for (int o = 0; o < n; ++o) out.x_ref[new_index[o]] = s.x_ref[o];
  }
  return out;
}

std::vector<int> NeighborList::spatial_order(const std::vector<Vec3>& x) const {
  const int n = static_cast<int>(x.size());
  std::vector<int> key(n), start(static_cast<size_t>(nx_) * ny_ * nz_ + 1, 0), order(n);
  for (int i = 0; i < n; ++i) {
    int cx, cy, cz;
    cell_index(x[i], cx, cy, cz);
    key[i] = (cx * nz_ + cz) * ny_ + cy;
    ++start[key[i] + 1];
  }
  for (size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
  for (int i = 0; i < n; ++i) order[start[key[i]]++] = i;
  return order;
}

}  // namespace drumseg::sim
