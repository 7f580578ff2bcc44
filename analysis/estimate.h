// A measured value with its standard error: the one shape of every flow
// rate and drive result. Where a blocking scan gave the error
// (blocking.h): the block length at its plateau in seconds, the
// independent samples, and whether it found no plateau with enough blocks
// (no significance claim then). NaN value: not measured; an infinite error:
// no error could be given.
#pragma once

#include <limits>

namespace drumseg::analysis {

struct Estimate {
  double value = std::numeric_limits<double>::quiet_NaN();
  double std_error = std::numeric_limits<double>::infinity();
  double block_time = std::numeric_limits<double>::quiet_NaN();  // [s]
  double effective_samples = 0.0;
  bool window_too_short = false;
};

}  // namespace drumseg::analysis
