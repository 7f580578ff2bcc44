#include "grain_store.h"

#include <numbers>

namespace drumseg::sim {

void GrainStore::append(int species_id, double r, double rho, const Vec3& position, const Vec3& velocity,
                        const Vec3& angular_velocity) {
  const double m = rho * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  species.push_back(species_id);
  radius.push_back(r);
  mass.push_back(m);
  inv_mass.push_back(1.0 / m);
  inv_inertia.push_back(1.0 / (0.4 * m * r * r));
  x.push_back(position);
  v.push_back(velocity);
  w.push_back(angular_velocity);
  f.push_back(Vec3::Zero());
  torque.push_back(Vec3::Zero());
  for (int k = 0; k < kWallCount; ++k) wall_spring.push_back(Vec3::Zero());
  wall_fn.push_back(0.0);
  wall_ftau.push_back(0.0);
  wall_slip.push_back(0.0);
  wall_sliding.push_back(0);
}

void GrainStore::permute(const std::vector<int>& from) {
  const int n = size();
  auto apply = [&](auto& a) {
    const auto old = a;
    for (int k = 0; k < n; ++k) a[k] = old[from[k]];
  };
  apply(species), apply(radius), apply(mass), apply(inv_mass), apply(inv_inertia);
  apply(x), apply(v), apply(w), apply(f), apply(torque), apply(wall_fn), apply(wall_ftau), apply(wall_slip),
      apply(wall_sliding);
  const std::vector<Vec3> old = wall_spring;
  for (int k = 0; k < n; ++k)
    for (int m = 0; m < kWallCount; ++m) wall_spring[kWallCount * k + m] = old[kWallCount * from[k] + m];
}

}  // namespace drumseg::sim
