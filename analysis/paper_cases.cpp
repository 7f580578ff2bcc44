#include "paper_cases.h"

#include <cmath>

namespace drumseg::analysis {

const std::vector<PaperCase>& paper_cases() {
  using theory::Direction;
  static const std::vector<PaperCase> cases = {
      {'A', 0.48, 600, 600, Pattern::bne, Direction::none, 0.6242, 30.0},
      {'B', 0.73, 850, 850, Pattern::ccw_two_eye, Direction::ccw, -4.4215, 105.0},
      {'C', 0.87, 1100, 1100, Pattern::dumpling, Direction::none, 2.3449, 130.0},
      {'D', 0.95, 1200, 1200, Pattern::cw_two_eye, Direction::cw, 16.6718, 130.0},
  };
  return cases;
}

const PaperCase* paper_case_near(double nominal_Phi) {
  for (const auto& c : paper_cases())
    if (std::abs(c.Phi - nominal_Phi) <= kPaperCaseTolerance) return &c;
  return nullptr;
}

PaperMatch paper_match(const PaperCase& c, Pattern label, theory::Direction measured) {
  return {label == c.pattern, measured == c.convection};
}

}  // namespace drumseg::analysis
