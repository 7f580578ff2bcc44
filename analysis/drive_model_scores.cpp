#include "drive_model_scores.h"

#include <cmath>

namespace drumseg::analysis {

const char* to_string(DriveModel m) {
  switch (m) {
    case DriveModel::eq4: return "Eq. 4";
    case DriveModel::measured_load: return "measured load";
    case DriveModel::measured_load_whole_period: return "measured load, whole period";
    case DriveModel::slip_weighted: return "slip-weighted";
  }
  return "";
}

const char* key_of(DriveModel m) {
  switch (m) {
    case DriveModel::eq4: return "eq4";
    case DriveModel::measured_load: return "measured_load";
    case DriveModel::measured_load_whole_period: return "measured_load_whole_period";
    case DriveModel::slip_weighted: return "slip_weighted";
  }
  return "";
}

double drive_of(const RunRecord& r, DriveModel m) {
  if (m == DriveModel::eq4 && !r.drive_models) return r.theory.eq4_over_mg;
  if (!r.drive_models) return std::nan("");
  switch (m) {
    case DriveModel::eq4: return r.drive_models->eq4;
    case DriveModel::measured_load: return r.drive_models->measured_load;
    case DriveModel::measured_load_whole_period: return r.drive_models->measured_load_whole_period;
    case DriveModel::slip_weighted: return r.drive_models->slip_weighted;
  }
  return std::nan("");
}

std::optional<theory::Direction> drive_sense(double drive_over_mg) {
  if (!std::isfinite(drive_over_mg)) return std::nullopt;
  if (drive_over_mg > 0) return theory::Direction::ccw;
  if (drive_over_mg < 0) return theory::Direction::cw;
  return theory::Direction::none;
}

Verdict model_verdict(const RunRecord& r, DriveModel m) {
  // Eq. 4 keeps the prediction analyze() made (its zero band, no gamma).
  const std::optional<theory::Direction> sense =
      m == DriveModel::eq4 ? r.theory.direction : drive_sense(drive_of(r, m));
  return verdict_of(sense, r.measured_direction, r.used_flow().claim);
}

std::vector<DriveModelScore> score_drive_models(const std::vector<const RunRecord*>& runs) {
  std::vector<DriveModelScore> scores;
  for (const DriveModel m : kDriveModels) {
    DriveModelScore s{m};
    for (const RunRecord* r : runs) {
      const Verdict v = model_verdict(*r, m);
      if (v != Verdict::agree && v != Verdict::disagree) continue;
      ++s.judged;
      if (v == Verdict::agree) ++s.matches;
    }
    scores.push_back(s);
  }
  return scores;
}

DriveModel best_alternative(const std::vector<DriveModelScore>& scores) {
  // By share of matches, then by runs judged; a model that judged nothing
  // never beats one that did.
  auto better = [](const DriveModelScore& a, const DriveModelScore& b) {
    if ((a.judged > 0) != (b.judged > 0)) return a.judged > 0;
    const long lhs = static_cast<long>(a.matches) * b.judged, rhs = static_cast<long>(b.matches) * a.judged;
    if (lhs != rhs) return lhs > rhs;
    return a.judged > b.judged;
  };
  const DriveModelScore* best = nullptr;
  for (const DriveModel m :
       {DriveModel::slip_weighted, DriveModel::measured_load_whole_period, DriveModel::measured_load})
    for (const DriveModelScore& s : scores)
      if (s.model == m && (!best || better(s, *best))) best = &s;
  return best ? best->model : DriveModel::slip_weighted;
}

}  // namespace drumseg::analysis
