// The verdict rule of theory vs simulation on cases whose answer is known:
// Eq. 4 at phi = pi/2 is (mu Gamma - 1)/2 in closed form, so mu Gamma = 0.672
// (the paper's mu = 0.28, Gamma = 2.4) predicts cw and mu Gamma = 1.2 ccw;
// a significant Q̄ < 0 is ccw convection, Q̄ > 0 cw.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "analysis/theory_comparison.h"

namespace {

using namespace drumseg::analysis;
using namespace drumseg::io;
using drumseg::theory::Direction;
constexpr double kHalfPi = std::numbers::pi / 2;

TEST(TheoryComparison, PredictionAtAQuarterFillAngleIsTheClosedForm) {
  const TheoryPrediction cw = predict_at_filling(kHalfPi, 0.5, 0.28, 2.4, 7900, 2500);
  EXPECT_NEAR(cw.eq4_over_mg, 0.5 * (0.28 * 2.4 - 1), 1e-12);
  ASSERT_TRUE(cw.direction);
  EXPECT_EQ(*cw.direction, Direction::cw);
  // |F/mg| (rho_h + rho_l) / (rho_h - rho_l) = 0.164 x 10400 / 5400.
  EXPECT_NEAR(cw.drive_buoyancy_ratio, 0.3158519, 1e-6);
  const TheoryPrediction ccw = predict_at_filling(kHalfPi, 0.5, 0.5, 2.4, 7900, 2500);
  EXPECT_NEAR(ccw.eq4_over_mg, 0.5 * (0.5 * 2.4 - 1), 1e-12);
  EXPECT_EQ(ccw.direction, Direction::ccw);
  EXPECT_NEAR(ccw.drive_buoyancy_ratio, 0.1925926, 1e-6);  // 0.1 x 10400 / 5400
}

TEST(TheoryComparison, OnTheZeroCrossingTheoryHasNoDirection) {
  // mu Gamma = 1: Eq. 4 at pi/2 vanishes.
  const TheoryPrediction p = predict_at_filling(kHalfPi, 0.5, 0.5, 2.0, 7900, 2500);
  EXPECT_NEAR(p.eq4_over_mg, 0.0, 1e-15);
  EXPECT_EQ(p.direction, Direction::none);
}

TEST(TheoryComparison, NoMeasuredFillingOrNoVibrationIsNoPrediction) {
  for (const auto& p : {predict_at_filling(std::nan(""), 0.5, 0.28, 2.4, 7900, 2500),
                        predict_at_filling(kHalfPi, 0.5, 0.28, 0.0, 7900, 2500)}) {
    EXPECT_FALSE(p.direction);
    EXPECT_TRUE(std::isnan(p.eq4_over_mg));
    EXPECT_TRUE(std::isnan(p.drive_buoyancy_ratio));
  }
}

TEST(TheoryComparison, EqualDensitiesGiveNoRatioButAPrediction) {
  const TheoryPrediction p = predict_at_filling(kHalfPi, 0.5, 0.28, 2.4, 2500, 2500);
  EXPECT_EQ(p.direction, Direction::cw);
  EXPECT_TRUE(std::isnan(p.drive_buoyancy_ratio));
}

TEST(TheoryComparison, AFillAngleBeyondPiIsClampedToAFullDrum) {
  EXPECT_DOUBLE_EQ(eq4_at_filling(4.0, 0.28, 2.4), eq4_at_filling(std::numbers::pi, 0.28, 2.4));
}

TEST(TheoryComparison, MeasuredDirectionIsTheSignOfSignificantConvection) {
  EXPECT_EQ(measured_direction(-2.0, true), Direction::ccw);
  EXPECT_EQ(measured_direction(3.0, true), Direction::cw);
  EXPECT_EQ(measured_direction(-2.0, false), Direction::none);
  EXPECT_EQ(measured_direction(3.0, false), Direction::none);
}

TEST(TheoryComparison, VerdictRulesInOrder) {
  const auto sig = SignificanceClaim::significant;
  EXPECT_EQ(verdict_of(Direction::ccw, Direction::ccw, sig), Verdict::agree);
  EXPECT_EQ(verdict_of(Direction::cw, Direction::cw, sig), Verdict::agree);
  EXPECT_EQ(verdict_of(Direction::ccw, Direction::cw, sig), Verdict::disagree);
  EXPECT_EQ(verdict_of(Direction::cw, Direction::ccw, sig), Verdict::disagree);
  // A window too short wins over everything: no claim either way.
  EXPECT_EQ(verdict_of(Direction::cw, Direction::cw, SignificanceClaim::window_too_short), Verdict::window_too_short);
  EXPECT_EQ(verdict_of(std::nullopt, Direction::none, SignificanceClaim::window_too_short),
            Verdict::window_too_short);
  // No convection is said before what theory says.
  EXPECT_EQ(verdict_of(Direction::none, Direction::none, SignificanceClaim::not_significant),
            Verdict::no_convection_measured);
  EXPECT_EQ(verdict_of(std::nullopt, Direction::none, SignificanceClaim::not_significant),
            Verdict::no_convection_measured);
  EXPECT_EQ(verdict_of(Direction::none, Direction::cw, sig), Verdict::theory_no_drive);
  EXPECT_EQ(verdict_of(std::nullopt, Direction::ccw, sig), Verdict::no_measured_filling);
}

TEST(TheoryComparison, VerdictAndDirectionWordsReadBack) {
  for (const Verdict v : {Verdict::agree, Verdict::disagree, Verdict::window_too_short,
                          Verdict::no_convection_measured, Verdict::theory_no_drive, Verdict::no_measured_filling})
    EXPECT_EQ(verdict_from_string(to_string(v)), v);
  EXPECT_THROW(verdict_from_string("maybe"), std::invalid_argument);
  for (const std::optional<Direction> d : {std::optional<Direction>{}, std::optional{Direction::ccw},
                                           std::optional{Direction::cw}, std::optional{Direction::none}})
    EXPECT_EQ(direction_from_text(direction_text(d)), d);
  EXPECT_EQ(direction_text(std::nullopt), "n/a");
  EXPECT_THROW(direction_from_text("up"), std::invalid_argument);
}

}  // namespace
