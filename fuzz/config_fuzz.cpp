// libFuzzer harness: an INI file given to --config with the simulation's
// keys (app/cli.h parse_command over sim/config.h sim_options). Expected
// outcomes: a config that passes validate() and survives the round trip
// through to_key_values / from_key_values unchanged, or a std::exception.
#include <cstdint>
#include <exception>

#include "app/cli.h"
#include "fuzz_input.h"
#include "sim/config.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = drumseg::fuzz::write_scratch("config.ini", data, size);
  drumseg::fuzz::expect_result_or_error([&] {
    drumseg::sim::SimConfig c;
    const auto options = drumseg::sim::sim_options(c);
    const auto parsed = drumseg::app::parse_command({"--config", path}, options);
    drumseg::sim::finish_options(c, parsed.vm);
    drumseg::sim::validate(c);
    const auto kv = drumseg::sim::to_key_values(c);
    if (drumseg::sim::to_key_values(drumseg::sim::from_key_values(kv)) != kv) __builtin_trap();
  });
  return 0;
}
