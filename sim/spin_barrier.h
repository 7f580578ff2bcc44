// A barrier for the threads of an OpenMP team that waits by spinning on one
// cache line. libgomp's barrier wakes its waiters with a futex system call
// every time, and in the VM this code is measured on that costs about 1 us
// where handing a cache line to the other core costs 0.05-0.3 us
// (bench/core_link.cpp). A drum step has three barriers.
//
// After a long spin (a busy machine), or a short one when there are more
// threads than cores, a waiter sleeps until the last thread wakes it, as
// libgomp's do, so that it does not keep a core from the thread it waits for.
#pragma once

#include <algorithm>
#include <atomic>
#include <thread>

namespace drumseg::sim {

// Tells the core that this thread is spinning on a flag.
inline void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#elif defined(__aarch64__)
  asm volatile("yield");
#endif
}

class SpinBarrier {
 public:
  // Returns once all `team` threads have called wait() for this round; what
  // each thread wrote before its call is visible to all after it.
  void wait(int team) {
    if (team <= 1) return;
    // Read before arriving: the round cannot end before this thread arrives.
    const unsigned round = round_.load(std::memory_order_relaxed);
    if (arrived_.fetch_add(1, std::memory_order_acq_rel) == team - 1) {
      arrived_.store(0, std::memory_order_relaxed);
      // Sequentially consistent, so that the store cannot pass notify_all's
      // check for sleepers: a waiter either sees the new round or is woken.
      round_.store(round + 1, std::memory_order_seq_cst);
      round_.notify_all();  // a system call only if a waiter sleeps
      return;
    }
    const long limit = team <= cores() ? kSpins : kSpinsOversubscribed;
    for (long spins = 0; round_.load(std::memory_order_acquire) == round; ++spins) {
      if (spins < limit) {
        cpu_relax();
      } else {
        round_.wait(round, std::memory_order_acquire);  // sleeps until notified
        break;
      }
    }
  }

 private:
  // About 0.6 ms here: a step's imbalance on drum-20k is tens of us, and a
  // sleeper's wake-up costs more than that. With more threads than cores
  // (as libgomp does) the spin is short: the awaited thread may need the core.
  static constexpr long kSpins = 1L << 15, kSpinsOversubscribed = 64;
  static int cores() {  // asked once: it reads /sys
    static const int n = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    return n;
  }
  alignas(64) std::atomic<int> arrived_{0};
  alignas(64) std::atomic<unsigned> round_{0};
};

}  // namespace drumseg::sim
