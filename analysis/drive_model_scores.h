// Which drive model predicts the roll: each model's sense (its F̄τ/mg over
// the measured φ, ccw +; for Eq. 4 the run's own prediction, with its zero
// band) against the sense of each run's significant roll
// (RunRecord::measured_direction, the estimate the classifier used), by the
// same rule as Eq. 4's verdict (verdict_of). A run counts for a model when
// its roll is significant and the model has a value (a format-2 file has no
// slip, so no slip-weighted drive).
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "run_record.h"

namespace drumseg::analysis {

enum class DriveModel { eq4, measured_load, measured_load_whole_period, slip_weighted };
inline constexpr std::array<DriveModel, 4> kDriveModels{DriveModel::eq4, DriveModel::measured_load,
                                                        DriveModel::measured_load_whole_period,
                                                        DriveModel::slip_weighted};

// "Eq. 4", "measured load", "measured load, whole period", "slip-weighted".
const char* to_string(DriveModel m);
// report.json's key: "eq4", "measured_load", "measured_load_whole_period", "slip_weighted".
const char* key_of(DriveModel m);

// The model's F̄τ/mg in r (NaN when r has none).
double drive_of(const RunRecord& r, DriveModel m);
// The sense of a drive: ccw above 0, cw below, none at 0; no prediction for NaN.
std::optional<theory::Direction> drive_sense(double drive_over_mg);
// The model against r's roll (verdict_of with the model's sense; Eq. 4 with
// r.theory.direction, so that its verdict is r.verdict).
Verdict model_verdict(const RunRecord& r, DriveModel m);

struct DriveModelScore {
  DriveModel model = DriveModel::eq4;
  int judged = 0;   // runs with a significant roll and a value of the model
  int matches = 0;  // of those, the runs where the model's sense is the roll's
};

// One score per model, in kDriveModels order.
std::vector<DriveModelScore> score_drive_models(const std::vector<const RunRecord*>& runs);

// The model other than Eq. 4 with the largest share of matches among the
// runs it was judged on (then the most runs judged), set beside Eq. 4 as the
// alternative; a model judged on no run ranks last. On a tie the first of
// slip-weighted, measured load over the whole period, measured load: the
// order in which the committed runs favour them (data/results/drive_models,
// fig10_poured).
DriveModel best_alternative(const std::vector<DriveModelScore>& scores);

}  // namespace drumseg::analysis
