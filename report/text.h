// Number and word formatting shared by the report's sections: fixed and
// significant digits ("n/a" for NaN, "inf"/"-inf"), signs, UTC times, and
// the words of a direction, a Q̄ and its error scan.
#pragma once

#include <optional>
#include <string>

#include "analysis/flow_rate.h"
#include "theory/wall_drive.h"

namespace drumseg::report {

struct RunSummary;

std::string num(double v, int digits = 4);         // fixed digits after the point
std::string sig(double v, int digits = 4);         // significant digits
std::string signed_num(double v, int digits = 4);  // num with a leading + for v >= 0
std::string now_iso();                             // "YYYY-MM-DD HH:MM:SS UTC"
std::string file_date(const std::string& path);    // its modification time, or ""

// "counterclockwise (ccw)", "clockwise (cw)", "none", "n/a".
std::string direction_words(const std::optional<theory::Direction>& d);
// "v ± se": v to 4 significant digits, se to 2.
std::string estimate_text(const analysis::Estimate& e);
// "Q̄ ± se s⁻¹" of the estimate the label used.
std::string qbar_text(const RunSummary& r);
// The drive models' totals (RunRecord::drive_models), each marked by
// whether its sense is the significant roll's; "n/a" for an older report.json.
std::string drive_models_text(const RunSummary& r);
// Q̄ in the paper's units (analysis/flow_units.h): both readings with their errors, "n/a" where not measured.
std::string paper_units_text(const analysis::FlowRateEstimate& e);
// An error's scan in words: "blocks of 3.2 s, 14 independent samples".
std::string scan_text(double block_time, double effective_samples);
// A run's name from its path: the file name without .gz, .h5, .hdf5, .dump,
// .lammpstrj, .txt.
std::string stem_of(const std::string& path);
// Runs of one mu are grouped by this key (6 significant digits).
std::string mu_key(double mu);

}  // namespace drumseg::report
