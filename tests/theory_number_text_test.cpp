// The one number text and out-of-range message (theory/number_text.h): the
// shortest text that reads back to the same double, and every library's
// range errors written with it (values of more than six digits kept whole;
// they were cut to six by stream and to_string defaults before).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>

#include "theory/buoyancy.h"
#include "theory/geometry.h"
#include "theory/measured_load_drive.h"
#include "theory/number_text.h"

namespace {

using namespace drumseg::theory;

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(nothing thrown)";
}

TEST(NumberText, TheShortestTextThatReadsBack) {
  EXPECT_EQ(number_text(0.3), "0.3");
  EXPECT_EQ(number_text(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(number_text(2.2593612e-05), "2.2593612e-05");
  EXPECT_EQ(number_text(40), "40");
  for (const double v : {1.0 / 3.0, 1e-300, 6.02214076e23, -0.0123456789012345})
    EXPECT_EQ(std::stod(number_text(v)), v) << number_text(v);
}

TEST(NumberText, OneOutOfRangeMessage) {
  EXPECT_EQ(out_of_range_message("gamma", 0.123456789, "(0, 100]"),
            "gamma = 0.123456789 is out of range; allowed: (0, 100]");
  EXPECT_THROW(throw_out_of_range("x", 1, "[2, 3]"), std::invalid_argument);
}

TEST(NumberText, TheoryRangeErrorsKeepEveryDigit) {
  EXPECT_EQ(message_of([] { filling_angle_from_height(0.123456789, 0.05); }),
            "H_f = 0.123456789 is out of range; allowed: [0, 2R] = [0, 0.1]");
  EXPECT_EQ(message_of([] { filled_area_fraction(4.123456789); }),
            "phi = 4.123456789 is out of range; allowed: [-pi, pi]");
  EXPECT_EQ(message_of([] { sphere_volume(-0.0040000001); }),
            "diameter = -0.0040000001 is out of range; allowed: (0, inf) m");
  EXPECT_EQ(message_of([] { eq4_load_map(-2.4000001, 4, 4); }),
            "gamma = -2.4000001 is out of range; allowed: (0, inf)");
}

}  // namespace
