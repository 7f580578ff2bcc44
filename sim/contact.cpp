#include "contact.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace drumseg::sim {

namespace {
void require_positive(const char* what, double v) {
  if (!(v > 0.0)) throw std::invalid_argument(std::string(what) + " must be > 0, got " + std::to_string(v));
}
void require_material(const Material& m) {
  require_positive("youngs_modulus", m.youngs_modulus);
  if (!(m.poisson_ratio > -1.0 && m.poisson_ratio < 0.5))
    throw std::invalid_argument("poisson_ratio must be in (-1, 0.5), got " +
                                std::to_string(m.poisson_ratio));
}
}  // namespace

double beta_from_restitution(double e) {
  if (!(e > 0.0 && e <= 1.0))
    throw std::invalid_argument("restitution must be in (0, 1], got " + std::to_string(e));
  const double l = std::log(e);
  return l / std::sqrt(l * l + std::numbers::pi * std::numbers::pi);
}

double effective_youngs(const Material& a, const Material& b) {
  return 1.0 / ((1.0 - a.poisson_ratio * a.poisson_ratio) / a.youngs_modulus +
                (1.0 - b.poisson_ratio * b.poisson_ratio) / b.youngs_modulus);
}

double effective_shear(const Material& a, const Material& b) {
  return 1.0 / (2.0 * (2.0 - a.poisson_ratio) * (1.0 + a.poisson_ratio) / a.youngs_modulus +
                2.0 * (2.0 - b.poisson_ratio) * (1.0 + b.poisson_ratio) / b.youngs_modulus);
}

ContactMaterial contact_material(const Material& a, const Material& b, double restitution, double mu,
                                 TangentialStiffness stiffness, bool limit_damping) {
  require_material(a);
  require_material(b);
  if (!(mu >= 0.0)) throw std::invalid_argument("friction must be >= 0, got " + std::to_string(mu));
  const double e_star = effective_youngs(a, b);
  const double t_mod = stiffness == TangentialStiffness::paper ? e_star : effective_shear(a, b);
  const double damping = -2.0 * std::sqrt(5.0 / 6.0) * beta_from_restitution(restitution);
  ContactMaterial k{};
  k.hertz_unit = 4.0 / 3.0 * e_star;
  k.st_unit = 8.0 * t_mod;
  k.gn_unit = damping * std::sqrt(2.0 * e_star);
  k.gt_unit = damping * std::sqrt(k.st_unit);
  k.mu = mu;
  k.normal_floor = limit_damping ? 0.0 : -std::numeric_limits<double>::infinity();
  return k;
}

PairConstants pair_constants(const Material& a, double r_i, double m_i, const Material& b,
                             double r_j, double m_j, double restitution, double mu,
                             TangentialStiffness stiffness, bool limit_damping) {
  require_positive("radius", r_i);
  require_positive("radius", r_j);
  require_positive("mass", m_i);
  require_positive("mass", m_j);
  const ContactMaterial k = contact_material(a, b, restitution, mu, stiffness, limit_damping);
  const double r_star = reduced(r_i, r_j), m_star = reduced(m_i, m_j);
  PairConstants c = constants_at(k, r_star, m_star);
  c.sn_coeff = 2.0 * effective_youngs(a, b) * std::sqrt(r_star);
  c.damping = -2.0 * std::sqrt(5.0 / 6.0) * beta_from_restitution(restitution) * std::sqrt(m_star);
  return c;
}

}  // namespace drumseg::sim
