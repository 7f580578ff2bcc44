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

PairConstants pair_constants(const Material& a, double r_i, double m_i, const Material& b,
                             double r_j, double m_j, double restitution, double mu,
                             TangentialStiffness stiffness, bool limit_damping) {
  require_material(a);
  require_material(b);
  require_positive("radius", r_i);
  require_positive("radius", r_j);
  require_positive("mass", m_i);
  require_positive("mass", m_j);
  if (!(mu >= 0.0)) throw std::invalid_argument("friction must be >= 0, got " + std::to_string(mu));

  const double r_star = 1.0 / (1.0 / r_i + 1.0 / r_j);  // 1/inf = 0: a wall gives r_i
  const double m_star = 1.0 / (1.0 / m_i + 1.0 / m_j);
  const double e_star = effective_youngs(a, b);
  const double t_mod = stiffness == TangentialStiffness::paper ? e_star : effective_shear(a, b);
  const double beta = beta_from_restitution(restitution);

  PairConstants c{};
  c.hertz = 4.0 / 3.0 * e_star * std::sqrt(r_star);
  c.sn_coeff = 2.0 * e_star * std::sqrt(r_star);
  c.st_coeff = 8.0 * t_mod * std::sqrt(r_star);
  c.damping = -2.0 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(m_star);
  c.mu = mu;
  c.gn_coeff = c.damping * std::sqrt(c.sn_coeff);
  c.gt_coeff = c.damping * std::sqrt(c.st_coeff);
  c.normal_floor = limit_damping ? 0.0 : -std::numeric_limits<double>::infinity();
  return c;
}

}  // namespace drumseg::sim
