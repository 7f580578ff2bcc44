// Plausibility of one frame read from a file: every grain inside the drum
// (the circle of radius R about (0, R) in the x-z plane, 0 <= y <= T_c)
// up to a margin, and every speed below a bound no granular flow reaches.
// Readers call it so that absurd but finite values (a corrupt file, a wrong
// --drum description) stop with an error naming the frame and the grain
// instead of reaching the measures as inf or NaN.
#pragma once

#include <string>

#include "frame.h"

namespace drumseg::io {

// Faster than sound in steel (~6 km/s): no grain of a vibrated bed moves so.
inline constexpr double kMaxGrainSpeed = 1e4;  // [m/s]
// Grains may sit this many of their largest diameters outside the drum
// (loose tolerance for a drum description that is slightly off).
inline constexpr double kOutsideMarginDiameters = 5.0;

// "" when the frame is plausible, else what is wrong with its first bad
// grain, naming its id (from `grains`): "atom id 7 at (x, y, z) = (...) m
// is outside the drum (...)" or "... speed ... m/s exceeds ...".
std::string implausible_grain(const Frame& frame, const GrainTable& grains, const DrumDescription& drum);

}  // namespace drumseg::io
