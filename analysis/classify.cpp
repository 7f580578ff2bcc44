#include "classify.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "options/option_table.h"

namespace drumseg::analysis {

const ThresholdLimit& threshold_limit(const std::string& key) {
  for (const ThresholdLimit& l : kThresholdLimits)
    if (key == l.key) return l;
  throw std::logic_error("no classifier threshold '" + key + "'");
}

void validate(const ClassifierThresholds& t) {
  for (const ThresholdLimit& l : kThresholdLimits)
    options::check_value(options::real(l.key, l.lo, l.hi, "", ""), t.*l.value);
}

Classification classify(const SegregationIndices& ix, const FlowEvidence& flow, const ClassifierThresholds& t) {
  // A label is never drawn from NaN: every comparison below would be false.
  if (!std::isfinite(ix.vertical) || !std::isfinite(ix.radial) || !std::isfinite(ix.eyes) || std::isnan(flow.q_bar.value)) {
    std::ostringstream msg;
    msg << "cannot classify: I_v = " << ix.vertical << ", I_r = " << ix.radial << ", I_e = " << ix.eyes
        << ", Qbar = " << flow.q_bar.value << " (a non-finite input)";
    throw std::runtime_error(msg.str());
  }
  Classification c;
  const double q = flow.q_bar.value;
  c.significance = flow.q_bar.std_error > 0 ? std::abs(q) / flow.q_bar.std_error : (q != 0 ? INFINITY : 0.0);
  c.column_speed = flow.column_grains > 0 ? q * flow.box_height / flow.column_grains : 0.0;
  c.claim = significance_claim(q, flow.q_bar.std_error, flow.q_bar.window_too_short, t.significance);
  c.convection = c.claim == SignificanceClaim::significant && std::abs(c.column_speed) >= t.min_column_speed &&
                 std::abs(q) >= t.min_qbar;
  std::ostringstream why;
  why.precision(3);
  why << "Qbar = " << q << " +- " << flow.q_bar.std_error << " s^-1 (" << flow.source << ", " << c.significance
      << " sigma, u_c = " << c.column_speed << " m/s): "
      << (c.convection ? (q < 0 ? "significant counterclockwise convection; " : "significant clockwise convection; ")
          : c.claim == SignificanceClaim::window_too_short
              ? "window too short for a claim on Qbar (its error has not levelled off), judged as weak convection; "
              : "weak convection; ")
      << "I_v = " << ix.vertical << ", I_r = " << ix.radial << ", I_e = " << ix.eyes << " -> ";
  if (c.convection && q < 0) {
    if (ix.eyes >= t.eyes) {
      c.label = Pattern::ccw_two_eye;
      why << "I_e >= " << t.eyes << " (heavy eyes)";
    } else if (ix.radial >= t.radial) {
      c.label = Pattern::ccw_two_eye;
      why << "I_r >= " << t.radial << " (heavy core)";
    } else {
      c.label = Pattern::mixed;
      why << "no heavy eyes or core (I_e < " << t.eyes << ", I_r < " << t.radial << ")";
    }
  } else if (c.convection) {
    if (ix.eyes >= t.eyes) {
      c.label = Pattern::cw_two_eye;
      why << "I_e >= " << t.eyes << " (heavy eyes)";
    } else {
      c.label = Pattern::mixed;
      why << "no heavy eyes (I_e < " << t.eyes << ")";
    }
  } else if (ix.vertical >= t.vertical) {
    c.label = Pattern::bne;
    why << "I_v >= " << t.vertical << " (light on top)";
  } else if (ix.vertical <= -t.vertical) {
    c.label = Pattern::rbne;
    why << "I_v <= -" << t.vertical << " (heavy on top)";
  } else if (ix.radial >= t.radial) {
    c.label = Pattern::dumpling;
    why << "I_r >= " << t.radial << " (heavy core)";
  } else {
    c.label = Pattern::mixed;
    why << "no layering or core (|I_v| < " << t.vertical << ", I_r < " << t.radial << ")";
  }
  c.reason = why.str();
  c.structure = structure_of(ix, t);
  c.roll.direction = q < 0 ? "ccw" : q > 0 ? "cw" : "none";
  c.roll.claimed = c.convection;
  return c;
}

StructureCall structure_of(const SegregationIndices& ix, const ClassifierThresholds& t) {
  std::ostringstream why;
  why.precision(3);
  StructureCall s;
  if (ix.vertical >= t.vertical) {
    s.label = Structure::bne;
    why << "I_v = " << ix.vertical << " >= " << t.vertical << " (light on top)";
  } else if (ix.vertical <= -t.vertical) {
    s.label = Structure::rbne;
    why << "I_v = " << ix.vertical << " <= -" << t.vertical << " (heavy on top)";
  } else if (ix.eyes >= t.eyes) {
    s.label = Structure::two_eye;
    why << "I_e = " << ix.eyes << " >= " << t.eyes << " (heavy eyes)";
  } else if (ix.radial >= t.radial) {
    s.label = Structure::dumpling;
    why << "I_r = " << ix.radial << " >= " << t.radial << " (heavy core)";
  } else {
    s.label = Structure::mixed;
    why << "no eyes, layering or core (I_e = " << ix.eyes << ", I_v = " << ix.vertical << ", I_r = " << ix.radial
        << ")";
  }
  s.reason = why.str();
  return s;
}

std::string Classification::roll_text() const {
  if (roll.claimed || roll.direction == "none") return roll.direction;
  return roll.direction + ", " +
         (claim == SignificanceClaim::significant ? std::string("below the convection floor") : to_string(claim));
}

}  // namespace drumseg::analysis
