// The vectorised batch evaluates every pair as the contact law does one at a
// time (contact.h's hertz_contact on Vec3), whatever mix of species pairs,
// sticking and sliding springs and batch sizes it holds, to the last bit.
#include "sim/contact_batch.h"

#include <gtest/gtest.h>

#include <random>

namespace drumseg::sim {
namespace {

struct Pair {
  Vec3 d, dv, wi, wj, spring;
  double ri, rj, mi, mj;
  int type;
};

TEST(ContactBatch, EvaluatesEachPairAsTheScalarLaw) {
  const Material glass{1e7, 0.22}, steel{2e7, 0.3};
  const double r[2] = {0.002, 0.0025}, m[2] = {8e-5, 5e-4};
  const Material mat[2] = {glass, steel};
  ContactMaterial km[4];
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b)
      km[a * 2 + b] = contact_material(mat[a], mat[b], 0.9, 0.28, TangentialStiffness::mindlin);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0), unit(0.0, 1.0);
  auto vec = [&](double s) { return Vec3(s * u(rng), s * u(rng), s * u(rng)); };
  int sliding = 0, zero_springs = 0;
  for (int count : {1, 7, 8, 9, 100, ContactBatch::kSize}) {
    ContactBatch batch;
    std::vector<Pair> pairs;
    for (int q = 0; q < count; ++q) {
      Pair p;
      const int a = rng() % 2, b = rng() % 2;
      // Grains of their own size: radii within +-10 % of the species', masses as r^3.
      const double si = 1.0 + 0.1 * u(rng), sj = 1.0 + 0.1 * u(rng);
      p.type = a * 2 + b, p.ri = r[a] * si, p.rj = r[b] * sj, p.mi = m[a] * si * si * si, p.mj = m[b] * sj * sj * sj;
      p.d = vec(1.0).normalized() * (p.ri + p.rj) * (1.0 - 0.02 * unit(rng));
      p.dv = vec(0.5), p.wi = vec(100.0), p.wj = vec(100.0);
      // zero, small (sticking) and large (sliding) springs
      const int kind = q % 3;
      p.spring = kind == 0 ? Vec3::Zero() : vec(kind == 1 ? 1e-7 : 1e-3);
      zero_springs += kind == 0;
      pairs.push_back(p);
      batch.i[q] = q, batch.j[q] = q + 1, batch.entry[q] = q, batch.pair[q] = p.type;
      batch.dx[q] = p.d.x(), batch.dy[q] = p.d.y(), batch.dz[q] = p.d.z(), batch.ri[q] = p.ri, batch.rj[q] = p.rj;
      batch.mi[q] = p.mi, batch.mj[q] = p.mj;
      batch.dvx[q] = p.dv.x(), batch.dvy[q] = p.dv.y(), batch.dvz[q] = p.dv.z();
      batch.wix[q] = p.wi.x(), batch.wiy[q] = p.wi.y(), batch.wiz[q] = p.wi.z();
      batch.wjx[q] = p.wj.x(), batch.wjy[q] = p.wj.y(), batch.wjz[q] = p.wj.z();
      batch.sx[q] = p.spring.x(), batch.sy[q] = p.spring.y(), batch.sz[q] = p.spring.z();
    }
    batch.count = count;
    batch.evaluate(km, 1e-5);
    for (int q = 0; q < count; ++q) {
      const Pair& p = pairs[q];
      const double dist = p.d.norm();
      const Vec3 n = (1.0 / dist) * p.d;
      const double overlap = p.ri + p.rj - dist;
      const double li = p.ri - 0.5 * overlap, lj = p.rj - 0.5 * overlap;
      const Vec3 v_rel = p.dv - (li * p.wi + lj * p.wj).cross(n);
      Vec3 spring = p.spring;
      const int a = p.type / 2, b = p.type % 2;
      const PairConstants pc = pair_constants(mat[a], p.ri, p.mi, mat[b], p.rj, p.mj, 0.9, 0.28, TangentialStiffness::mindlin);
      const ContactForce c = hertz_contact(n, overlap, v_rel, pc, 1e-5, spring);
      sliding += c.tangential.norm() > 0.999 * 0.28 * c.normal;
      const Vec3 t = n.cross(c.tangential);
      // Bitwise: the same operations in the same order, whichever vector
      // width the CPU picked (no fused multiply-adds here or in sim/).
      EXPECT_EQ(Vec3(batch.fx[q], batch.fy[q], batch.fz[q]), c.force) << q;
      EXPECT_EQ(Vec3(batch.tx[q], batch.ty[q], batch.tz[q]), t) << q;
      EXPECT_EQ(Vec3(batch.sx[q], batch.sy[q], batch.sz[q]), spring) << q;
      EXPECT_EQ(batch.li[q], li);
      EXPECT_EQ(batch.lj[q], lj);
      EXPECT_EQ(batch.fn[q], c.normal);
      EXPECT_NEAR(batch.li[q] + batch.lj[q], dist, 1e-15) << "levers meet at the contact point";
    }
  }
  EXPECT_GT(sliding, 20) << "the large springs should slide";
  EXPECT_GT(zero_springs, 20);
}

}  // namespace
}  // namespace drumseg::sim
