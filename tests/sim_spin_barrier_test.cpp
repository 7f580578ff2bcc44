#include "sim/spin_barrier.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <atomic>
#include <vector>

namespace drumseg::sim {
namespace {

// Each round every thread writes its slot, waits, reads all slots and waits
// again: with a working barrier every read sees the round just written.
// (Relaxed atomics, so that a broken barrier gives wrong reads, not undefined
// behaviour.) Returns the reads that saw another round.
long stale_reads(int team, long rounds) {
  SpinBarrier barrier;
  std::vector<std::atomic<long>> slot(team);
  for (auto& s : slot) s.store(-1);
  std::atomic<long> stale{0};
  int got = 0;
#pragma omp parallel num_threads(team)
  {
    const int t = omp_get_thread_num();
#pragma omp masked
    got = omp_get_num_threads();
    long mine = 0;
    for (long r = 0; r < rounds; ++r) {
      slot[t].store(r, std::memory_order_relaxed);
      barrier.wait(omp_get_num_threads());
      for (auto& s : slot) mine += s.load(std::memory_order_relaxed) != r;
      barrier.wait(omp_get_num_threads());
    }
    stale += mine;
  }
  if (got != team) return -1;  // OpenMP gave fewer threads: the test did not run as asked
  return stale.load();
}

TEST(SpinBarrier, EveryThreadSeesWhatAllWroteBeforeTheBarrier) {
  omp_set_dynamic(0);
  EXPECT_EQ(stale_reads(2, 20000), 0);
  EXPECT_EQ(stale_reads(3, 5000), 0);
}

// More threads than this machine's two cores: waiters must go to sleep so
// that the thread they wait for gets a core, and be woken.
TEST(SpinBarrier, FinishesWithMoreThreadsThanCores) {
  omp_set_dynamic(0);
  EXPECT_EQ(stale_reads(8, 300), 0);
}

}  // namespace
}  // namespace drumseg::sim
