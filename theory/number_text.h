// The one number text and the one out-of-range message of every library
// (theory sits below them all): the shortest decimal that reads back to the
// same double (0.3, not 0.29999999999999999), used in messages, config keys
// and LAMMPS decks, and "KEY = VALUE is out of range; allowed: RANGE".
#pragma once

#include <stdexcept>
#include <string>

namespace drumseg::theory {

std::string number_text(double v);

// "KEY = VALUE is out of range; allowed: ALLOWED", VALUE by number_text.
std::string out_of_range_message(const std::string& key, double value, const std::string& allowed);

// Throws std::invalid_argument(out_of_range_message(key, value, allowed)).
[[noreturn]] void throw_out_of_range(const std::string& key, double value, const std::string& allowed);

}  // namespace drumseg::theory
