// summary.json and `drumseg classify --json`: an analysis's result as the
// JSON objects the commands and the Python module print.
#pragma once

#include <nlohmann/json.hpp>

#include "analysis/analyze.h"

namespace drumseg::analysis {

// summary.json content: record() (json_fields.h) and steady_state {found,
// time, detector_window_s, worst_drift}, thresholds, wall_map {source,
// rows, samples, periods, theta_bins, phase_bins} and, when the file has
// both measures of the drive per wall grain, the one not used as
// wall_drive_per_grain_check.
nlohmann::ordered_json to_json(const AnalysisResult& r);

// The object `drumseg classify --json` prints for one file: the label and its
// deciding numbers, as summary.json names them (file, filling, pattern, reason,
// Qbar, Qbar_std_error, Qbar_estimator, Qbar_source, Qbar_claim,
// Qbar_block_time_s, Qbar_effective_samples, Qbar_volume_flux, Qbar_box_mean
// (each with _std_error), convection, column_speed_m_s,
// indices, bed_structure, theory, measured_direction, verdict, flow,
// flow_field, time_s and, when measured, wall_drive_per_grain and
// wall_drive {measured_load, slip}).
nlohmann::ordered_json classification_json(const AnalysisResult& r);

}  // namespace drumseg::analysis
