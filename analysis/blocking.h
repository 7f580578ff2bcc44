// Standard error of the mean of a correlated time series by blocking
// (H. Flyvbjerg and H. G. Petersen, J. Chem. Phys. 91, 461 (1989)).
//
// Level 0 is the series itself (n_0 = n samples); level k+1 averages
// consecutive pairs of level k's values (an odd last value is dropped), so a
// block of level k holds L_k = 2^k samples and n_k ~ n / 2^k blocks. At each
// level with n_k >= 2 values x_i:
//   e_k  = sqrt(s_k² / n_k),  s_k² = sum (x_i - x̄)² / (n_k - 1),
//   δe_k = e_k / sqrt(2 (n_k - 1))   (the standard error of e_k itself).
// e_k rises with k while the blocks are shorter than the correlation time
// (neighbouring blocks share noise) and levels off once they are
// independent. Rule: the error is e_k at the first level k with
// n_k >= min_blocks at which the error stops rising within its uncertainty,
// e_{k+1} - e_k <= δe_k. With no such level the window is too short: the
// error has not levelled off while at least min_blocks blocks remain; the
// error given is then the largest e_k over the levels with
// n_k >= min_blocks (e_0 if none), a lower bound, and no significance claim
// may rest on it (significance.h).
//
// min_blocks = 10 by default, i.e. ~5 independent blocks: a short window
// reaches a false plateau early (the sample variance itself misses the slow
// part), and the scan still needs a level beyond the plateau to see it.
// On AR(1) series (x_{t+1} = a x_t + noise) 200 seeds each flagged
// 97 % of windows holding 1.5 independent samples (a = 0.99, n = 300),
// 91 % at 3, 52 % at 16, 26 % at 32 and 1 % at 160; white noise of 20
// samples 1 % (checked with a numpy copy of this rule).
//
// The rule assumes that the error rises with the block length (positive
// correlations). A deterministic oscillation faster than a block (the
// drum's bounce in frames written at a few phases) makes e_k fall instead,
// and the scan would stop at level 0 with the oscillation's spread as the
// error. Such a series is first averaged over base_block samples spanning a
// whole number of oscillation periods (an incomplete last base block is
// dropped); the scan starts from those means.
//
// Effective number of independent samples: n_eff = n_0 e_0² / se², n_0 the
// number of (base-block) values of level 0 (= n_0 for white noise,
// ~ n_0 / (2 τ_int) for a correlated series; n_0 for a constant series).
#pragma once

#include <limits>
#include <vector>

#include "estimate.h"

namespace drumseg::analysis {

struct BlockingLevel {
  long block_length = 0;  // samples per block, 2^k
  long blocks = 0;        // n_k
  double std_error = 0;   // e_k
  double uncertainty = 0; // δe_k
};

// The levels of the scan, level 0 first, up to the last with n_k >= 2.
std::vector<BlockingLevel> blocking_levels(const std::vector<double>& series);

struct BlockingOptions {
  int min_blocks = 10;
  int base_block = 1;  // samples averaged before the scan (see above)
  // Time between samples [s]; NaN: unknown (block_time stays NaN).
  double spacing = std::numeric_limits<double>::quiet_NaN();
};

struct BlockingError {
  double mean = std::numeric_limits<double>::quiet_NaN();
  double std_error = std::numeric_limits<double>::infinity();  // +inf below 2 samples
  long samples = 0;
  long block_length = 0;  // samples per block at the level used, base_block 2^k (0: fewer than 2 values)
  double block_time = std::numeric_limits<double>::quiet_NaN();  // block_length * spacing [s]
  long blocks = 0;                 // blocks at that level
  double effective_samples = 0;    // n_eff
  bool window_too_short = true;
};

// Throws std::invalid_argument for min_blocks < 2, base_block < 1 or a
// spacing <= 0.
BlockingError blocking_error(const std::vector<double>& series, const BlockingOptions& options = {});

// `value` with the scan's error and its fields.
inline Estimate with_error(double value, const BlockingError& b) {
  return {value, b.std_error, b.block_time, b.effective_samples, b.window_too_short};
}

}  // namespace drumseg::analysis
