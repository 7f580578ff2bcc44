#include "frame_check.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace drumseg::io {

std::string implausible_grain(const Frame& fr, const GrainTable& grains, const DrumDescription& drum) {
  double r_max = 0.5 * drum.grain_diameter;
  for (const double r : grains.radius)
    if (std::isfinite(r)) r_max = std::max(r_max, r);
  const double margin = kOutsideMarginDiameters * 2.0 * r_max;
  const double R = drum.radius, ring = (R + margin) * (R + margin);
  for (size_t i = 0; i < fr.size(); ++i) {
    const double dx = fr.x[i], dz = fr.z[i] - R;
    // Written so that NaN fails too.
    const bool inside = dx * dx + dz * dz <= ring && fr.y[i] >= -margin && fr.y[i] <= drum.thickness + margin;
    const double speed = std::hypot(fr.vx[i], fr.vy[i], fr.vz[i]);  // no overflow of the squares
    const bool slow = speed <= kMaxGrainSpeed && std::abs(fr.vz_lab[i]) <= kMaxGrainSpeed;
    if (inside && slow) continue;
    std::ostringstream s;
    s.precision(6);
    s << "atom id " << (i < grains.id.size() ? grains.id[i] : static_cast<long>(i));
    if (!inside)
      s << " at (x, y, z) = (" << fr.x[i] << ", " << fr.y[i] << ", " << fr.z[i]
        << ") m in the drum frame is outside the drum (R = " << R << " m, T_c = " << drum.thickness
        << " m) by more than " << kOutsideMarginDiameters << " grain diameters (check the file or the drum description)";
    else
      s << " has speed " << speed << " m/s (v_z,lab = " << fr.vz_lab[i] << " m/s), above "
        << kMaxGrainSpeed << " m/s";
    return s.str();
  }
  return "";
}

}  // namespace drumseg::io
