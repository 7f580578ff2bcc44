// Layering across the gap: how sharply the grain centres of one frame stack
// in planes parallel to the end plates.
//
// The centres with margin <= y < T_c - margin (away from the plates, whose
// own first layer is sharp in any packing) are counted in n bins of y,
// n = round((T_c - 2 margin) / bin_width), each (T_c - 2 margin) / n wide
// (52 bins of 0.25 mm by default). The contrast is std / mean of the n
// counts (the population std, over the n bins). Measured on drum beds:
// ~0.75 for a random pour, > 1.4 for the sharp layers of a crystal. For M
// centres placed at random the counts are multinomial and the contrast is
// noise alone, E[contrast^2] = (n - 1) / M (0.16 for M = 2000, n = 52).
// For centres on k planes that fall in k distinct bins with equal counts
// it is sqrt(n / k - 1).
//
// Lengths in m.
#pragma once

#include <vector>

namespace drumseg::analysis {

struct GapLayeringOptions {
  double margin = 3.5e-3;     // [m] from each plate
  double bin_width = 0.25e-3; // [m]
};

// Throws std::invalid_argument naming the option when margin < 0 or
// bin_width <= 0.
void validate(const GapLayeringOptions& options);

// Number of bins of the profile; 0 when the span T_c - 2 margin is shorter
// than one bin (a drum too thin for the margins). Validates the options.
int gap_layering_bins(double thickness, const GapLayeringOptions& options = {});

// The contrast of the y profile of the centres (drum frame, 0 <= y <= T_c);
// NaN when no centre lies in the span or the span holds no bin.
double gap_layering_contrast(const std::vector<double>& y, double thickness, const GapLayeringOptions& options = {});

}  // namespace drumseg::analysis
