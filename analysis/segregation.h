// Segregation indices of one frame, each in [-1, 1], from drum-frame
// positions (x horizontal, z up, circle centre (0, R)) and species.
//
// vertical  I_v = (z̄_l - z̄_h) / (sqrt(3) sigma_z), clamped to [-1, 1];
//           sigma_z = standard deviation of z over all grains. +1: light on
//           top (BNE) — exactly 1 for a bed of uniform density split into
//           two flat layers (any share of each species), -1: heavy on top
//           (RBNE), 0: mixed.
// radial    I_r = (<r²>_l - <r²>_h) / (<r²>_l + <r²>_h), r = distance in
//           the x-z plane from the centroid of all grains. > 0: heavy closer
//           to the bed's centre than light (a heavy core, "dumpling"); 1/2
//           for a heavy disc inside a light ring of equal count.
// eyes      I_e = s (c_lobes - c_axis) / (c_lobes + c_axis), with c the heavy
//           fraction (heavy / all grains) in the axis column |x| < a and in
//           the two lobes a <= |x| <= b (a = axis_half_width R,
//           b = lobe_outer R), excluding the wall layer (centre within
//           wall_band grain diameters of the cylinder), and the symmetry
//           s = 1 - |c_left - c_right| / (c_left + c_right) of the lobes.
//           > 0: heavy in two symmetric off-axis lobes, light up the centre
//           line ("two eyes"); < 0: heavy on the axis (core or column).
// An index whose inputs are missing (a species absent, an empty region) is 0.
#pragma once

#include <vector>

#include "theory/paper_parameters.h"

namespace drumseg::analysis {

struct SegregationGeometry {
  double drum_radius = theory::kPaperDrumRadius;  // R [m]
  double axis_half_width = 0.2;   // a / R
  double lobe_outer = 0.7;        // b / R
  double wall_band = 1.5;         // in grain diameters
};

struct SegregationIndices {
  double vertical = 0.0;
  double radial = 0.0;
  double eyes = 0.0;
  double eye_symmetry = 0.0;  // s, for reports
};

SegregationIndices segregation_indices(const std::vector<int>& species, const std::vector<double>& x,
                                       const std::vector<double>& z, const std::vector<double>& radius,
                                       const SegregationGeometry& geometry = {});

}  // namespace drumseg::analysis
