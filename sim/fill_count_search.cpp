#include "fill_count_search.h"

#include <algorithm>
#include <cmath>

#include "theory/geometry.h"

namespace drumseg::sim {

namespace {

constexpr double kLeastStep = 0.01;  // of the count, until the target is bracketed

double area_of(double Phi) { return theory::filled_area_fraction(theory::filling_angle(std::clamp(Phi, 1e-3, 1.0))); }

}  // namespace

FillCountSearch::FillCountSearch(double target, int first_count)
    : target_(target), area_target_(area_of(target)), n_(std::max(1, first_count)) {}

bool FillCountSearch::measured(double phi) {
  const bool closest = std::abs(phi - target_) < best_error_;
  if (closest) {
    best_error_ = std::abs(phi - target_);
    best_count_ = n_;
  }
  if (phi < target_) {
    lo_ = n_;
    phi_lo_ = phi;
  } else {
    hi_ = n_;
    phi_hi_ = phi;
  }
  next(n_ * area_target_ / area_of(phi));
  return closest;
}

void FillCountSearch::overfull(int grains_in) {
  const int capacity = std::max(1, grains_in / 2);  // pairs at Phi = 1
  // Above a bed that fitted, the count just past the capacity is taken as
  // full without a pour; the poured count when the capacity is below it.
  hi_ = capacity + 1 > lo_ ? std::min(n_, capacity + 1) : n_;
  phi_hi_ = 1.0;
  next(std::min(capacity * area_target_, capacity * (1.0 - kLeastStep)));
}

void FillCountSearch::next(double guess) {
  const bool bracketed = lo_ > 0 && hi_ < std::numeric_limits<int>::max();
  if (bracketed) {
    guess = lo_ + (hi_ - lo_) * (target_ - phi_lo_) / std::max(1e-9, phi_hi_ - phi_lo_);
  } else {
    const double least = std::max(1.0, kLeastStep * n_);
    guess = lo_ == 0 ? std::min(guess, n_ - least) : std::max(guess, n_ + least);
  }
  if (exhausted()) return;
  n_ = static_cast<int>(std::lround(std::clamp(guess, lo_ + 1.0, std::min(hi_ - 1.0, 1e9))));
}

}  // namespace drumseg::sim
