// Fig. 10's data from the runs' summaries: runs grouped by mu (groups by
// ascending mu, runs by Phi: the measured one, else the nominal one), one
// Q̄(Phi) curve per group with the theory's zero crossings at its Gamma.
#pragma once

#include <optional>

#include <string>
#include <utility>
#include <vector>

#include "plots/fig10.h"
#include "run_summary.h"

namespace drumseg::report {

struct MuGroup {
  double mu, gamma;                     // gamma: of the group's first run
  std::vector<const RunSummary*> runs;  // by plotted_Phi, stable
};
std::vector<MuGroup> groups_by_mu(const std::vector<RunSummary>& runs);
// The measured Phi when finite, else the nominal one.
double plotted_Phi(const RunSummary& r);

// Fig. 10's curves of the Q̄ the labels used, or of the named estimate (runs
// without it are left out), and its letters (runs at a paper case).
std::vector<plots::QbarCurve> qbar_curves(const std::vector<RunSummary>& runs,
                                          std::optional<analysis::FlowEstimator> estimate = std::nullopt);
std::vector<std::pair<std::string, double>> qbar_letters(const std::vector<RunSummary>& runs);
// Fig. 10's panels: the transport and the paper's Eq. 6 (eulerian-lab) side
// by side; a panel no run has is left out (an older report.json has no
// eulerian-lab), and with neither, the Q̄ the labels used.
std::vector<plots::QbarPanel> qbar_panels(const std::vector<RunSummary>& runs);

}  // namespace drumseg::report
