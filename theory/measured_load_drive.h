// Eq. 4 with a measured wall load: the period-averaged tangential drive on
// a grain at the wall (right half, positive = counterclockwise, over m g)
// with the normal load F_n(theta, psi) a run measured in place of the
// model's. Eq. 4 is, per grain and over the period T (t = psi T / 2 pi),
//
//   lift    =  (1/T) int_rise    int_0^min(phi, pi/2)  mu F_n / (m g) dtheta dt
//   push    = -(1/T) int_descent int_pi/2^phi          mu F_n / (m g) dtheta dt   (phi > pi/2)
//   gravity = -(1/T) int_descent int_0^min(phi, pi/2)  sin theta dtheta dt
//
// the lower wall's friction dragging the grains up while the drum rises
// (cos psi > 0), the upper wall's pushing them back down while it descends,
// and the weight's tangential part while the grains slide back. The paper
// takes F_n = m g Gamma cos theta on the lower wall during the rise and
// m g Gamma |cos theta| on the upper wall during the descent, which gives
// Eq. 4a/4b (wall_drive.h's drive_terms_over_mg) term by term; a measured
// map puts the load the grains really feel in their place (the lower wall
// carries the bed's weight too, which Eq. 4 leaves out). The friction stays
// in the sliding limit (|F_t| = mu F_n), as in Eq. 4.
//
// The map is piecewise constant: bin k of theta covers [k, k+1) pi /
// theta_bins, bin p of psi [p, p+1) 2 pi / phase_bins, and the integrals are
// exact for it (a bin cut by a limit counts by the part inside).
#pragma once

#include <vector>

#include "wall_drive.h"

namespace drumseg::theory {

struct WallLoadMap {
  int theta_bins = 0, phase_bins = 0;
  std::vector<double> load;  // F_n / (m g) per grain at the wall, [phase * theta_bins + theta]
  double at(int phase, int theta) const { return load[static_cast<size_t>(phase) * theta_bins + theta]; }
};

// When each wall's friction counts: Eq. 4's phases (the lower wall during
// the rise, the upper during the descent), or the whole period for both
// (the measured load says when a wall is loaded; Eq. 4 assumes it).
enum class DrivePhases { eq4, whole_period };

// Throws std::invalid_argument for a map whose size is not theta_bins x
// phase_bins (both >= 1) or holds a non-finite load, phi outside [0, pi] or
// mu < 0.
DriveTerms measured_load_drive_over_mg(const WallLoadMap& map, double phi, double mu,
                                       DrivePhases phases = DrivePhases::eq4);

// The slip-weighted drive: friction only where the grains slide, against
// their slip. A sliding contact (at the Coulomb cap) feels mu F_n against
// its slip velocity v (the grain's contact point along the wall, ccw +), so
// over the period and the wall
//
//   F̄τ_slip / (m g) = -(1/T) int_0^T int_0^phi mu n_s dtheta dt,
//   n_s(theta, psi) = < F_n sgn(v) over the sliding contacts, 0 for the others > / (m g)
//
// per wall contact of the bin (`signed_sliding_load`, a map like the load
// map): both walls and the whole period alike, the measured slip saying
// where and in which sense the friction drives, which Eq. 4 assumes (the
// lower wall dragging the grains up during the rise, the upper pushing them
// down during the descent, all contacts sliding). No weight term: the weight
// acts on sliding and sticking grains alike, and a sticking contact's static
// friction only balances the other forces on the grain. Throws
// std::invalid_argument as measured_load_drive_over_mg.
double slip_weighted_drive_over_mg(const WallLoadMap& signed_sliding_load, double phi, double mu);

// The model's load as such a map (bin means of Gamma cos theta on the
// lower wall during the rise, Gamma |cos theta| on the upper wall during
// the descent, 0 elsewhere): measured_load_drive_over_mg of it is Eq. 4 at
// every phi on a bin edge.
WallLoadMap eq4_load_map(double gamma, int theta_bins, int phase_bins);

// The filling angles in (0, pi] where the measured-load drive changes sign,
// ascending (bisected to 1e-12 rad between samples pi k / samples).
std::vector<double> measured_load_zero_crossings(const WallLoadMap& map, double mu, int samples = 2048);

}  // namespace drumseg::theory
