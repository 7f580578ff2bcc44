// Where drumseg decides whether theory and simulation agree on a run.
//
// Theory at the measured filling (predict_at_filling): Eq. 4's mean
// tangential wall drive F̄τ/(m g) at the measured filling angle phi
// (theory/wall_drive.h), its direction (> 0 ccw, < 0 cw, none on a zero
// crossing) and the drive/buoyancy ratio at the measured Phi
// (theory/buoyancy.h, mean grain mass). No measured filling (phi not
// finite) or no vibration (Gamma <= 0): no prediction (direction empty,
// numbers NaN); a ratio the buoyancy law cannot give (e.g. equal
// densities) is NaN.
//
// Densities (densities_of): a drumseg file's config; a dump's mass and
// radius columns (mass / volume of each species), else assumed steel/glass
// (7900, 2500 kg/m^3). The drum's parameters the theory needs
// (DrumParameters): mu, Gamma, frequency, g and the densities, as analyze()
// found them.
//
// Measured direction (measured_direction): Q̄ > 0 is upward flow at the
// centre = clockwise convection on the right half, Q̄ < 0 counterclockwise;
// none unless the classifier found significant convection (classify.h).
//
// Verdict (verdict_of), first match wins:
//   window too short          Q̄'s error scan found no plateau (significance.h): no claim;
//   no convection measured    measured direction none;
//   theory predicts no drive  Eq. 4's direction none;
//   no measured filling       no prediction;
//   agree / disagree          the two directions equal / opposite.
#pragma once

#include <limits>
#include <optional>
#include <string>

#include "io/frame.h"
#include "io/run_metadata.h"
#include "significance.h"
#include "theory/wall_drive.h"

namespace drumseg::analysis {

enum class Verdict { agree, disagree, window_too_short, no_convection_measured, theory_no_drive, no_measured_filling };

// "agree", "disagree", "window too short", "no convection measured",
// "theory predicts no drive", "n/a (no measured filling)".
const char* to_string(Verdict v);
// The inverse of to_string; throws std::invalid_argument naming the text.
Verdict verdict_from_string(const std::string& text);

struct TheoryPrediction {
  double eq4_over_mg = std::numeric_limits<double>::quiet_NaN();
  std::optional<theory::Direction> direction;  // empty: no prediction
  double drive_buoyancy_ratio = std::numeric_limits<double>::quiet_NaN();
};

struct Densities {
  double heavy = 0, light = 0;  // [kg/m^3]
  std::string source;           // "file config", "dump mass and radius columns" or "assumed steel/glass (...)"
};
Densities densities_of(const io::GrainTable& grains, const io::RunMetadata& run);

struct DrumParameters {
  double mu = 0, gamma = 0, frequency = 0, g = 9.8;
  Densities densities;
};

// Eq. 4 at phi [rad] (clamped to [0, pi]); NaN when phi is not finite or gamma <= 0.
double eq4_at_filling(double phi, double mu, double gamma);

// phi [rad] and Phi measured; densities [kg/m^3] of the two species.
TheoryPrediction predict_at_filling(double phi, double Phi, double mu, double gamma, double rho_heavy,
                                    double rho_light);

theory::Direction measured_direction(double qbar, bool convection);

Verdict verdict_of(const std::optional<theory::Direction>& theory, theory::Direction measured,
                   SignificanceClaim qbar_claim);

// "ccw", "cw", "none", or "n/a" for no prediction (report.json's words).
std::string direction_text(const std::optional<theory::Direction>& d);
// The inverse: "n/a" (or empty) gives no prediction; throws std::invalid_argument otherwise.
std::optional<theory::Direction> direction_from_text(const std::string& text);

}  // namespace drumseg::analysis
