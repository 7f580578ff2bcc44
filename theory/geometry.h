// Filling geometry of the drum (paper, Sec. 2): the filling angle phi is the
// half-angle, seen from the drum centre, of the wall wetted by a flat bed;
// the filling fraction is Phi = |phi|/pi, the filling height
// H_f = R (1 - cos phi), and the filled share of the drum's cross-section is
// (phi - sin phi cos phi)/pi (a circular segment). Angles in radians, lengths
// in metres. Bad input throws std::invalid_argument naming the argument and
// its allowed range.
#pragma once

namespace drumseg::theory {

// Phi = |phi|/pi for phi in [-pi, pi]; the result lies in [0, 1].
double filling_fraction(double phi);

// phi = pi Phi for Phi in [0, 1]: the right-half (non-negative) filling angle.
double filling_angle(double Phi);

// H_f = R (1 - cos phi) for phi in [-pi, pi] and R > 0; the result lies in [0, 2R].
double fill_height(double phi, double R);

// phi = acos(1 - H_f/R) in [0, pi] for H_f in [0, 2R] and R > 0.
double filling_angle_from_height(double H_f, double R);

// Filled area / drum area = (|phi| - sin|phi| cos|phi|)/pi for phi in [-pi, pi].
double filled_area_fraction(double phi);

}  // namespace drumseg::theory
