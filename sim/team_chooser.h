// How many of a simulation's threads run the next chunk of steps. The work
// is split for the full team whatever runs it (the slabs and list ranges of
// Simulation), so one thread running all of it gives the same bits: the
// choice changes the speed only. On a machine where another process takes
// one of the cores, two threads wait at every barrier for the one that lost
// its core (bench/README.md: 0.16x one thread beside a busy nice-0 loop);
// running alone then keeps one core's speed.
//
// The policy: each chunk's wall seconds per step are recorded for the team
// that ran it; the faster of the full team and the single thread (by a
// margin: kSingleMargin) runs the next chunk, its estimate a moving average (weight `smoothing` on the
// newest). The other is tried for one chunk after `probe_every` chunks,
// and that chunk's time replaces its estimate; each probe that leaves the
// choice as it was doubles the wait to the next (up to kMaxProbeFactor
// times), a change of choice resets it. A neighbour's start is seen within
// a few chunks, its end within one probe. Until both are known (each from its second chunk: the first
// starts the threads): the full team first, the single thread second.
#pragma once

#include <algorithm>
#include <cmath>

namespace drumseg::sim {

class TeamChooser {
 public:
  explicit TeamChooser(int team, int probe_every = 128, double smoothing = 0.25)
      : team_(team), probe_every_(probe_every), interval_(probe_every), smoothing_(smoothing) {}

  // The threads for the next chunk: team() or 1.
  int next() {
    measuring_ = true;
    if (team_ <= 1) return 1;
    if (!(full_ > 0)) return team_;
    if (!(single_ > 0)) return 1;
    measuring_ = false;
    const int best = single_ < kSingleMargin * full_ ? 1 : team_;
    if (best != last_best_) interval_ = probe_every_;  // a change: look again soon
    last_best_ = best;
    probing_ = ++since_probe_ >= interval_;
    if (probing_) {
      since_probe_ = 0;
      interval_ = std::min(2 * interval_, kMaxProbeFactor * probe_every_);  // unchanged so far: less often
    }
    measuring_ = probing_;
    return probing_ ? (best == 1 ? team_ : 1) : best;
  }
  // The chunk next() chose is there to be measured (a team not yet timed,
  // or a probe): it can be short, since a team that lost a core may take
  // 15 times as long per step (bench/README.md).
  bool measuring() const { return measuring_; }
  // The wall seconds per step of the chunk next() was last asked for, run
  // on `threads` threads.
  void record(int threads, double seconds_per_step) {
    if (!(seconds_per_step > 0) || !std::isfinite(seconds_per_step)) return;
    bool& warm = threads == 1 ? single_warm_ : full_warm_;
    if (!warm) {  // a team's first chunk starts its threads and warms their caches
      warm = true;
      probing_ = false;
      return;
    }
    double& e = threads == 1 ? single_ : full_;
    e = e > 0 && !probing_ ? e + smoothing_ * (seconds_per_step - e) : seconds_per_step;
    probing_ = false;
  }
  int team() const { return team_; }
  double full_seconds_per_step() const { return full_; }
  double single_seconds_per_step() const { return single_; }

 private:
  // One thread must be this much faster to be chosen: a chunk's time varies
  // by tens of % with its list rebuilds, while a team that lost a core is
  // several times slower (bench/README.md).
  static constexpr double kSingleMargin = 0.8;
  // A probe that leaves the choice as it was doubles the interval to the
  // next, up to this many times probe_every.
  static constexpr int kMaxProbeFactor = 8;
  int team_, probe_every_, interval_ = 0, last_best_ = 0;
  double smoothing_;
  double full_ = 0.0, single_ = 0.0;  // 0: not measured yet
  int since_probe_ = 0;
  bool probing_ = false, measuring_ = false;
  bool full_warm_ = false, single_warm_ = false;
};

}  // namespace drumseg::sim
