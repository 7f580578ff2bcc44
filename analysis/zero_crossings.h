// The measured zero crossing of Q̄(Phi) against the theory's Phi*.
//
// Eq. 4 changes sign from + to − (ccw to cw drive) at Phi*
// (theory::zero_crossing_fractions); as Q̄ that is a change from Q̄ < 0 below
// Phi* to Q̄ > 0 above it. Among the runs of one mu, ordered by Phi (the
// measured one, the nominal one where none was measured), a measured sign
// change is a pair of neighbours among the runs with significant convection
// and a measured Phi whose Q̄ have opposite signs; it is placed by linear
// interpolation of Q̄ between them.
//
// Outcome, with the theory's Phi* (compare_zero_crossings):
//   too_few_runs     fewer than 2 runs;
//   sign_change      at least one measured sign change (each is compared
//                    with every Phi*: inside the bracket or not, offset);
//   differ           none, though a Phi* lies within the runs' Phi range;
//   not_spanned      none, and the runs do not span any Phi*.
#pragma once

#include <cstddef>
#include <vector>

namespace drumseg::analysis {

struct QbarPoint {
  double Phi_measured;  // NaN: not measured
  double Phi_nominal;
  double qbar;          // [1/s]
  bool convection;      // the classifier's significant convection
  double Phi() const;   // measured when finite, else nominal
};

struct SignChange {
  size_t from, to;  // indices into the points given
  double from_Phi, to_Phi, interpolated_Phi;
  bool ccw_to_cw;   // Q̄ < 0 -> Q̄ > 0 with increasing Phi: the sense Eq. 4 has
};

struct CrossingOffset {
  double theory_Phi;
  bool inside;      // theory_Phi within [from_Phi, to_Phi]
  double offset;    // interpolated_Phi - theory_Phi
};

enum class CrossingOutcome { too_few_runs, sign_change, differ, not_spanned };

struct ZeroCrossingComparison {
  CrossingOutcome outcome = CrossingOutcome::too_few_runs;
  std::vector<size_t> order;          // the points' indices by Phi() (stable)
  size_t significant = 0;             // points with convection and a measured Phi
  std::vector<SignChange> changes;
  std::vector<std::vector<CrossingOffset>> offsets;  // per change, per theory Phi*
  double Phi_low = 0, Phi_high = 0;   // the runs' range of Phi()
};

// theory_Phi: the Phi* of the points' mu and Gamma, ascending.
ZeroCrossingComparison compare_zero_crossings(const std::vector<QbarPoint>& points,
                                              const std::vector<double>& theory_Phi);

}  // namespace drumseg::analysis
