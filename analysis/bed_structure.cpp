#include "bed_structure.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace drumseg::analysis {

namespace {

// The blocking scan of the finite values of a series (a frame without
// grains in the layering span, or none away from the walls, gives NaN).
BlockingError window_mean(const std::vector<double>& time, const std::vector<double>& values, int min_blocks,
                          int base_block) {
  std::vector<double> t, v;
  for (size_t k = 0; k < values.size(); ++k) {
    if (!std::isfinite(values[k])) continue;
    t.push_back(time[k]);
    v.push_back(values[k]);
  }
  BlockingOptions o;
  o.min_blocks = min_blocks;
  o.base_block = std::max(1, base_block);
  if (t.size() > 1 && t.back() > t.front()) o.spacing = (t.back() - t.front()) / static_cast<double>(t.size() - 1);
  return blocking_error(v, o);
}

}  // namespace

double lateral_segregation_index(const std::vector<int>& species, const std::vector<double>& x, double R) {
  if (x.size() != species.size()) throw std::invalid_argument("lateral_segregation_index: species and x differ in length");
  if (!(R > 0)) throw std::invalid_argument("lateral_segregation_index: need R > 0");
  double sum[2] = {0, 0};
  long n[2] = {0, 0};
  for (size_t i = 0; i < x.size(); ++i) {
    const int s = species[i] == sim::kHeavy ? 1 : 0;
    sum[s] += x[i];
    ++n[s];
  }
  if (n[0] == 0 || n[1] == 0) return std::numeric_limits<double>::quiet_NaN();
  return (sum[1] / static_cast<double>(n[1]) - sum[0] / static_cast<double>(n[0])) / R;
}

void validate(const BedStructureOptions& o) {
  validate(o.layering);
  validate(o.bond_order);
  if (o.bond_order_frames < 1)
    throw std::invalid_argument("bond_order_frames = " + std::to_string(o.bond_order_frames) + " must be >= 1");
}

BedStructureAverage::BedStructureAverage(const BedStructureOptions& options, double drum_radius, double thickness,
                                         double t_to)
    : options_(options), radius_(drum_radius), thickness_(thickness), t_to_(t_to) {
  validate(options);
}

void BedStructureAverage::add(const io::Frame& fr, const io::GrainTable& grains) {
  time_.push_back(fr.time);
  contrast_.push_back(gap_layering_contrast(fr.y, thickness_, options_.layering));
  lateral_.push_back(lateral_segregation_index(grains.species, fr.x, radius_));
  if (time_.size() == 1) {  // the grid starts at the first frame: at most M points up to t_to
    t_from_ = fr.time;
    const double span = t_to_ - t_from_;
    const int m = options_.bond_order_frames;
    bond_order_interval_ = m > 1 && std::isfinite(span) ? std::max(0.0, span) / (m - 1)
                                                         : std::numeric_limits<double>::infinity();
  }
  // Grid point k is due at t_0 + k (t_to - t_0) / (M - 1), less a rounding error.
  const auto due = [&](long k) {
    return k == 0 ? t_from_ : t_from_ + (static_cast<double>(k) - 1e-9) * bond_order_interval_;
  };
  if (fr.time < due(next_bond_order_)) {
    skipped_ = true;
    return;
  }
  if (bond_order_interval_ > 0)  // the first grid point after this frame
    next_bond_order_ = std::isinf(bond_order_interval_)
                           ? 1
                           : static_cast<long>(std::floor((fr.time - t_from_) / bond_order_interval_ + 1e-9)) + 1;
  const BondOrder b = bond_order(fr.x, fr.y, fr.z, grains.radius, radius_, thickness_, options_.bond_order);
  bond_time_.push_back(fr.time);
  q6_.push_back(b.mean_q6);
  crystalline_.push_back(b.crystalline_fraction);
  counted_.push_back(static_cast<double>(b.grains));
}

BedStructure BedStructureAverage::result(int min_blocks, int frames_per_cycle) const {
  BedStructure s;
  s.options = options_;
  s.layering_bins = gap_layering_bins(thickness_, options_.layering);
  s.gap_layering_contrast = window_mean(time_, contrast_, min_blocks, frames_per_cycle);
  s.lateral_segregation_index = window_mean(time_, lateral_, min_blocks, frames_per_cycle);
  const int bond_base = skipped_ ? 1 : frames_per_cycle;
  s.mean_q6 = window_mean(bond_time_, q6_, min_blocks, bond_base);
  s.crystalline_fraction = window_mean(bond_time_, crystalline_, min_blocks, bond_base);
  double counted = 0;
  for (const double c : counted_) counted += c;
  if (!counted_.empty()) s.bond_order_grains = counted / static_cast<double>(counted_.size());
  return s;
}

}  // namespace drumseg::analysis
