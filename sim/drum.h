// The drum's walls in the drum frame (DESIGN.md): x horizontal, y along the
// axis (plates at y = 0 and y = T_c), z up, circle centre (x, z) = (0, R).
// Each function returns the overlap of a grain of radius r with one wall
// (> 0: in contact) and the wall's unit normal pointing into the grain.
// The wall angle theta = atan2(x, R - z) is 0 at the bottom and positive on
// the right; the counterclockwise tangent at theta is (cos theta, 0, sin theta).
#pragma once

#include <cmath>

#include "contact.h"

namespace drumseg::sim {

enum WallId { kCylinder = 0, kFrontPlate = 1, kBackPlate = 2, kWallCount = 3 };

struct DrumGeometry {
  double radius;     // R
  double thickness;  // T_c

  double cylinder_overlap(const Vec3& x, double r, Vec3& n) const {
    const double dx = x.x(), dz = x.z() - radius;
    const double rho = std::sqrt(dx * dx + dz * dz);
    const double overlap = rho + r - radius;
    if (overlap > 0.0) n = Vec3(-dx / rho, 0.0, -dz / rho);
    return overlap;
  }
  double front_overlap(const Vec3& x, double r, Vec3& n) const {
    n = Vec3(0.0, 1.0, 0.0);
    return r - x.y();
  }
  double back_overlap(const Vec3& x, double r, Vec3& n) const {
    n = Vec3(0.0, -1.0, 0.0);
    return x.y() + r - thickness;
  }
  // Whether any of the three overlaps is positive, without a square root.
  bool touches_wall(const Vec3& x, double r) const {
    const double dx = x.x(), dz = x.z() - radius, inner = radius - r;
    return dx * dx + dz * dz > inner * inner || x.y() < r || x.y() > thickness - r;
  }
  // Wall angle theta of the point of the cylinder nearest to x.
  double wall_angle(const Vec3& x) const { return std::atan2(x.x(), radius - x.z()); }
};

}  // namespace drumseg::sim
