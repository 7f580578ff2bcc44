#include "contact_batch.h"

namespace drumseg::sim {

// The default build targets baseline x86-64 (SSE2, two doubles a vector);
// on x86-64 an AVX-512 copy (eight doubles) or an AVX2 copy (four) of each
// loop is chosen at load time when the CPU has it (AVX-512: 1.12x the whole
// step of drum-2400 over AVX2 on an AMD EPYC, bench/README.md). None uses
// FMA (sim builds with -ffp-contract=off), so every copy gives bitwise the
// same results as the scalar law.
// GCC only: clang 14 names a target_clones member function apart from its
// declaration, so that other translation units (the tests) cannot link it.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__AVX2__)
#define SIMD_CLONES [[gnu::target_clones("avx512f", "avx2", "default")]]
#else
#define SIMD_CLONES
#endif
// The loops over a batch write each element once: no dependence between pairs.
#if defined(__GNUC__) && !defined(__clang__)
#define IVDEP _Pragma("GCC ivdep")
#else
#define IVDEP
#endif

namespace {
// The constants of each contact laid out by field, so that the law's loop
// reads them as vectors (GCC does not vectorise a loop that gathers
// structs): the materials gathered by pair type, then scaled by each
// contact's R* and m* (constants_at) in a loop that vectorises.
template <int N>
struct ConstantsByContact {
  alignas(64) double hertz[N], st[N], gn[N], gt[N], mu[N], floor[N];
  ConstantsByContact(const ContactMaterial* table, const int* pair, const double* r_star, const double* m_star, int m) {
    for (int q = 0; q < m; ++q) {
      const ContactMaterial& k = table[pair[q]];
      hertz[q] = k.hertz_unit, st[q] = k.st_unit, gn[q] = k.gn_unit, gt[q] = k.gt_unit, mu[q] = k.mu;
      floor[q] = k.normal_floor;
    }
    for (int q = 0; q < m; ++q) {
      const double sr = std::sqrt(r_star[q]), sm = std::sqrt(m_star[q] * sr);
      hertz[q] *= sr, st[q] *= sr, gn[q] *= sm, gt[q] *= sm;
    }
  }
  PairConstants operator[](int q) const {
    PairConstants c{};
    c.hertz = hertz[q], c.st_coeff = st[q], c.gn_coeff = gn[q], c.gt_coeff = gt[q], c.mu = mu[q], c.normal_floor = floor[q];
    return c;
  }
};
}  // namespace

SIMD_CLONES void ContactBatch::evaluate(const ContactMaterial* materials, double dt, double mu_r, double rolling_dt) {
  const int m = count;
  alignas(64) double r_star[kSize], m_star[kSize];
  for (int q = 0; q < m; ++q) r_star[q] = ri[q] * rj[q] / (ri[q] + rj[q]), m_star[q] = mi[q] * mj[q] / (mi[q] + mj[q]);
  const ConstantsByContact<kSize> c(materials, pair, r_star, m_star, m);
  IVDEP
  for (int q = 0; q < m; ++q) {
    const Triple d{dx[q], dy[q], dz[q]};
    const double dist = std::sqrt(dot(d, d));
    const Triple n = (1.0 / dist) * d;
    const double overlap = ri[q] + rj[q] - dist;
    const double lever_i = ri[q] - 0.5 * overlap, lever_j = rj[q] - 0.5 * overlap;
    const Triple w = lever_i * Triple{wix[q], wiy[q], wiz[q]} + lever_j * Triple{wjx[q], wjy[q], wjz[q]};
    const Triple v_rel = Triple{dvx[q], dvy[q], dvz[q]} - cross(w, n);
    const ContactLawResult r = contact_law(n, overlap, v_rel, c[q], dt, {sx[q], sy[q], sz[q]});
    sx[q] = r.spring.x, sy[q] = r.spring.y, sz[q] = r.spring.z;
    fx[q] = r.force.x, fy[q] = r.force.y, fz[q] = r.force.z;
    const Triple t = cross(n, r.tangential);
    tx[q] = t.x, ty[q] = t.y, tz[q] = t.z;
    li[q] = lever_i, lj[q] = lever_j;
    fn[q] = r.normal;
  }
  if (!(mu_r > 0.0)) return;
  // A loop of its own, so that the common one stays as small without rolling friction.
  IVDEP
  for (int q = 0; q < m; ++q) {
    const Triple d{dx[q], dy[q], dz[q]};
    const double dist = std::sqrt(dot(d, d));
    const Triple n{d.x / dist, d.y / dist, d.z / dist};
    const Triple w_rel{wix[q] - wjx[q], wiy[q] - wjy[q], wiz[q] - wjz[q]};
    const Triple t = rolling_torque(n, w_rel, fn[q], r_star[q], mu_r, inv_ii[q] + inv_ij[q], rolling_dt);
    rx[q] = t.x, ry[q] = t.y, rz[q] = t.z;
  }
}

SIMD_CLONES void WallContactBatch::evaluate(const ContactMaterial* walls, double dt, double mu_r, double rolling_dt) {
  const int m = count;
  const ConstantsByContact<kSize> c(walls, pair, radius, mass, m);
  IVDEP
  for (int q = 0; q < m; ++q) {
    const ContactLawResult r = contact_law({nx[q], ny[q], nz[q]}, overlap[q], {vx[q], vy[q], vz[q]},
                                           c[q], dt, {sx[q], sy[q], sz[q]});
    sx[q] = r.spring.x, sy[q] = r.spring.y, sz[q] = r.spring.z;
    fx[q] = r.force.x, fy[q] = r.force.y, fz[q] = r.force.z;
    tx[q] = r.tangential.x, ty[q] = r.tangential.y, tz[q] = r.tangential.z;
    fn[q] = r.normal;
  }
  if (!(mu_r > 0.0)) return;
  IVDEP
  for (int q = 0; q < m; ++q) {
    const Triple t = rolling_torque({nx[q], ny[q], nz[q]}, {wx[q], wy[q], wz[q]}, fn[q], radius[q], mu_r, inv_i[q],
                                    rolling_dt);
    rx[q] = t.x, ry[q] = t.y, rz[q] = t.z;
  }
}

}  // namespace drumseg::sim
