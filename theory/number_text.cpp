#include "theory/number_text.h"

#include <charconv>

namespace drumseg::theory {

std::string number_text(double v) {
  char buf[64];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

std::string out_of_range_message(const std::string& key, double value, const std::string& allowed) {
  return key + " = " + number_text(value) + " is out of range; allowed: " + allowed;
}

void throw_out_of_range(const std::string& key, double value, const std::string& allowed) {
  throw std::invalid_argument(out_of_range_message(key, value, allowed));
}

}  // namespace drumseg::theory
