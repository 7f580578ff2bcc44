#include "lammps_contact.h"
#include "theory/number_text.h"


#include <cmath>
#include <stdexcept>
#include <string>

namespace drumseg::sim {
namespace {

// The bracket on which tsuji_alpha falls monotonically (its derivative is
// < -0.11 there) from 11.33 to -0.031, enclosing every target in [0, sqrt 5].
constexpr double kTsujiLo = -0.5;
constexpr double kTsujiHi = 1.1;

// One contact between materials a and b (b = the wall for a wall contact).
// `wall_fix` selects the fix wall/gran form of E*, E/(2(1 - nu)).
LammpsContact contact_for(const Material& a, const Material& b, double mu,
                          TangentialStiffness t, bool wall_fix) {
  LammpsContact k{};
  k.e_star = effective_youngs(a, b);
  k.g_star = effective_shear(a, b);
  // Any nu works once E is chosen to match: take the mean, so that equal
  // materials get back their own E and nu (wall: E/(1 + nu)).
  k.poisson = 0.5 * (a.poisson_ratio + b.poisson_ratio);
  k.youngs = wall_fix ? 2.0 * (1.0 - k.poisson) * k.e_star
                      : 2.0 * (1.0 - k.poisson * k.poisson) * k.e_star;
  if (a.youngs_modulus == b.youngs_modulus && a.poisson_ratio == b.poisson_ratio && !wall_fix)
    k.youngs = a.youngs_modulus;  // the same value without round-off
  const double t_mod = t == TangentialStiffness::paper ? k.e_star : k.g_star;
  k.kt = 8.0 * t_mod;
  k.x_gamma_t = std::sqrt(k.kt / (2.0 * k.e_star));  // sqrt(S_t / S_n)
  k.mu = mu;
  return k;
}

}  // namespace

double tsuji_alpha(double e) {
  return 1.2728 - 4.2783 * e + 11.087 * e * e - 22.348 * std::pow(e, 3) + 27.467 * std::pow(e, 4) -
         18.022 * std::pow(e, 5) + 4.8218 * std::pow(e, 6);
}

double tsuji_target_alpha(double e) {
  if (!(e > 0.0 && e <= 1.0))
    theory::throw_out_of_range("contact.restitution", e, "(0, 1]");
  return std::sqrt(5.0) * std::abs(beta_from_restitution(e));
}

double tsuji_input_for_restitution(double e) {
  const double target = tsuji_target_alpha(e);
  double lo = kTsujiLo, hi = kTsujiHi;  // alpha(lo) > target >= alpha(hi)
  while (true) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;  // the bracket is two adjacent doubles
    (tsuji_alpha(mid) > target ? lo : hi) = mid;
  }
  return std::abs(tsuji_alpha(lo) - target) < std::abs(tsuji_alpha(hi) - target) ? lo : hi;
}

LammpsConstants lammps_constants(const SimConfig& c) {
  validate(c);
  // The deck has one damping per pair style and no rolling model.
  if (c.rolling_friction != 0.0)
    throw std::invalid_argument("contact.rolling_friction = " + theory::number_text(c.rolling_friction) +
                                " has no counterpart in the exported LAMMPS deck; allowed: 0");
  for (const auto& [key, e] : {std::pair<const char*, double>{"contact.wall_restitution", c.wall_restitution},
                               {"contact.plate_restitution", c.plate_restitution}})
    if (e >= 0.0 && e != c.restitution)
      throw std::invalid_argument(std::string(key) + " = " + theory::number_text(e) +
                                  " differs from contact.restitution, which the exported LAMMPS deck uses for every "
                                  "contact; allowed: -1 or contact.restitution");
  LammpsConstants k{};
  k.restitution = c.restitution;
  k.beta = beta_from_restitution(c.restitution);
  k.alpha = tsuji_target_alpha(c.restitution);
  k.tsuji_input = tsuji_input_for_restitution(c.restitution);
  k.tangential = c.tangential;
  const Material& ml = c.light.material;
  const Material& mh = c.heavy.material;
  k.pair[0] = contact_for(ml, ml, c.friction, c.tangential, false);
  k.pair[1] = contact_for(ml, mh, c.friction, c.tangential, false);
  k.pair[2] = contact_for(mh, mh, c.friction, c.tangential, false);
  k.wall[0] = contact_for(ml, c.wall, c.grain_wall_friction(), c.tangential, true);
  k.wall[1] = contact_for(mh, c.wall, c.grain_wall_friction(), c.tangential, true);
  const Material plate = c.plate_material();
  k.plate[0] = contact_for(ml, plate, c.grain_plate_friction(), c.tangential, true);
  k.plate[1] = contact_for(mh, plate, c.grain_plate_friction(), c.tangential, true);
  k.separate_plates = plate.youngs_modulus != c.wall.youngs_modulus || plate.poisson_ratio != c.wall.poisson_ratio ||
                      c.grain_plate_friction() != c.grain_wall_friction();
  k.limit_damping = c.limit_damping != 0;
  k.radius = c.drum_radius;
  k.thickness = c.drum_thickness;
  k.frequency = c.frequency;
  k.gamma = c.gamma;
  k.g = c.g;
  k.amplitude = c.amplitude();
  k.dt = c.dt;
  k.skin = c.skin;
  return k;
}

}  // namespace drumseg::sim
