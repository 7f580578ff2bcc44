// The count search of the fill to a target Phi, on model drums whose Phi(N)
// is known: a bed's filled area grows in proportion to its grains up to the
// drum's capacity (Phi from the inverse of the circular segment's area), and
// a pour beyond the capacity is overfull with the capacity's grains in.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "sim/fill_count_search.h"
#include "theory/geometry.h"

namespace drumseg::sim {
namespace {

// Phi of a flat bed covering `area` of the drum's cross-section.
double Phi_of_area(double area) {
  double lo = 0.0, hi = 1.0;
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (lo + hi);
    (theory::filled_area_fraction(theory::filling_angle(mid)) < area ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

struct ModelDrum {
  int capacity;      // pairs
  int full_band;     // counts just below the capacity whose beds touch the top (Phi = 1)
  // One attempt: pours search.count() pairs and tells the search; the bed's
  // Phi, or nothing when the pour overfilled the drum.
  std::optional<double> pour(FillCountSearch& search) const {
    const int n = search.count();
    if (n > capacity) {
      search.overfull(capacity + capacity);
      return std::nullopt;
    }
    const double phi = n > capacity - full_band ? 1.0 : Phi_of_area(static_cast<double>(n) / capacity);
    search.measured(phi);
    return phi;
  }
  // Attempts until |Phi - target| <= tolerance, or -1 when the search ends without.
  int attempts_to(double target, double tolerance, int first, int max_attempts, double* reached) const {
    FillCountSearch search(target, first);
    for (int attempt = 1; attempt <= max_attempts; ++attempt) {
      if (const auto phi = pour(search); phi && std::abs(*phi - target) <= tolerance) {
        *reached = *phi;
        return attempt;
      }
      if (search.exhausted()) return -1;
    }
    return -1;
  }
};

// Targets met within a few attempts on a drum of 1075 pairs:
// - the calibration's case: Phi = 0.95 (99.92 % of the area: only 1073 and
//   1074 pairs give 0.93-0.97 on this model) from a first guess (1129 pairs)
//   above what the pour can take. Taking one pair off per attempt, the
//   search found no bed in ten; scaled from the grains that went in, it
//   finds one within five;
// - far from the top the area ratio leads: a half-full drum from a guess
//   30 % low in two or three attempts.
TEST(FillCountSearch, TargetsAreMetWithinAFewAttempts) {
  struct Case {
    double target;
    int first, most;
  };
  const ModelDrum drum{1075, 0};
  for (const Case c : {Case{0.95, 1129, 5}, Case{0.48, 350, 3}}) {
    double phi = 0.0;
    const int attempts = drum.attempts_to(c.target, 0.02, c.first, 10, &phi);
    EXPECT_GE(attempts, 1) << c.target;
    EXPECT_LE(attempts, c.most) << c.target;
    EXPECT_NEAR(phi, c.target, 0.02);
  }
}

// With a band of full beds below the capacity (Phi jumps from 0.90 or less
// to 1 at its edge) no count meets 0.95: the search brackets the jump
// within eight attempts, and the closest bed is known for the fill to keep.
TEST(FillCountSearch, ABandOfFullBedsBelowTheCapacityIsBracketed) {
  for (const int band : {8, 20}) {
    const ModelDrum drum{1075, band};
    FillCountSearch search(0.95, 1129);
    int attempts = 0;
    for (; !search.exhausted() && attempts < 8; ++attempts) drum.pour(search);
    EXPECT_TRUE(search.exhausted()) << "band " << band;
    EXPECT_EQ(search.lo(), drum.capacity - band) << "band " << band;
    EXPECT_EQ(search.hi(), drum.capacity - band + 1) << "band " << band;
    // The closest bed is kept although the overfull first pour was nearer
    // (0.05 away, as Phi = 1) than any bed: a pour that overfilled is no bed.
    EXPECT_GE(search.best_count(), drum.capacity - band) << "band " << band;
    EXPECT_LE(search.best_count(), drum.capacity) << "band " << band;
    EXPECT_LT(search.best_error(), 0.1) << "band " << band;
  }
}

// Two adjacent counts that straddle the target end the search: nothing is
// left in between.
TEST(FillCountSearch, AdjacentCountsAcrossTheTargetExhaustTheSearch) {
  FillCountSearch search(0.42, 20);
  search.measured(0.30);
  EXPECT_FALSE(search.exhausted());
  EXPECT_GT(search.count(), 20);
  while (!search.exhausted()) search.measured(search.count() >= 21 ? 0.50 : 0.30);
  EXPECT_EQ(search.lo(), 20);
  EXPECT_EQ(search.hi(), 21);
}

}  // namespace
}  // namespace drumseg::sim
