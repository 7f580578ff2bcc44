// Period-averaged tangential wall drive on grains at the drum wall, paper
// Eq. 4 (right half of the drum, positive = counterclockwise):
//   4a  Fbar_tau = 1/2 m g (mu Gamma sin phi + cos phi - 1),  0 <= phi <= pi/2,
//   4b  Fbar_tau = 1/2 m g (mu Gamma sin phi - 1),            pi/2 < phi <= pi,
// phi the filling angle [rad], mu the grain-wall friction coefficient, Gamma
// the dimensionless vibration acceleration A (2 pi f)^2 / g, T_U = T_D = T/2.
// Both come from (1/T) times the integral over t in [0, T_U] or [0, T_D] and
// over the wetted wall angle theta of the friction mu m g Gamma cos theta
// (upward phase, lower wall), minus gravity's tangential component
// m g sin theta (downward phase, lower wall), minus, for phi > pi/2, the
// friction of the upper wall during the downward phase. The printed 4b only
// follows when that last term is taken with |cos theta| (cos theta < 0 there):
// the integral of |cos theta| over [pi/2, phi] is 1 - sin phi. 4a and 4b meet
// at phi = pi/2 with value 1/2 m g (mu Gamma - 1).
//
// Zero crossings: 4a vanishes at phi = 0 for every mu, Gamma (no wetted wall;
// this trivial zero is never reported) and at phi* = 2 atan(mu Gamma), which
// lies on the 4a branch when mu Gamma <= 1; 4b vanishes where
// sin phi = 1/(mu Gamma), i.e. at pi - asin(1/(mu Gamma)) on (pi/2, pi] when
// mu Gamma > 1. So there is one sign change (+ to -) when mu > 0 and none when
// mu = 0 (the drive is then <= 0 everywhere). Only the right half is modelled:
// functions taking phi accept [0, pi] and reject negative phi (the left half is
// the mirror image, with the sign of the drive reversed).
// Bad input throws std::invalid_argument naming the argument and its range.
#pragma once

#include <string>
#include <vector>

namespace drumseg::theory {

// Default gravitational acceleration [m/s^2], the paper's value.
inline constexpr double kStandardGravity = 9.8;

// |Fbar_tau / (m g)| below this counts as no drive (Direction::none).
inline constexpr double kDirectionTolerance = 1e-9;

// Eq. 4a/4b divided by m g (dimensionless). phi in [0, pi], mu >= 0, gamma > 0.
double mean_tangential_drive_over_mg(double phi, double mu, double gamma);

// Eq. 4's terms divided by m g, the pieces a measurement sets beside it
// (analysis/wall_drive_measure.h): lift, the friction of the lower wall
// during the rise, 1/2 mu Gamma sin(min(phi, pi/2)); push, for phi > pi/2
// the friction of the upper wall during the descent (with |cos theta|),
// -1/2 mu Gamma (1 - sin phi), else 0; gravity, minus the tangential weight
// during the descent over the lower wall, -1/2 (1 - cos phi) for
// phi <= pi/2 and -1/2 above. The friction lift + push is 1/2 mu Gamma
// sin phi on both branches; the total is Eq. 4a/4b. Same arguments and
// checks as mean_tangential_drive_over_mg.
struct DriveTerms {
  double lift = 0.0;
  double push = 0.0;
  double gravity = 0.0;
  double friction() const { return lift + push; }
  double total() const { return lift + push + gravity; }
};
DriveTerms drive_terms_over_mg(double phi, double mu, double gamma);

// Eq. 4a/4b in newtons, for a grain of mass m [kg] > 0 under gravity g [m/s^2] > 0.
double mean_tangential_drive(double phi, double mu, double gamma, double mass,
                             double g = kStandardGravity);

// Non-trivial zero crossings of Eq. 4 in phi [rad], ascending, in (0, pi];
// in closed form (see above). Empty when mu = 0.
std::vector<double> zero_crossing_angles(double mu, double gamma);

// The same crossings as filling fractions Phi = phi/pi, ascending, in (0, 1].
std::vector<double> zero_crossing_fractions(double mu, double gamma);

// Independent numerical check of zero_crossing_angles: samples Eq. 4 at
// phi = pi k / samples, k = 1..samples, and bisects every sign change to
// machine precision. Crossings below pi/samples are not seen. samples >= 2.
std::vector<double> zero_crossing_angles_bracketed(double mu, double gamma, int samples = 4096);

// Sense of the forced convection on the right half of the drum.
enum class Direction { ccw, cw, none };

// "ccw", "cw" or "none".
std::string to_string(Direction direction);

// Direction of a drive value Fbar_tau/(m g): > tolerance -> ccw,
// < -tolerance -> cw, otherwise none (tolerance = kDirectionTolerance).
Direction direction_of(double drive_over_mg);

// Direction predicted by Eq. 4 at filling fraction Phi in [0, 1].
Direction predicted_direction(double Phi, double mu, double gamma);

}  // namespace drumseg::theory
