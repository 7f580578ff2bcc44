// The theory-vs-simulation report (`drumseg report`): every run (a drumseg
// HDF5 trajectory or a LAMMPS / LIGGGHTS dump) goes through one streaming
// analysis::analyze pass (run_data.h); runs that are report.json files
// contribute their rows (and Fig. 8b, Fig. 10 points, and the trajectory
// figures they kept); then out_dir gets
//   report.md     tables and text, figures linked from figures/
//   report.html   the same, self-contained (figures as base64 data URIs)
//   report.json   every number of the tables (run_summary.h) and the figure
//                 data (figure_data.h)
//   figures/      figures.h
// Per run: measured Phi, Eq. 4 and the verdict of theory vs simulation
// (analysis/theory_comparison.h, which owns the rule), every Q̄ estimate
// with its blocking scan, the measured wall drive per grain against Eq. 4.
// Magnitudes are reported as measured, not tuned (DESIGN.md "Magnitudes").
//
// Everything is analysed before anything is written, and written beside
// out_dir before any of it moves in (io/staged_directory.h): a failure
// leaves an earlier report whole. Report files already in out_dir are
// replaced, figures of an earlier report that this one does not draw are
// removed, other files stay (whether a non-empty out_dir may be written
// into is the caller's rule). Throws std::invalid_argument for bad input (no run,
// a run that does not exist or is unreadable, out_dir not a directory),
// std::runtime_error otherwise.
#pragma once

#include <string>
#include <vector>

#include "run_data.h"

namespace drumseg::report {

void write_report(const std::vector<std::string>& runs, const std::string& out_dir, const ReportOptions& options);

}  // namespace drumseg::report
