// Which drive model predicts the roll (analysis/drive_model_scores.h), on
// hand-made run records whose rolls and drives are known: each model is
// judged only where the roll is significant and the model has a value.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/drive_model_scores.h"

namespace {

using namespace drumseg::analysis;
using drumseg::theory::Direction;

// A run whose used estimate (the transport) has this claim and sense, and
// these drives over m g (eq4, measured load, whole period, slip-weighted).
RunRecord run(SignificanceClaim claim, Direction roll, double eq4, double load, double whole, double slip) {
  RunRecord r;
  FlowEntry e;
  e.estimator = FlowEstimator::transport;
  e.claim = claim;
  e.estimate.q_bar.value = roll == Direction::cw ? 100.0 : roll == Direction::ccw ? -100.0 : 0.0;
  r.flow = {e};
  r.flow_used = FlowEstimator::transport;
  r.measured_direction = roll;
  r.theory.eq4_over_mg = eq4;
  r.theory.direction = drive_sense(eq4);
  r.drive_models = RunRecord::DriveModels{eq4, load, whole, slip};
  return r;
}

const double kNone = std::nan("");

TEST(DriveModelScores, EachModelCountsTheSignificantRollsItHasAValueFor) {
  const auto sig = SignificanceClaim::significant;
  const std::vector<RunRecord> runs{
      run(sig, Direction::cw, -0.31, 7.8, 6.9, -0.25),   // cw roll: Eq. 4 and slip right
      run(sig, Direction::ccw, -0.16, 7.4, 6.1, 1.3),    // ccw roll: both loads and slip right
      run(sig, Direction::cw, -0.30, 5.4, 4.9, kNone),   // an older file: no slip
      run(SignificanceClaim::not_significant, Direction::none, -0.2, 5.0, 4.0, 0.5),
      run(SignificanceClaim::window_too_short, Direction::none, -0.2, 5.0, 4.0, -0.5),
  };
  std::vector<const RunRecord*> refs;
  for (const auto& r : runs) refs.push_back(&r);
  const std::vector<DriveModelScore> s = score_drive_models(refs);
  ASSERT_EQ(s.size(), 4u);
  EXPECT_EQ(s[0].model, DriveModel::eq4);
  EXPECT_EQ(s[0].judged, 3);
  EXPECT_EQ(s[0].matches, 2);
  EXPECT_EQ(s[1].judged, 3);
  EXPECT_EQ(s[1].matches, 1);
  EXPECT_EQ(s[2].matches, 1);
  EXPECT_EQ(s[3].model, DriveModel::slip_weighted);
  EXPECT_EQ(s[3].judged, 2);
  EXPECT_EQ(s[3].matches, 2);
  EXPECT_EQ(best_alternative(s), DriveModel::slip_weighted);

  EXPECT_EQ(model_verdict(runs[1], DriveModel::eq4), Verdict::disagree);
  EXPECT_EQ(model_verdict(runs[1], DriveModel::slip_weighted), Verdict::agree);
  EXPECT_EQ(model_verdict(runs[2], DriveModel::slip_weighted), Verdict::no_measured_filling);
  EXPECT_EQ(model_verdict(runs[4], DriveModel::slip_weighted), Verdict::window_too_short);
}

TEST(DriveModelScores, TheAlternativeIsTheOtherModelWithMostMatchesAndSlipOnATie) {
  std::vector<DriveModelScore> s{{DriveModel::eq4, 9, 9},
                                 {DriveModel::measured_load, 4, 3},
                                 {DriveModel::measured_load_whole_period, 4, 1},
                                 {DriveModel::slip_weighted, 4, 2}};
  EXPECT_EQ(best_alternative(s), DriveModel::measured_load) << "Eq. 4 is never its own alternative";
  s[3].matches = 3;
  EXPECT_EQ(best_alternative(s), DriveModel::slip_weighted);
  s[2].matches = 4;
  EXPECT_EQ(best_alternative(s), DriveModel::measured_load_whole_period);
  for (auto& x : s) x.matches = x.judged = 0;
  EXPECT_EQ(best_alternative(s), DriveModel::slip_weighted);
  // By share, not count: 2 of 2 beats 3 of 4; judged on no run ranks last.
  s = {{DriveModel::eq4, 4, 4}, {DriveModel::measured_load, 4, 3}, {DriveModel::measured_load_whole_period, 0, 0},
       {DriveModel::slip_weighted, 2, 2}};
  EXPECT_EQ(best_alternative(s), DriveModel::slip_weighted);
  s[3] = {DriveModel::slip_weighted, 0, 0};
  EXPECT_EQ(best_alternative(s), DriveModel::measured_load) << "older files: no slip anywhere";
}

// Eq. 4 is judged by the run's own prediction: inside its zero band (or with
// no prediction) it predicts nothing, whatever the sign of the number.
TEST(DriveModelScores, Eq4IsJudgedByTheRunsOwnPrediction) {
  RunRecord r = run(SignificanceClaim::significant, Direction::cw, -1e-12, 5.0, 4.0, -0.3);
  r.theory.direction = Direction::none;
  EXPECT_EQ(model_verdict(r, DriveModel::eq4), Verdict::theory_no_drive);
  r.theory.direction.reset();
  EXPECT_EQ(model_verdict(r, DriveModel::eq4), Verdict::no_measured_filling);
  EXPECT_EQ(score_drive_models({&r})[0].judged, 0);
}

TEST(DriveModelScores, TheSenseOfADrive) {
  EXPECT_EQ(drive_sense(0.2), Direction::ccw);
  EXPECT_EQ(drive_sense(-1e-9), Direction::cw);
  EXPECT_EQ(drive_sense(0.0), Direction::none);
  EXPECT_FALSE(drive_sense(kNone).has_value());
  RunRecord older;  // an older report.json: Eq. 4 from the theory record, nothing else
  older.theory.eq4_over_mg = -0.3;
  EXPECT_EQ(drive_of(older, DriveModel::eq4), -0.3);
  EXPECT_TRUE(std::isnan(drive_of(older, DriveModel::slip_weighted)));
}

}  // namespace
