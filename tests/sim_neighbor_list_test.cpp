// The Verlet list holds exactly the pairs an O(N^2) search finds, keeps the
// springs of surviving pairs across rebuilds, and flags a rebuild when a
// grain has moved more than half the skin.
#include "sim/neighbor_list.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <set>
#include <tuple>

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

// Listed pairs as (min, max), failing on a pair listed twice.
std::set<std::pair<int, int>> listed_unordered(const NeighborList& nl) {
  std::set<std::pair<int, int>> s;
  for (int i = 0; i < nl.rows(); ++i)
    for (int k = nl.row_begin(i); k < nl.row_end(i); ++k) {
      const int j = nl.partner(k);
      EXPECT_TRUE(s.emplace(std::min(i, j), std::max(i, j)).second) << "pair " << i << " " << j << " twice";
    }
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

TEST(NeighborList, SlabsSplitTheRowsSoThatOneColourTouchesDisjointGrains) {
  const Box box{Vec3(-0.05, 0, 0), Vec3(0.05, 0.02, 0.1)};
  const Packing p = random_packing(3000, 5, box);
  for (int slabs : {2, 4, 7, 16}) {
    NeighborList nl(box, 0.005, 0.0004);
    nl.build(p.x, p.r, slabs, 3);
    ASSERT_EQ(nl.slabs(), slabs);
    EXPECT_EQ(listed_unordered(nl), brute_force(p, 0.0004)) << slabs << " slabs";
    std::vector<int> seen(p.x.size(), 0);
    for (int s = 0; s < slabs; ++s) {
      int prev = -1;
      for (int i : nl.slab_grains(s)) {
        ++seen[i];
        EXPECT_EQ(nl.slab_of(i), s);
        EXPECT_GT(i, prev);
        prev = i;
      }
    }
    EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), static_cast<long>(p.x.size())) << "each grain in one slab";
    // A row of slab s reaches slabs s and s + 1 only, so the rows of slabs
    // 0, 2, 4, ... (or 1, 3, ...) write to disjoint sets of grains.
    for (int parity : {0, 1}) {
      std::vector<int> owner(p.x.size(), -1);
      for (int s = parity; s < slabs; s += 2)
        for (int i : nl.slab_grains(s))
          for (int g : [&] {
                 std::vector<int> touched{i};
                 for (int k = nl.row_begin(i); k < nl.row_end(i); ++k) touched.push_back(nl.partner(k));
                 return touched;
               }()) {
            EXPECT_TRUE(owner[g] == -1 || owner[g] == s)
                << "grain " << g << " touched by slabs " << owner[g] << " and " << s;
            owner[g] = s;
          }
    }
    for (int i = 0; i < nl.rows(); ++i)
      for (int k = nl.row_begin(i) + 1; k < nl.row_end(i); ++k) ASSERT_LT(nl.partner(k - 1), nl.partner(k));
    // Equal counts: slabs hold n / slabs grains, up to the cell-width rule.
    if (slabs <= 4) {
      for (int s = 0; s < slabs; ++s)
        EXPECT_NEAR(static_cast<double>(nl.slab_grains(s).size()), 3000.0 / slabs, 2.0) << "slab " << s;
    }
  }
}

TEST(NeighborList, SameListForAnyNumberOfBuildThreads) {
  const Box box{Vec3(-0.05, 0, 0), Vec3(0.05, 0.02, 0.1)};
  const Packing p = random_packing(3000, 6, box);
  NeighborList a(box, 0.005, 0.0004), b(box, 0.005, 0.0004);
  a.build(p.x, p.r, 4, 1);
  b.build(p.x, p.r, 4, 3);
  const auto sa = a.save(), sb = b.save();
  EXPECT_EQ(sa.offset, sb.offset);
  EXPECT_EQ(sa.partner, sb.partner);
}

TEST(NeighborList, SpringFollowsItsPairIntoTheOtherRowWithItsSignFlipped) {
  // Grains 0 and 1 touch; 0 starts in the right slab and 1 in the left, so
  // the pair is in row 1. After 0 moves to the left slab (past 1), the pair
  // belongs to row 0 and the spring, seen from 0, is the negative.
  const Box box{Vec3(-0.05, 0, 0), Vec3(0.05, 0.02, 0.1)};
  std::vector<Vec3> x{Vec3(0.0005, 0.01, 0.05), Vec3(-0.0005, 0.01, 0.05), Vec3(-0.03, 0.01, 0.05),
                      Vec3(0.03, 0.01, 0.05)};
  const std::vector<double> r(4, 0.002);
  NeighborList nl(box, 0.004, 0.0004);
  nl.build(x, r, 2);
  ASSERT_EQ(nl.slab_of(0), 1);
  ASSERT_EQ(nl.slab_of(1), 0);
  ASSERT_EQ(nl.row_end(1) - nl.row_begin(1), 1);
  ASSERT_EQ(nl.partner(nl.row_begin(1)), 0);
  nl.spring(nl.row_begin(1)) = Vec3(1, 2, 3);
  x[0].x() = -0.0015;  // now left of grain 1
  x[1].x() = 0.0001;
  nl.build(x, r, 2);
  ASSERT_EQ(nl.slab_of(0), 0);
  ASSERT_EQ(nl.slab_of(1), 1);
  ASSERT_EQ(nl.row_end(0) - nl.row_begin(0), 1);
  EXPECT_EQ(nl.spring(nl.row_begin(0)), Vec3(-1, -2, -3));
  EXPECT_EQ(nl.row_end(1), nl.row_begin(1));
}

// Renumbering the grains keeps every pair with its spring (seen from the
// same grain), in the row of the same grain, rows sorted by partner.
TEST(NeighborList, RenumberedListHoldsTheSamePairsAndSprings) {
  const Box box{Vec3(-0.05, 0, 0), Vec3(0.05, 0.02, 0.1)};
  const Packing p = random_packing(1500, 12, box);
  NeighborList nl(box, 0.005, 0.0004);
  nl.build(p.x, p.r, 4);
  for (int k = 0; k < nl.size(); ++k) nl.spring(k) = Vec3(k, 2.0 * k, -1.0 * k);
  const int n = static_cast<int>(p.x.size());
  std::vector<int> to(n);
  for (int i = 0; i < n; ++i) to[i] = i;
  std::shuffle(to.begin(), to.end(), std::mt19937(3));
  const NeighborList::State a = nl.save(), b = NeighborList::renumbered(a, to);
  ASSERT_EQ(b.partner.size(), a.partner.size());
  std::map<std::pair<int, int>, Vec3> expected, got;
  for (int i = 0; i < n; ++i)
    for (int k = a.offset[i]; k < a.offset[i + 1]; ++k) expected[{to[i], to[a.partner[k]]}] = a.spring[k];
  for (int i = 0; i < n; ++i) {
    for (int k = b.offset[i]; k < b.offset[i + 1]; ++k) {
      got[{i, b.partner[k]}] = b.spring[k];
      if (k > b.offset[i]) {
        EXPECT_LT(b.partner[k - 1], b.partner[k]) << "row " << i << " not sorted";
      }
    }
    EXPECT_EQ(b.x_ref[to[i]], a.x_ref[i]);
  }
  EXPECT_EQ(got, expected);
  // Back to the first numbering: the very same list.
  std::vector<int> back(n);
  for (int i = 0; i < n; ++i) back[to[i]] = i;
  const NeighborList::State c = NeighborList::renumbered(b, back);
  EXPECT_EQ(c.offset, a.offset);
  EXPECT_EQ(c.partner, a.partner);
  EXPECT_EQ(c.spring, a.spring);
  NeighborList::State broken = a;
  broken.partner[0] = -1;
  EXPECT_THROW(NeighborList::renumbered(broken, to), std::invalid_argument);
}

// The spatial order is a permutation in which the cell's x index never
// decreases and grains of one cell are consecutive.
TEST(NeighborList, SpatialOrderGoesAlongXCellByCell) {
  const Box box{Vec3(-0.05, 0, 0), Vec3(0.05, 0.02, 0.1)};
  const Packing p = random_packing(3000, 13, box);
  const NeighborList nl(box, 0.005, 0.0004);
  const std::vector<int> order = nl.spatial_order(p.x);
  ASSERT_EQ(order.size(), p.x.size());
  std::vector<int> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (int i = 0; i < static_cast<int>(sorted.size()); ++i) ASSERT_EQ(sorted[i], i);
  const double cell = 0.0054;  // diameter + skin: the grid's cells are at least this wide
  std::set<std::tuple<int, int, int>> done;
  std::tuple<int, int, int> current{-1, -1, -1};
  double last_x = -1;
  for (const int i : order) {
    const Vec3 q = p.x[i].cwiseMax(box.lo).cwiseMin(box.hi - Vec3(1e-12, 1e-12, 1e-12));
    const std::tuple<int, int, int> c{int((q.x() - box.lo.x()) / 0.1 * int(0.1 / cell)),
                                      int((q.y() - box.lo.y()) / 0.02 * int(0.02 / cell)),
                                      int((q.z() - box.lo.z()) / 0.1 * int(0.1 / cell))};
    if (c != current) {
      EXPECT_FALSE(done.count(c)) << "cell visited twice";
      done.insert(current);
      current = c;
    }
    EXPECT_GE(std::get<0>(c), last_x);
    last_x = std::get<0>(c);
  }
}

TEST(NeighborList, RestoreForAnotherSlabCountIsStaleUntilRebuilt) {
  const Box box{Vec3(-0.05, 0, 0), Vec3(0.05, 0.02, 0.1)};
  const Packing p = random_packing(2000, 8, box);
  NeighborList nl(box, 0.005, 0.0004);
  nl.build(p.x, p.r, 4);
  for (int k = 0; k < nl.size(); ++k) nl.spring(k) = Vec3(k, 1, 0);
  NeighborList same(box, 0.005, 0.0004), other(box, 0.005, 0.0004);
  same.restore(nl.save(), 4);
  other.restore(nl.save(), 1);
  EXPECT_FALSE(same.needs_rebuild(p.x));
  EXPECT_TRUE(other.needs_rebuild(p.x));
  std::map<std::pair<int, int>, Vec3> before;  // springs seen from the lower index
  for (int i = 0; i < nl.rows(); ++i)
    for (int k = nl.row_begin(i); k < nl.row_end(i); ++k) {
      const int j = nl.partner(k);
      before[{std::min(i, j), std::max(i, j)}] = i < j ? nl.spring(k) : Vec3(-nl.spring(k));
    }
  other.build(p.x, p.r, 1);
  EXPECT_EQ(listed(other), brute_force(p, 0.0004));
  for (int i = 0; i < other.rows(); ++i)
    for (int k = other.row_begin(i); k < other.row_end(i); ++k)
      ASSERT_EQ(other.spring(k), before.at({i, other.partner(k)}));
}

// The force loop takes the entries as flat stretches and finds each one's
// row in rows_of(): after a build on any number of threads, and after a
// restore of a saved or renumbered list.
TEST(NeighborList, EachEntryKnowsItsRow) {
  const Box box{Vec3(-0.05, 0, 0), Vec3(0.05, 0.02, 0.1)};
  const Packing p = random_packing(3000, 9, box);
  auto expect_rows = [](const NeighborList& nl, const char* what) {
    ASSERT_GT(nl.size(), 1000) << what;
    for (int i = 0; i < nl.rows(); ++i)
      for (int k = nl.row_begin(i); k < nl.row_end(i); ++k) ASSERT_EQ(nl.rows_of()[k], i) << what << ", entry " << k;
  };
  NeighborList nl(box, 0.005, 0.001);
  nl.build(p.x, p.r, 1, 1);
  expect_rows(nl, "serial build");
  nl.build(p.x, p.r, 6, 3);
  expect_rows(nl, "build on 3 threads");
  std::vector<int> reversed(p.x.size());
  for (size_t o = 0; o < reversed.size(); ++o) reversed[o] = static_cast<int>(reversed.size() - 1 - o);
  NeighborList restored(box, 0.005, 0.001);
  restored.restore(NeighborList::renumbered(nl.save(), reversed), 6);
  expect_rows(restored, "renumbered and restored");
}

TEST(NeighborList, RestoreRefusesOffsetsThatDoNotSplitTheEntries) {
  const Box box{Vec3(-0.05, 0, 0), Vec3(0.05, 0.02, 0.1)};
  const Packing p = random_packing(500, 10, box);
  NeighborList nl(box, 0.005, 0.001);
  nl.build(p.x, p.r);
  auto refused = [&](auto spoil) {
    NeighborList::State s = nl.save();
    spoil(s);
    NeighborList other(box, 0.005, 0.001);
    EXPECT_THROW(other.restore(s), std::invalid_argument);
  };
  refused([](NeighborList::State& s) { s.offset.back() += 1; });
  refused([](NeighborList::State& s) { std::swap(s.offset[10], s.offset[200]); });
  refused([](NeighborList::State& s) { s.partner[3] = 500; });
  refused([](NeighborList::State& s) { s.spring.pop_back(); });
  NeighborList ok(box, 0.005, 0.001);
  EXPECT_NO_THROW(ok.restore(nl.save()));
}

}  // namespace
}  // namespace drumseg::sim
