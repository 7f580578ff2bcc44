// Contact law of the paper's Eqs. 1-2: Hertz normal force with velocity
// damping, and a tangential spring with memory, damping and a Coulomb cap.
//
//   F_n  = 4/3 E* sqrt(R*) d_n^{3/2} - 2 sqrt(5/6) beta sqrt(S_n m*) V_n     (Eq. 1)
//   F_t  = -min(S_t d_t - 2 sqrt(5/6) beta sqrt(S_t m*) V_t, mu F_n) sign(d_t) (Eq. 2)
//   beta = ln e / sqrt(ln^2 e + pi^2),  S_n = 2 E* sqrt(R* d_n),
//   S_t  = 8 E* sqrt(R* d_n) (paper)  or  8 G* sqrt(R* d_n) (Mindlin).
//
// A wall is a partner of infinite mass and infinite radius: R* = r_i, m* = m_i.
// With limit_damping (off by default, as Eq. 1), F_n is floored at 0: the
// damping cannot pull the surfaces together at the end of a contact (LAMMPS'
// pair granular keyword of that name).
// The law is a pure function of the contact geometry, the relative velocity
// at the contact point and the tangential spring (its only history).
// SI units throughout.
#pragma once

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>

namespace drumseg::sim {

using Vec3 = Eigen::Vector3d;

enum class TangentialStiffness { paper, mindlin };

struct Material {
  double youngs_modulus;  // E [Pa]
  double poisson_ratio;   // nu
};

// Per-pair constants, computed once at set-up (pair_constants()).
struct PairConstants {
  double hertz;       // 4/3 E* sqrt(R*)  [N m^-3/2]
  double sn_coeff;    // S_n / sqrt(d_n) = 2 E* sqrt(R*)
  double st_coeff;    // S_t / sqrt(d_n) = 8 E* sqrt(R*) or 8 G* sqrt(R*)
  double damping;     // -2 sqrt(5/6) beta sqrt(m*) (>= 0); damping force = damping sqrt(S) V
  double mu;          // Coulomb friction coefficient
  // damping sqrt(S_n) / d_n^{1/4} and damping sqrt(S_t) / d_n^{1/4}: both
  // damping forces go with d_n^{1/4}, one root for the two.
  double gn_coeff = 0.0, gt_coeff = 0.0;
  // F_n = max(F_n, normal_floor): 0 with limit_damping, -inf without (a
  // double, not a flag, so that the law vectorises over contacts).
  double normal_floor = -std::numeric_limits<double>::infinity();
};

// beta of Eq. 1 from the restitution coefficient e in (0, 1].
double beta_from_restitution(double e);

// 1/E* = (1 - nu_i^2)/E_i + (1 - nu_j^2)/E_j.
double effective_youngs(const Material& a, const Material& b);
// 1/G* = 2(2 - nu_i)(1 + nu_i)/E_i + 2(2 - nu_j)(1 + nu_j)/E_j (Mindlin).
double effective_shear(const Material& a, const Material& b);

// The part of PairConstants that depends on the two materials only (per
// species pair, or grain species and wall): each constant of a contact is
// one of these times a power of its R* and m*, so that grains of their own
// size need only their radii and masses at the contact:
//   hertz = hertz_unit sqrt(R*),  st_coeff = st_unit sqrt(R*),
//   gn_coeff = gn_unit sqrt(m* sqrt(R*)),  gt_coeff = gt_unit sqrt(m* sqrt(R*)).
struct ContactMaterial {
  double hertz_unit;  // 4/3 E*
  double st_unit;     // 8 E* or 8 G*
  double gn_unit;     // -2 sqrt(5/6) beta sqrt(2 E*)
  double gt_unit;     // -2 sqrt(5/6) beta sqrt(st_unit)
  double mu;
  double normal_floor = -std::numeric_limits<double>::infinity();
};

// Throws std::invalid_argument on non-positive moduli, e outside (0, 1] or mu < 0.
ContactMaterial contact_material(const Material& a, const Material& b, double restitution, double mu,
                                 TangentialStiffness stiffness, bool limit_damping = false);

// R* or m* of two partners, a b / (a + b); a wall (b = +infinity) gives a.
// One expression for the scalar set-up and the vectorised batches, so that
// both give the same bits.
inline double reduced(double a, double b) { return std::isinf(b) ? a : a * b / (a + b); }

// The constants of one contact of reduced radius r_star and mass m_star.
inline PairConstants constants_at(const ContactMaterial& k, double r_star, double m_star) {
  const double sr = std::sqrt(r_star), sm = std::sqrt(m_star * sr);
  PairConstants c{};
  c.hertz = k.hertz_unit * sr;
  c.st_coeff = k.st_unit * sr;
  c.gn_coeff = k.gn_unit * sm;
  c.gt_coeff = k.gt_unit * sm;
  c.mu = k.mu;
  c.normal_floor = k.normal_floor;
  return c;
}

// Constants for a pair of grains of radii r_i, r_j and masses m_i, m_j.
// A wall is given by r_j = m_j = +infinity. Throws std::invalid_argument on
// non-positive radii, masses or moduli, e outside (0, 1] or mu < 0.
PairConstants pair_constants(const Material& a, double r_i, double m_i, const Material& b,
                             double r_j, double m_j, double restitution, double mu,
                             TangentialStiffness stiffness, bool limit_damping = false);

// A plain triple of doubles. The law is written on it, not on Vec3, so that
// a loop over many contacts can be vectorised across contacts by the
// compiler (Eigen's own SIMD inside one 3-vector prevents that).
struct Triple {
  double x, y, z;
};
inline Triple operator+(const Triple& a, const Triple& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Triple operator-(const Triple& a, const Triple& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Triple operator*(double s, const Triple& a) { return {s * a.x, s * a.y, s * a.z}; }
inline Triple operator/(const Triple& a, double s) { return {a.x / s, a.y / s, a.z / s}; }
inline Triple operator-(const Triple& a) { return {-a.x, -a.y, -a.z}; }
inline double dot(const Triple& a, const Triple& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Triple cross(const Triple& a, const Triple& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

// Rolling resistance, the constant directional torque model (LIGGGHTS'
// rolling_friction cdt): on grain i a torque of magnitude mu_r R* F_n
// against the rolling part of the relative angular velocity w_i - w_j (its
// component in the tangent plane; the twist about n is not resisted), and
// the opposite on j. A constant torque against a sign chatters about
// w = 0, and a grain feels it at each of its contacts: the magnitude is
// capped at 1/kRollingContacts of what would stop the contact's relative
// rolling in one step, |w_roll| / (kRollingContacts dt (1/I_i + 1/I_j))
// (inv_inertia_sum; a wall adds 0). So a grain with up to kRollingContacts
// contacts slows its spin by at most all of it in a step and never reverses
// it (a steady roll at |w_roll| above the cap feels the full torque), and a
// grain at rest gets no torque. The price: below the cap the torque grows
// with the spin, so a torque tau on a grain is held not at rest but at a
// creep of about kRollingContacts dt tau / I (EPSD's rolling spring would
// hold it still).
inline constexpr double kRollingContacts = 20.0;  // above the contacts of a grain at these size spreads
inline Triple rolling_torque(const Triple& n, const Triple& w_rel, double normal_force, double r_star,
                             double mu_r, double inv_inertia_sum, double dt) {
  const Triple w_roll = w_rel - dot(w_rel, n) * n;
  const double mag = std::sqrt(dot(w_roll, w_roll));
  if (!(mag > 0.0) || !(mu_r > 0.0) || !(normal_force > 0.0)) return {0.0, 0.0, 0.0};
  double torque = mu_r * r_star * normal_force;
  if (dt > 0.0) torque = std::min(torque, mag / (kRollingContacts * dt * inv_inertia_sum));
  return (-torque / mag) * w_roll;
}

// Result of one contact evaluation, acting on grain i (j gets the opposite).
struct ContactLawResult {
  Triple force;       // total force on i
  Triple tangential;  // tangential part of force (for torques)
  Triple spring;      // the tangential spring after the step
  double normal;      // F_n (positive = repulsive)
};

// Evaluates Eqs. 1-2. `n` is the unit normal pointing from j to i, `overlap`
// d_n > 0, `v_rel` the velocity of i's contact point relative to j's. The
// spring holds the tangential displacement d_t; it is rotated into the
// current tangent plane, advanced by v_t dt and truncated so that
// |F_t| <= mu F_n. Branches are simple selects, so that a loop over contacts
// vectorises.
inline ContactLawResult contact_law(const Triple& n, double overlap, const Triple& v_rel, const PairConstants& c,
                                    double dt, Triple spring) {
  const double sqrt_d = std::sqrt(overlap), root4_d = std::sqrt(sqrt_d);
  const double vn = dot(v_rel, n);
  const Triple vt = v_rel - vn * n;
  const double fn = std::max(c.hertz * overlap * sqrt_d - c.gn_coeff * root4_d * vn, c.normal_floor);

  // Keep the spring in the tangent plane, preserving its length (rotation;
  // a zero spring stays zero).
  const double len2 = dot(spring, spring);
  spring = spring - dot(spring, n) * n;
  const double new2 = dot(spring, spring);
  if (new2 > 0.0) spring = std::sqrt(len2 / new2) * spring;
  spring = spring + dt * vt;

  const double st = c.st_coeff * sqrt_d;
  const double gt = c.gt_coeff * root4_d;
  Triple ft = (-st) * spring - gt * vt;
  const double f_max = c.mu * std::max(fn, 0.0);
  const double ft2 = dot(ft, ft);
  if (ft2 > f_max * f_max) {
    // Coulomb sliding: cap |F_t| and set the spring to the value that gives it.
    ft = (f_max / std::sqrt(ft2)) * ft;
    spring = st > 0.0 ? (-1.0 / st) * (ft + gt * vt) : Triple{0.0, 0.0, 0.0};
  }
  return {fn * n + ft, ft, spring, fn};
}

// The same law on Vec3, the spring updated in place.
struct ContactForce {
  Vec3 force;        // total force on i
  Vec3 tangential;   // tangential part of force (for torques)
  double normal;     // F_n (positive = repulsive)
};
inline ContactForce hertz_contact(const Vec3& n, double overlap, const Vec3& v_rel, const PairConstants& c,
                                  double dt, Vec3& spring) {
  const ContactLawResult r = contact_law({n.x(), n.y(), n.z()}, overlap, {v_rel.x(), v_rel.y(), v_rel.z()}, c, dt,
                                         {spring.x(), spring.y(), spring.z()});
  spring = Vec3(r.spring.x, r.spring.y, r.spring.z);
  return {Vec3(r.force.x, r.force.y, r.force.z), Vec3(r.tangential.x, r.tangential.y, r.tangential.z), r.normal};
}

}  // namespace drumseg::sim
