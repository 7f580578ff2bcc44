// The tangential wall drive per wall grain, measured as Eq. 4 models it
// (theory/wall_drive.h: friction during the rise minus the tangential weight
// during the descent, per grain at the wall, over the period and the wetted
// arc), set beside Eq. 4's two terms at the measured filling angle phi.
//
// Population: the cylinder contacts on the right half (0 <= theta < pi; a
// contact is one grain touching the wall at one sampled step). Per contact i:
//   friction  F_tau,i / (m_i g)   (F_tau counterclockwise, DESIGN.md),
//   gravity   -sin(theta_i)       (the weight -m g e_z on the ccw tangent
//                                  (cos theta, sin theta)).
// Period average, uniform in phase: with per phase bin p (of P) the sampled
// steps S_p, contacts n_p and the sums F_p, G_p of the two terms,
//   per-contact friction = mean_p (F_p / S_p) / mean_p (n_p / S_p)
// over the bins with S_p > 0: the drive on all touching grains, averaged over
// the period, per mean touching grain (a grain that leaves the wall feels no
// friction and does not count). Gravity likewise. These are averages over
// the wetted arc and the period; Eq. 4 integrates over the arc (d theta, one
// grain per radian) instead, so both are given in Eq. 4's normalisation:
//   friction, gravity = phi x the per-contact means,  total = their sum,
// beside Eq. 4's terms (theory::drive_terms_over_mg): the friction
// eq4.friction() = 1/2 mu Gamma sin phi, the weight eq4.gravity, the total
// eq4.total(). Eq. 4 counts the weight during the descent only (T_D = T/2)
// while the measured weight acts all period: for a bed touching the wall at
// all phases the measured gravity is about twice Eq. 4's, -(1 - cos phi)
// against -1/2 (1 - cos phi) (phi <= pi/2). The halves compare term by
// term: friction_rise with eq4.lift, friction_descent with eq4.push,
// gravity_descent with eq4.gravity, gravity_rise with Eq. 4's nothing.
//
// Phase profile: phase_friction[p] = phi (F_p / S_p) / mean_q (n_q / S_q),
// whose mean over the sampled bins is `friction` (NaN: bin not sampled);
// the rise (drum moving up, cos psi > 0) and descent shares add each bin's
// profile times the fraction of the bin in that half, over P' sampled bins:
// friction_rise + friction_descent = friction.
//
// Error: each block (whole blocks of block_time within the window) gives its
// own friction, gravity and total by the same formulas; the standard errors
// come from the blocking scan of those values in time order (blocking.h:
// +inf with fewer than 2 blocks; the total's scan also says whether the
// window is too short for a claim).
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "estimate.h"
#include "io/frame.h"
#include "io/in_situ_records.h"
#include "significance.h"
#include "sim/observables.h"
#include "theory/wall_drive.h"

namespace drumseg::analysis {

using io::WallDriveSeries;

// Turns a wall-contact record (rows in time order, rows of one sampled step
// sharing its time) into blocks: the same accumulator as a run's, fed one
// step at a time with the rows t_from <= t <= t_to. A sampled step without
// contacts leaves no row and is not counted.
class WallDriveRecord {
 public:
  WallDriveRecord(int phase_bins, double block_time, double g);
  // mass[grain] [kg]; a grain index outside it throws std::runtime_error.
  void add(const io::WallContactBlock& rows, double t_from, double t_to, const std::vector<double>& mass);
  // Adds the last step; completed blocks only (as in situ).
  WallDriveSeries finish(const std::vector<double>& mass);

 private:
  void flush(const std::vector<double>& mass);
  sim::WallDriveAccumulator acc_;
  bool pending_ = false;
  double time_ = 0.0, phase_ = 0.0;
  std::vector<sim::WallContact> step_;
};

struct WallDriveMeasure {
  double phi = std::numeric_limits<double>::quiet_NaN();  // measured filling angle [rad]
  double mu = 0.0, gamma = 0.0;
  std::string source;
  long blocks = 0;
  double t_first = 0.0, t_last = 0.0;  // span of the blocks used [s]
  double contacts = 0.0, steps = 0.0;
  int phase_bins = 0, phase_bins_sampled = 0;
  double mean_contacts = std::numeric_limits<double>::quiet_NaN();  // touching grains per step
  // Eq. 4's normalisation (phi x per-contact mean); see above. The total's
  // error is from a blocking scan of the blocks (its window_too_short: no
  // plateau with enough blocks, no claim; effective_samples: independent
  // blocks).
  Estimate friction, gravity, total;
  double friction_rise = std::numeric_limits<double>::quiet_NaN();
  double friction_descent = std::numeric_limits<double>::quiet_NaN();
  double gravity_rise = std::numeric_limits<double>::quiet_NaN();
  double gravity_descent = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> phase_centre, phase_friction, phase_gravity;  // [phase_bins]
  theory::DriveTerms eq4;  // at phi
};

// The blocks with t_start >= t_from and t_end <= t_to. phi in [0, pi] (NaN:
// measured values NaN, Eq. 4 too), mu >= 0, gamma > 0 (theory/wall_drive.h
// checks). No block, or no contact in them: counts 0, values NaN.
WallDriveMeasure measure_wall_drive(const WallDriveSeries& series, double phi, double mu, double gamma,
                                    double t_from = -std::numeric_limits<double>::infinity(),
                                    double t_to = std::numeric_limits<double>::infinity());

// The verdict of the measured total against Eq. 4's at phi, by the one
// significance rule (significance.h; k the classifier's, classify.h):
// window too short when the total's error scan found no plateau,
// undecided when the total is not significant (or not finite) or Eq. 4
// gives no direction (theory::direction_of); else agree or disagree by
// sign.
enum class DriveVerdict { agree, disagree, undecided, window_too_short };
DriveVerdict wall_drive_verdict(const WallDriveMeasure& m, double significance = kSignificanceThreshold);
// The sense of the measured total (ccw when > 0) whatever its significance,
// and of Eq. 4's total at phi; none when the value is not finite or zero.
theory::Direction measured_drive_direction(const WallDriveMeasure& m);
theory::Direction eq4_drive_direction(const WallDriveMeasure& m);
// "agree", "disagree", "undecided", "window too short".
const char* to_string(DriveVerdict v);
// The inverse of to_string; nothing for another text.
std::optional<DriveVerdict> drive_verdict_from(const std::string& text);

}  // namespace drumseg::analysis
