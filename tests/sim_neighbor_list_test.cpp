// The Verlet list holds exactly the pairs an O(N^2) search finds, keeps the
// springs of surviving pairs across rebuilds, and flags a rebuild when a
// grain has moved more than half the skin.
#include "sim/neighbor_list.h"

#include <gtest/gtest.h>

#include <map>

#include <random>
#include <set>

namespace drumseg::sim {
namespace {

struct Packing {
  std::vector<Vec3> x;
  std::vector<double> r;
};

Packing random_packing(int n, unsigned seed, const Box& box) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(box.lo.x(), box.hi.x()), uy(box.lo.y(), box.hi.y()),
      uz(box.lo.z(), box.hi.z()), ur(0.0015, 0.0025);
  Packing p;
  for (int i = 0; i < n; ++i) {
    p.x.emplace_back(ux(rng), uy(rng), uz(rng));
    p.r.push_back(ur(rng));
  }
  // Some grains on and just outside the box faces, as at the walls.
  p.x[0] = box.lo;
  p.x[1] = box.hi;
  p.x[2] = box.hi + Vec3(1e-4, 1e-4, 1e-4);
  return p;
}

std::set<std::pair<int, int>> brute_force(const Packing& p, double skin) {
  std::set<std::pair<int, int>> s;
  for (size_t i = 0; i < p.x.size(); ++i)
    for (size_t j = i + 1; j < p.x.size(); ++j) {
      const double cut = p.r[i] + p.r[j] + skin;
      if ((p.x[i] - p.x[j]).squaredNorm() < cut * cut) s.emplace(i, j);
    }
  return s;
}

std::set<std::pair<int, int>> listed(const NeighborList& nl) {
  std::set<std::pair<int, int>> s;
  for (int i = 0; i < nl.rows(); ++i)
    for (int k = nl.row_begin(i); k < nl.row_end(i); ++k) s.emplace(i, nl.partner(k));
  return s;
}

TEST(NeighborList, EqualsBruteForceOnRandomPackings) {
  const Box box{Vec3(-0.05, 0, 0), Vec3(0.05, 0.02, 0.1)};
  for (unsigned seed : {1u, 2u, 3u}) {
    for (int n : {10, 500, 3000}) {
      const Packing p = random_packing(n, seed, box);
      NeighborList nl(box, 0.005, 0.0004);
      nl.build(p.x, p.r);
      EXPECT_EQ(listed(nl), brute_force(p, 0.0004)) << "n = " << n << " seed " << seed;
      for (int i = 0; i < nl.rows(); ++i)
        for (int k = nl.row_begin(i) + 1; k < nl.row_end(i); ++k) ASSERT_LT(nl.partner(k - 1), nl.partner(k));
    }
  }
}

TEST(NeighborList, RebuildKeepsSpringsOfSurvivingPairs) {
  const Box box{Vec3(-0.05, 0, 0), Vec3(0.05, 0.02, 0.1)};
  Packing p = random_packing(800, 9, box);
  NeighborList nl(box, 0.005, 0.0004);
  nl.build(p.x, p.r);
  for (int k = 0; k < nl.size(); ++k) nl.spring(k) = Vec3(k, 0, 0);
  std::map<std::pair<int, int>, double> before;
  for (int i = 0; i < nl.rows(); ++i)
    for (int k = nl.row_begin(i); k < nl.row_end(i); ++k) before[{i, nl.partner(k)}] = nl.spring(k).x();
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> du(-2e-4, 2e-4);
  for (auto& x : p.x) x += Vec3(du(rng), du(rng), du(rng));
  EXPECT_TRUE(nl.needs_rebuild(p.x));
  nl.build(p.x, p.r);
  int kept = 0;
  for (int i = 0; i < nl.rows(); ++i)
    for (int k = nl.row_begin(i); k < nl.row_end(i); ++k) {
      const auto it = before.find({i, nl.partner(k)});
      if (it != before.end()) {
        EXPECT_EQ(nl.spring(k).x(), it->second);
        ++kept;
      } else {
        EXPECT_EQ(nl.spring(k), Vec3::Zero());
      }
    }
  EXPECT_GT(kept, 100);
  EXPECT_FALSE(nl.needs_rebuild(p.x));
  p.x[5].x() += 0.00021;
  EXPECT_TRUE(nl.needs_rebuild(p.x));
}

}  // namespace
}  // namespace drumseg::sim
