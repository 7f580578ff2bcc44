#include "theory_comparison.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "theory/buoyancy.h"
#include "theory/paper_parameters.h"

namespace drumseg::analysis {

namespace {
constexpr Verdict kVerdicts[] = {Verdict::agree,
                                 Verdict::disagree,
                                 Verdict::window_too_short,
                                 Verdict::no_convection_measured,
                                 Verdict::theory_no_drive,
                                 Verdict::no_measured_filling};
}

const char* to_string(Verdict v) {
  switch (v) {
    case Verdict::agree: return "agree";
    case Verdict::disagree: return "disagree";
    case Verdict::window_too_short: return "window too short";
    case Verdict::no_convection_measured: return "no convection measured";
    case Verdict::theory_no_drive: return "theory predicts no drive";
    case Verdict::no_measured_filling: return "n/a (no measured filling)";
  }
  return "";
}

Verdict verdict_from_string(const std::string& text) {
  for (const Verdict v : kVerdicts)
    if (text == to_string(v)) return v;
  throw std::invalid_argument("verdict: \"" + text + "\" is not one of agree, disagree, window too short, "
                              "no convection measured, theory predicts no drive, n/a (no measured filling)");
}

Densities densities_of(const io::GrainTable& grains, const io::RunMetadata& run) {
  if (run.format == io::FileFormat::drumseg_hdf5) return {run.heavy_density, run.light_density, "file config"};
  double vol[2] = {0, 0}, mass[2] = {0, 0};
  bool masses = true;
  for (size_t k = 0; k < grains.size(); ++k) {
    const double r3 = grains.radius[k] * grains.radius[k] * grains.radius[k];
    if (!std::isfinite(grains.mass[k])) masses = false;
    vol[grains.species[k] == sim::kHeavy] += 4.0 / 3.0 * std::numbers::pi * r3;
    mass[grains.species[k] == sim::kHeavy] += grains.mass[k];
  }
  if (masses && vol[0] > 0 && vol[1] > 0) return {mass[1] / vol[1], mass[0] / vol[0], "dump mass and radius columns"};
  return {theory::kSteelDensity, theory::kGlassDensity, "assumed steel/glass (the dump has no mass column)"};
}

double eq4_at_filling(double phi, double mu, double gamma) {
  if (!std::isfinite(phi) || !(gamma > 0)) return std::numeric_limits<double>::quiet_NaN();
  return theory::mean_tangential_drive_over_mg(std::clamp(phi, 0.0, std::numbers::pi), mu, gamma);
}

TheoryPrediction predict_at_filling(double phi, double Phi, double mu, double gamma, double rho_heavy,
                                    double rho_light) {
  TheoryPrediction p;
  p.eq4_over_mg = eq4_at_filling(phi, mu, gamma);
  if (!std::isfinite(p.eq4_over_mg)) return p;
  p.direction = theory::direction_of(p.eq4_over_mg);
  try {
    p.drive_buoyancy_ratio =
        theory::drive_to_buoyancy_ratio(std::clamp(Phi, 0.0, 1.0), mu, gamma, rho_heavy, rho_light);
  } catch (const std::invalid_argument&) {
    // densities the buoyancy law does not take: no ratio
  }
  return p;
}

theory::Direction measured_direction(double qbar, bool convection) {
  if (!convection) return theory::Direction::none;
  return qbar < 0 ? theory::Direction::ccw : theory::Direction::cw;
}

Verdict verdict_of(const std::optional<theory::Direction>& theory, theory::Direction measured,
                   SignificanceClaim qbar_claim) {
  if (qbar_claim == SignificanceClaim::window_too_short) return Verdict::window_too_short;
  if (measured == theory::Direction::none) return Verdict::no_convection_measured;
  if (!theory) return Verdict::no_measured_filling;
  if (*theory == theory::Direction::none) return Verdict::theory_no_drive;
  return *theory == measured ? Verdict::agree : Verdict::disagree;
}

std::string direction_text(const std::optional<theory::Direction>& d) { return d ? theory::to_string(*d) : "n/a"; }

std::optional<theory::Direction> direction_from_text(const std::string& text) {
  if (text.empty() || text == "n/a") return std::nullopt;
  for (const auto d : {theory::Direction::ccw, theory::Direction::cw, theory::Direction::none})
    if (text == theory::to_string(d)) return d;
  throw std::invalid_argument("direction: \"" + text + "\" is not one of ccw, cw, none, n/a");
}

}  // namespace drumseg::analysis
