#include "bond_order.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

namespace drumseg::analysis {

namespace {

using Harmonics = std::array<std::complex<double>, 7>;

constexpr double kInf = std::numeric_limits<double>::infinity();

// (6-m)!/(6+m)!, in the normalisation of Y_6m.
constexpr double kFactorialRatio[7] = {1.0,         1.0 / 42,       1.0 / 1680,     1.0 / 60480,
                                       1.0 / 1814400, 1.0 / 39916800, 1.0 / 479001600};

// K_m = sqrt(13/(4 pi) (6-m)!/(6+m)!).
const std::array<double, 7> kNorm = [] {
  std::array<double, 7> k{};
  for (size_t m = 0; m < 7; ++m) k[m] = std::sqrt(13.0 / (4 * std::numbers::pi) * kFactorialRatio[m]);
  return k;
}();

// A cell list over the finite positions: cells at least `h` wide, so that
// any pair closer than h lies in the same or adjacent cells. Every finite
// grain is in exactly one cell; `items` holds the grains of cell c at
// [start[c], start[c+1]).
struct CellList {
  double x0 = 0, y0 = 0, z0 = 0, h = 1;
  int nx = 1, ny = 1, nz = 1;
  std::vector<int> cell_of, start, items;

  CellList(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& z, double width) {
    const size_t n = x.size();
    double lo[3] = {kInf, kInf, kInf}, hi[3] = {-kInf, -kInf, -kInf};
    for (size_t i = 0; i < n; ++i) {
      if (!finite(x, y, z, i)) continue;
      const double p[3] = {x[i], y[i], z[i]};
      for (int a = 0; a < 3; ++a) {
        lo[a] = std::min(lo[a], p[a]);
        hi[a] = std::max(hi[a], p[a]);
      }
    }
    cell_of.assign(n, -1);
    if (!(lo[0] <= hi[0])) {  // no finite grain
      start.assign(2, 0);
      return;
    }
    x0 = lo[0];
    y0 = lo[1];
    z0 = lo[2];
    // Far outliers would make a huge sparse grid: widen the cells instead.
    const double cap = 8.0 * static_cast<double>(n) + 64.0;
    h = width;
    for (;;) {
      const double c[3] = {std::floor((hi[0] - lo[0]) / h) + 1, std::floor((hi[1] - lo[1]) / h) + 1,
                           std::floor((hi[2] - lo[2]) / h) + 1};
      if (c[0] * c[1] * c[2] <= cap) {
        nx = static_cast<int>(c[0]);
        ny = static_cast<int>(c[1]);
        nz = static_cast<int>(c[2]);
        break;
      }
      h *= 1.5;
    }
    const size_t cells = static_cast<size_t>(nx) * ny * nz;
    start.assign(cells + 1, 0);
    for (size_t i = 0; i < n; ++i) {
      if (!finite(x, y, z, i)) continue;
      cell_of[i] = index(axis(x[i], x0, nx), axis(y[i], y0, ny), axis(z[i], z0, nz));
      ++start[static_cast<size_t>(cell_of[i]) + 1];
    }
    for (size_t c = 0; c < cells; ++c) start[c + 1] += start[c];
    items.resize(static_cast<size_t>(start[cells]));
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (size_t i = 0; i < n; ++i)
      if (cell_of[i] >= 0) items[static_cast<size_t>(fill[static_cast<size_t>(cell_of[i])]++)] = static_cast<int>(i);
  }

  static bool finite(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& z,
                     size_t i) {
    return std::isfinite(x[i]) && std::isfinite(y[i]) && std::isfinite(z[i]);
  }
  int axis(double v, double origin, int cells) const {
    return std::clamp(static_cast<int>((v - origin) / h), 0, cells - 1);
  }
  int index(int i, int j, int k) const { return (k * ny + j) * nx + i; }
};

}  // namespace

void validate(const BondOrderOptions& o) {
  if (!(o.cutoff > 0 && o.cutoff <= 10))
    throw std::invalid_argument("bond order cutoff = " + std::to_string(o.cutoff) + " must be in (0, 10]");
  if (!(o.solid_bond_threshold >= -1 && o.solid_bond_threshold <= 1))
    throw std::invalid_argument("bond order solid_bond_threshold = " + std::to_string(o.solid_bond_threshold) +
                                " must be in [-1, 1]");
  if (o.min_solid_bonds < 1)
    throw std::invalid_argument("bond order min_solid_bonds = " + std::to_string(o.min_solid_bonds) + " must be >= 1");
  if (!(o.wall_exclusion >= 0))
    throw std::invalid_argument("bond order wall_exclusion = " + std::to_string(o.wall_exclusion) + " must be >= 0");
}

std::array<std::complex<double>, 7> spherical_harmonics_6(double ux, double uy, double uz) {
  // Y_6m = K_m (d^m P_6 / dc^m)(c) (ux + i uy)^m, c = cos(theta) = uz: the
  // (sin theta)^m e^{i m phi} of P_6^m(c) e^{i m phi} is (ux + i uy)^m. The
  // Condon-Shortley sign (-1)^m is left out: it cancels in |q6m|^2 and in
  // q6m(i) q6m(j)*.
  const double c = uz, c2 = c * c, c3 = c2 * c, c4 = c2 * c2;
  const double d[7] = {(231 * c4 * c2 - 315 * c4 + 105 * c2 - 5) / 16,
                       (693 * c4 * c - 630 * c3 + 105 * c) / 8,
                       (3465 * c4 - 1890 * c2 + 105) / 8,
                       (3465 * c3 - 945 * c) / 2,
                       (10395 * c2 - 945) / 2,
                       10395 * c,
                       10395};
  const std::complex<double> w(ux, uy);
  std::complex<double> wm(1.0, 0.0);
  Harmonics y;
  for (int m = 0; m <= 6; ++m) {
    y[static_cast<size_t>(m)] = kNorm[static_cast<size_t>(m)] * d[m] * wm;
    wm *= w;
  }
  return y;
}

LocalBondOrder local_bond_order(const std::vector<double>& x, const std::vector<double>& y,
                                const std::vector<double>& z, const std::vector<double>& radius,
                                const BondOrderOptions& o) {
  validate(o);
  const size_t n = x.size();
  if (y.size() != n || z.size() != n || radius.size() != n)
    throw std::invalid_argument("local_bond_order: x, y, z and radius differ in length");
  double r_max = 0;
  for (const double r : radius) {
    if (!(r > 0) || !std::isfinite(r)) throw std::invalid_argument("local_bond_order: a radius is not > 0");
    r_max = std::max(r_max, r);
  }
  LocalBondOrder out;
  out.q6.assign(n, std::numeric_limits<double>::quiet_NaN());
  out.neighbours.assign(n, 0);
  out.solid_bonds.assign(n, 0);
  if (n == 0) return out;

  const CellList cells(x, y, z, o.cutoff * 2 * r_max);
  std::vector<Harmonics> q(n, Harmonics{});
  std::vector<std::pair<int, int>> bonds;
  bonds.reserve(7 * n);
  for (size_t i = 0; i < n; ++i) {
    if (cells.cell_of[i] < 0) continue;
    const int ci = cells.axis(x[i], cells.x0, cells.nx), cj = cells.axis(y[i], cells.y0, cells.ny),
              ck = cells.axis(z[i], cells.z0, cells.nz);
    for (int k = std::max(0, ck - 1); k <= std::min(cells.nz - 1, ck + 1); ++k)
      for (int j = std::max(0, cj - 1); j <= std::min(cells.ny - 1, cj + 1); ++j)
        for (int a = std::max(0, ci - 1); a <= std::min(cells.nx - 1, ci + 1); ++a) {
          const size_t c = static_cast<size_t>(cells.index(a, j, k));
          for (int s = cells.start[c]; s < cells.start[c + 1]; ++s) {
            const size_t b = static_cast<size_t>(cells.items[static_cast<size_t>(s)]);
            if (b <= i) continue;  // each pair once
            const double dx = x[b] - x[i], dy = y[b] - y[i], dz = z[b] - z[i];
            const double d2 = dx * dx + dy * dy + dz * dz;
            const double reach = o.cutoff * (radius[i] + radius[b]);
            if (d2 >= reach * reach || d2 == 0) continue;
            const double inv = 1 / std::sqrt(d2);
            // Y_6m(-u) = Y_6m(u) (even l): the same term for both ends.
            const Harmonics h = spherical_harmonics_6(dx * inv, dy * inv, dz * inv);
            for (size_t m = 0; m < 7; ++m) {
              q[i][m] += h[m];
              q[b][m] += h[m];
            }
            ++out.neighbours[i];
            ++out.neighbours[b];
            bonds.emplace_back(static_cast<int>(i), static_cast<int>(b));
          }
        }
  }
  // sum over m = -6..6 of |q6m|^2 = |q60|^2 + 2 sum_{m>0} |q6m|^2.
  std::vector<double> norm(n, 0.0);
  for (size_t i = 0; i < n; ++i) {
    if (out.neighbours[i] == 0) continue;
    double s = 0;
    for (size_t m = 0; m < 7; ++m) {
      q[i][m] /= static_cast<double>(out.neighbours[i]);
      s += (m == 0 ? 1.0 : 2.0) * std::norm(q[i][m]);
    }
    norm[i] = std::sqrt(s);
    out.q6[i] = std::sqrt(4 * std::numbers::pi / 13 * s);
  }
  for (const auto& [i, j] : bonds) {
    const size_t a = static_cast<size_t>(i), b = static_cast<size_t>(j);
    if (!(norm[a] > 0 && norm[b] > 0)) continue;
    double dot = 0;  // the -m terms are the conjugates of the +m ones
    for (size_t m = 0; m < 7; ++m) dot += (m == 0 ? 1.0 : 2.0) * (q[a][m] * std::conj(q[b][m])).real();
    if (dot / (norm[a] * norm[b]) > o.solid_bond_threshold) {
      ++out.solid_bonds[a];
      ++out.solid_bonds[b];
    }
  }
  return out;
}

std::vector<bool> away_from_walls(const std::vector<double>& x, const std::vector<double>& y,
                                  const std::vector<double>& z, const std::vector<double>& radius, double R,
                                  double T, double wall_exclusion) {
  const size_t n = x.size();
  if (y.size() != n || z.size() != n || radius.size() != n)
    throw std::invalid_argument("away_from_walls: x, y, z and radius differ in length");
  std::vector<bool> away(n, false);
  for (size_t i = 0; i < n; ++i) {
    const double band = wall_exclusion * 2 * radius[i];
    const double rho = std::hypot(x[i], z[i] - R);
    away[i] = R - rho >= band && y[i] >= band && T - y[i] >= band;
  }
  return away;
}

BondOrder bond_order(const LocalBondOrder& local, const std::vector<bool>& counted, const BondOrderOptions& o) {
  const size_t n = local.q6.size();
  if (counted.size() != n || local.neighbours.size() != n || local.solid_bonds.size() != n)
    throw std::invalid_argument("bond_order: the mask and the per-grain values differ in length");
  BondOrder b;
  double sum_q6 = 0;
  long with_neighbours = 0, crystalline = 0;
  for (size_t i = 0; i < n; ++i) {
    if (!counted[i]) continue;
    ++b.grains;
    if (local.neighbours[i] > 0) {
      sum_q6 += local.q6[i];
      ++with_neighbours;
    }
    if (local.solid_bonds[i] >= o.min_solid_bonds) ++crystalline;
  }
  if (with_neighbours > 0) b.mean_q6 = sum_q6 / static_cast<double>(with_neighbours);
  if (b.grains > 0) b.crystalline_fraction = static_cast<double>(crystalline) / static_cast<double>(b.grains);
  return b;
}

BondOrder bond_order(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& z,
                     const std::vector<double>& radius, double R, double T, const BondOrderOptions& o) {
  const LocalBondOrder local = local_bond_order(x, y, z, radius, o);
  return bond_order(local, away_from_walls(x, y, z, radius, R, T, o.wall_exclusion), o);
}

}  // namespace drumseg::analysis
