// q6 and the crystalline fraction on packings with known answers: the
// addition theorem of Y_6m; FCC (q6 = 0.5745, every grain crystalline) in a
// free block and filling the drum; simple cubic (q6 = 0.3536); a dense
// random packing (q6 0.43 at cutoff 1.2, no crystal) and an ideal gas (no
// crystal, E[q6^2] = 1/N_b);
// the wall mask; the cell list against an O(N^2) neighbour count.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "analysis/bond_order.h"

namespace {

using namespace drumseg::analysis;
constexpr double kPi = std::numbers::pi;
constexpr double kD = 0.004;  // grain diameter [m]

struct Packing {
  std::vector<double> x, y, z, r;
  void add(double px, double py, double pz, double radius = 0.5 * kD) {
    x.push_back(px);
    y.push_back(py);
    z.push_back(pz);
    r.push_back(radius);
  }
  size_t size() const { return x.size(); }
};

// FCC of nearest-neighbour distance d with lattice points (cubic cell a =
// d sqrt(2)) where keep(x, y, z) says so, over [-extent, extent]^3.
template <class Keep>
Packing fcc(double extent, Keep keep, double ox = 0, double oy = 0, double oz = 0) {
  const double a = kD * std::sqrt(2.0);
  const double basis[4][3] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  const int n = static_cast<int>(extent / a) + 1;
  Packing p;
  for (int i = -n; i <= n; ++i)
    for (int j = -n; j <= n; ++j)
      for (int k = -n; k <= n; ++k)
        for (const auto& b : basis) {
          const double px = ox + (i + b[0]) * a, py = oy + (j + b[1]) * a, pz = oz + (k + b[2]) * a;
          if (keep(px, py, pz)) p.add(px, py, pz);
        }
  return p;
}

// Grains at least `margin` inside the cube [lo, hi]^3.
std::vector<bool> inside_cube(const Packing& p, double lo, double hi, double margin) {
  std::vector<bool> in(p.size());
  for (size_t i = 0; i < p.size(); ++i)
    in[i] = p.x[i] >= lo + margin && p.x[i] <= hi - margin && p.y[i] >= lo + margin && p.y[i] <= hi - margin &&
            p.z[i] >= lo + margin && p.z[i] <= hi - margin;
  return in;
}

TEST(SphericalHarmonics6, AdditionTheoremAndPole) {
  // sum_{m=-6..6} |Y_6m(u)|^2 = 13 / (4 pi) for every direction: each K_m and
  // derivative of P_6 enters, a wrong one makes the sum depend on u.
  std::mt19937 rng(3);
  std::normal_distribution<double> g;
  for (int k = 0; k < 200; ++k) {
    double u[3] = {g(rng), g(rng), g(rng)};
    const double n = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    const auto y = spherical_harmonics_6(u[0] / n, u[1] / n, u[2] / n);
    double s = std::norm(y[0]);
    for (size_t m = 1; m < 7; ++m) s += 2 * std::norm(y[m]);
    EXPECT_NEAR(s, 13 / (4 * kPi), 1e-12);
  }
  const auto pole = spherical_harmonics_6(0, 0, 1);
  EXPECT_NEAR(pole[0].real(), std::sqrt(13 / (4 * kPi)), 1e-12);
  for (size_t m = 1; m < 7; ++m) EXPECT_EQ(std::abs(pole[m]), 0.0);
  // |Y_66| on the equator: sqrt(13 * 12! / (4 pi)) / (2^6 6!) = (1/64) sqrt(3003 / pi).
  EXPECT_NEAR(std::abs(spherical_harmonics_6(1, 0, 0)[6]), std::sqrt(3003 / kPi) / 64, 1e-12);
}

TEST(BondOrder, FccBlockHasTheLatticeQ6AndIsAllCrystalline) {
  const double half = 6 * kD;
  const Packing p = fcc(half, [&](double x, double y, double z) {
    return std::abs(x) <= half && std::abs(y) <= half && std::abs(z) <= half;
  });
  const LocalBondOrder local = local_bond_order(p.x, p.y, p.z, p.r);
  // Grains 1.2 d inside the block have all 12 neighbours.
  const std::vector<bool> inner = inside_cube(p, -half, half, 1.2 * kD);
  long n = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    if (!inner[i]) continue;
    ++n;
    EXPECT_EQ(local.neighbours[i], 12) << i;
    EXPECT_NEAR(local.q6[i], 0.57452, 5e-5) << i;
  }
  ASSERT_GT(n, 300);
  const BondOrder b = bond_order(local, inner);
  EXPECT_EQ(b.grains, n);
  EXPECT_NEAR(b.mean_q6, 0.57452, 5e-5);
  EXPECT_DOUBLE_EQ(b.crystalline_fraction, 1.0);
  // The lattice turned by an arbitrary rotation has the same q6.
  const double c = std::cos(0.7), s = std::sin(0.7), c2 = std::cos(1.9), s2 = std::sin(1.9);
  Packing q;
  for (size_t i = 0; i < p.size(); ++i) {
    const double x1 = c * p.x[i] - s * p.y[i], y1 = s * p.x[i] + c * p.y[i];
    q.add(x1, c2 * y1 - s2 * p.z[i], s2 * y1 + c2 * p.z[i]);
  }
  const BondOrder turned = bond_order(local_bond_order(q.x, q.y, q.z, q.r), inner);
  EXPECT_NEAR(turned.mean_q6, 0.57452, 5e-5);
  EXPECT_DOUBLE_EQ(turned.crystalline_fraction, 1.0);
}

TEST(BondOrder, SimpleCubicQ6) {
  Packing p;
  for (int i = -5; i <= 5; ++i)
    for (int j = -5; j <= 5; ++j)
      for (int k = -5; k <= 5; ++k) p.add(i * kD, j * kD, k * kD);
  const LocalBondOrder local = local_bond_order(p.x, p.y, p.z, p.r);
  const BondOrder b = bond_order(local, inside_cube(p, -5 * kD, 5 * kD, 1.1 * kD));
  EXPECT_NEAR(b.mean_q6, 0.35355, 5e-5);  // sqrt(1/8)
  // Six neighbours: never the seven solid-like bonds of a crystalline grain.
  EXPECT_DOUBLE_EQ(b.crystalline_fraction, 0.0);
}

TEST(BondOrder, FccFillingTheDrumIsCrystallineAwayFromTheWalls) {
  const double R = 0.05, T = 0.02, r = 0.5 * kD;
  // (100) planes at y = 2, 4.83, ..., 16.1 mm; points inside the cylinder.
  Packing p = fcc(
      R, [&](double x, double y, double z) { return std::hypot(x, z - R) <= R - r && y >= r && y <= T - r; }, 0, r, R);
  ASSERT_GT(p.size(), 2500u);
  const BondOrder b = bond_order(p.x, p.y, p.z, p.r, R, T);
  // Counted: 4 of the 6 planes, within R - d of the axis.
  EXPECT_GT(b.grains, 1500);
  EXPECT_LT(b.grains, static_cast<long>(p.size()) * 3 / 4);
  EXPECT_GT(b.crystalline_fraction, 0.97);
  EXPECT_NEAR(b.mean_q6, 0.5745, 0.01);
}

TEST(BondOrder, WallMaskExcludesOneDiameterFromCylinderAndPlates) {
  const double R = 0.05, T = 0.02;
  Packing p;
  p.add(0, 0.01, R);                      // centre of the drum: counted
  p.add(0, 0.0039, R);                    // 3.9 mm from the front plate
  p.add(0, T - 0.0041, R);                // 4.1 mm from the back plate: counted
  p.add(R - 0.0039, 0.01, R);             // 3.9 mm from the cylinder
  p.add(0, 0.01, 0.0041);                 // 4.1 mm above the bottom: counted
  p.add(0, 0.01, 2 * R - 0.0039);         // near the top of the cylinder
  const std::vector<bool> away = away_from_walls(p.x, p.y, p.z, p.r, R, T);
  EXPECT_EQ(away, (std::vector<bool>{true, false, true, false, true, false}));
  EXPECT_EQ(away_from_walls(p.x, p.y, p.z, p.r, R, T, 0.0), std::vector<bool>(6, true));
}

// Overlaps of random points pushed apart (Jacobi steps) in a hard cube: a
// fast quench, amorphous, at packing fraction ~0.6; radii +-5 %.
Packing dense_random(double side, double packing, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1), spread(0.95, 1.05);
  const int n = static_cast<int>(packing * side * side * side / (kPi / 6 * kD * kD * kD));
  Packing p;
  for (int i = 0; i < n; ++i) {
    const double r = 0.5 * kD * spread(rng);
    p.add(r + (side - 2 * r) * u(rng), r + (side - 2 * r) * u(rng), r + (side - 2 * r) * u(rng), r);
  }
  std::vector<double> dx(p.size()), dy(p.size()), dz(p.size());
  for (int it = 0; it < 400; ++it) {
    std::fill(dx.begin(), dx.end(), 0.0);
    std::fill(dy.begin(), dy.end(), 0.0);
    std::fill(dz.begin(), dz.end(), 0.0);
    double worst = 0;
    for (size_t i = 0; i < p.size(); ++i)
      for (size_t j = i + 1; j < p.size(); ++j) {
        const double ex = p.x[j] - p.x[i], ey = p.y[j] - p.y[i], ez = p.z[j] - p.z[i];
        const double d2 = ex * ex + ey * ey + ez * ez, contact = p.r[i] + p.r[j];
        if (d2 >= contact * contact) continue;
        const double d = std::sqrt(d2), push = 0.5 * (contact - d) / d;
        worst = std::max(worst, (contact - d) / contact);
        dx[i] -= push * ex, dy[i] -= push * ey, dz[i] -= push * ez;
        dx[j] += push * ex, dy[j] += push * ey, dz[j] += push * ez;
      }
    for (size_t i = 0; i < p.size(); ++i) {
      p.x[i] = std::clamp(p.x[i] + dx[i], p.r[i], side - p.r[i]);
      p.y[i] = std::clamp(p.y[i] + dy[i], p.r[i], side - p.r[i]);
      p.z[i] = std::clamp(p.z[i] + dz[i], p.r[i], side - p.r[i]);
    }
    if (worst < 0.01) break;
  }
  return p;
}

TEST(BondOrder, DenseRandomPackingIsNotCrystalline) {
  const double side = 10 * kD;
  const Packing p = dense_random(side, 0.6, 11);
  const LocalBondOrder local = local_bond_order(p.x, p.y, p.z, p.r);
  const std::vector<bool> inner = inside_cube(p, 0, side, 1.5 * kD);
  const BondOrder b = bond_order(local, inner);
  ASSERT_GT(b.grains, 300);
  double neighbours = 0;
  for (size_t i = 0; i < p.size(); ++i)
    if (inner[i]) neighbours += local.neighbours[i];
  neighbours /= static_cast<double>(b.grains);
  EXPECT_GT(neighbours, 6.0);  // dense: the first shell is there
  // 0.43 at cutoff 1.2 (10 neighbours), against FCC's 0.5745 and 1/sqrt(10)
  // = 0.32 for random bond directions.
  EXPECT_LT(b.mean_q6, 0.45);
  EXPECT_GT(b.mean_q6, 0.35);
  EXPECT_LT(b.crystalline_fraction, 0.05);
}

TEST(BondOrder, IdealGasIsNotCrystallineAndItsBondsAreRandom) {
  std::mt19937 rng(5);
  const double side = 12 * kD;
  std::uniform_real_distribution<double> u(0, side);
  Packing p;
  for (int i = 0; i < 1700; ++i) p.add(u(rng), u(rng), u(rng));  // ~1 per d^3: ~7 neighbours each
  const LocalBondOrder local = local_bond_order(p.x, p.y, p.z, p.r);
  const std::vector<bool> inner = inside_cube(p, 0, side, 1.5 * kD);
  const BondOrder b = bond_order(local, inner);
  ASSERT_GT(b.grains, 500);
  EXPECT_LT(b.crystalline_fraction, 0.02);
  // Independent uniform bond directions: E[q6^2] = 1 / N_b exactly (the
  // cross terms of |sum_j Y_6m|^2 average to zero, each |Y_6m|^2 to 1/(4 pi)).
  double s = 0;
  long n = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    if (!inner[i] || local.neighbours[i] == 0) continue;
    s += local.q6[i] * local.q6[i] * local.neighbours[i];
    ++n;
  }
  EXPECT_NEAR(s / static_cast<double>(n), 1.0, 0.06);
}

TEST(BondOrder, CellListFindsEveryNeighbourOfAnOnNSquaredSearch) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-0.02, 0.02), rad(0.0015, 0.0025);
  Packing p;
  for (int i = 0; i < 600; ++i) p.add(u(rng), u(rng), 0.5 * u(rng), rad(rng));
  p.add(1.0, 0.0, 0.0);    // a far outlier
  p.add(NAN, 0.0, 0.0);    // no position: no neighbours
  const LocalBondOrder local = local_bond_order(p.x, p.y, p.z, p.r);
  for (size_t i = 0; i < p.size(); ++i) {
    int n = 0;
    for (size_t j = 0; j < p.size(); ++j) {
      if (j == i) continue;
      const double d = std::sqrt(std::pow(p.x[j] - p.x[i], 2) + std::pow(p.y[j] - p.y[i], 2) +
                                 std::pow(p.z[j] - p.z[i], 2));
      n += d < 1.2 * (p.r[i] + p.r[j]) ? 1 : 0;
    }
    EXPECT_EQ(local.neighbours[i], n) << i;
  }
  EXPECT_TRUE(std::isnan(local.q6.back()));
  EXPECT_TRUE(std::isnan(local.q6[p.size() - 2]));  // the outlier has no neighbour
}

TEST(BondOrder, BadOptionsAndInputsThrow) {
  const std::vector<double> v{0.0}, r{0.002};
  BondOrderOptions o;
  o.cutoff = 0;
  EXPECT_THROW(local_bond_order(v, v, v, r, o), std::invalid_argument);
  o = {};
  o.min_solid_bonds = 0;
  EXPECT_THROW(local_bond_order(v, v, v, r, o), std::invalid_argument);
  EXPECT_THROW(local_bond_order(v, v, {0.0, 1.0}, r), std::invalid_argument);
  EXPECT_THROW(local_bond_order(v, v, v, {0.0}), std::invalid_argument);
  const BondOrder none = bond_order(local_bond_order(v, v, v, r), std::vector<bool>{false});
  EXPECT_EQ(none.grains, 0);
  EXPECT_TRUE(std::isnan(none.mean_q6));
  EXPECT_TRUE(std::isnan(none.crystalline_fraction));
}

}  // namespace
