// GrainStore: the one owner of the per-grain arrays of a simulation — what
// each grain is (species, radius, mass and the inverses the step needs),
// its motion and forces, its wall springs and last wall forces — so that
// adding a grain, renumbering the grains and the arrays a checkpoint holds
// are each written once. Structure of arrays, in the simulation's inner
// numbering; the force loops read the arrays they need directly.
#pragma once

#include <vector>

#include "contact.h"
#include "drum.h"

namespace drumseg::sim {

struct GrainStore {
  std::vector<int> species;
  std::vector<double> radius, mass, inv_mass, inv_inertia;
  std::vector<Vec3> x, v, w, f, torque;
  std::vector<Vec3> wall_spring;         // kWallCount per grain, in WallId order
  std::vector<double> wall_fn, wall_ftau;  // cylinder contact of the last recorded evaluation
  std::vector<double> wall_slip;           // ... its slip velocity [m/s], ccw +
  std::vector<char> wall_sliding;          // ... at the Coulomb cap

  int size() const { return static_cast<int>(x.size()); }

  // Appends a grain of radius r and density rho (mass 4/3 pi r^3 rho,
  // I = 2/5 m r^2), with no force, torque or wall spring yet.
  void append(int species_id, double r, double rho, const Vec3& position, const Vec3& velocity,
              const Vec3& angular_velocity);

  // Renumbers: new slot k takes old slot from[k] (a permutation).
  void permute(const std::vector<int>& from);
};

}  // namespace drumseg::sim
