#include "stroboscopic.h"

#include <stdexcept>
#include <string>

namespace drumseg::analysis {

void validate_stroboscopic(double frequency, const StroboscopicOptions& o, const char* who) {
  if (!(frequency > 0)) throw std::invalid_argument(std::string(who) + ": frequency must be > 0");
  if (!(o.phase_tolerance > 0) || o.history < 1 || !(o.min_elapsed_periods >= 0) || o.period_multiple < 1)
    throw std::invalid_argument(std::string(who) +
                                ": need phase_tolerance > 0, history >= 1, min_elapsed_periods >= 0, "
                                "period_multiple >= 1");
}

}  // namespace drumseg::analysis
