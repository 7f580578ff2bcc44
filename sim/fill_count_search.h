// The search of fill_to_target (initial_fill.h) over the number of grain
// pairs, without the pours: told what each pour gave, it proposes the next
// count. Phi(N) of a poured bed is steep and noisy near the top of the drum
// (a few grains more lift the highest wall grain by a layer), so the search
// keeps a bracket [lo, hi] of counts below and above the target and
// interpolates inside it once it has both ends; before that it scales N by
// the ratio of the filled area fractions A(target) / A(measured).
//
// A pour that cannot take N pairs (the drum is full) is an upper end, and
// the grains it did fit are the drum's capacity, at Phi = 1: the next count
// is scaled from that capacity, not from N. Until both ends are known each
// step is at least 1 % of N: near the top of the drum the area ratio
// changes little (A(0.95) = 0.9992), and such steps took one pair off per
// attempt from a first guess above the capacity and found no bed near
// Phi = 0.95 in ten attempts.
#pragma once

#include <limits>

namespace drumseg::sim {

class FillCountSearch {
 public:
  FillCountSearch(double target, int first_count);
  int count() const { return n_; }  // the count of pairs to pour next
  // The settled bed of count() pairs has Phi = phi; true when it is the
  // closest to the target so far (an overfull pour is no bed, never closest).
  bool measured(double phi);
  // The pour of count() pairs fitted only grains_in grains.
  void overfull(int grains_in);
  // No count is left strictly between the bracket's ends.
  bool exhausted() const { return hi_ - lo_ <= 1; }
  int lo() const { return lo_; }
  int hi() const { return hi_; }
  double phi_lo() const { return phi_lo_; }
  double phi_hi() const { return phi_hi_; }
  // The closest bed measured: its count (0: none yet) and |Phi - target|.
  int best_count() const { return best_count_; }
  double best_error() const { return best_error_; }

 private:
  // Sets the next count from `guess`, inside the bracket.
  void next(double guess);

  double target_, area_target_;
  int n_;
  int lo_ = 0, hi_ = std::numeric_limits<int>::max();
  double phi_lo_ = 0.0, phi_hi_ = 1.0;
  int best_count_ = 0;
  double best_error_ = std::numeric_limits<double>::infinity();
};

}  // namespace drumseg::sim
