// libFuzzer harness: a drum-description file (--drum FILE,
// io/drum_description.h). Expected outcomes: a description that passes
// validate() and maps a grain at the drum centre to finite drum-frame
// coordinates, or a std::exception.
#include <cmath>
#include <cstdint>
#include <exception>

#include "io/drum_description.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = drumseg::fuzz::write_scratch("drum.ini", data, size);
  using namespace drumseg::io;
  drumseg::fuzz::expect_result_or_error([&] {
    const DrumDescription d = read_drum_file(path);
    validate(d);
    const double t = 0.37;
    const DrumFrameState s = to_drum_frame(d, d.drum_position(t), d.drum_velocity(t), d.centre_x, d.centre_y,
                                           d.centre_z, 0.0, 0.0, 0.0);
    if (!std::isfinite(s.x) || !std::isfinite(s.z) || !std::isfinite(s.vz_lab)) __builtin_trap();
    const double p = d.phase(t);
    if (!(p >= 0.0 && p < 2.0 * M_PI)) __builtin_trap();
  });
  return 0;
}
