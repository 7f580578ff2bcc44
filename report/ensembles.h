// The report's ensembles: the runs at one paper case (RunSummary::paper_case)
// on one model of the bed (the same keys of kModelKeys: fill, sizes,
// contact model, friction, restitution, materials, dt), two runs or more,
// taken as independent pours of one configuration (analysis/ensemble.h):
// per ensemble the share of each structure and each roll sense with its 95 %
// Wilson interval, how often the paper's structure and roll come out, Q̄
// (the estimate each label used) as the mean over the runs with the
// between-run standard error beside the within-run one, and I_x.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "analysis/ensemble.h"
#include "analysis/paper_cases.h"
#include "document.h"
#include "run_summary.h"

namespace drumseg::report {

// The simulation keys whose values must agree within an ensemble.
extern const std::vector<std::string> kModelKeys;

struct CaseEnsemble {
  const analysis::PaperCase* paper = nullptr;
  std::vector<const RunSummary*> runs;
  analysis::Ensemble summary;
  analysis::Proportion paper_structure, paper_roll, paper_both;  // runs as the paper, of all
  std::string model;  // the kModelKeys values that set this ensemble apart ("" when its case has one)
};

// In the order A-D, then by first appearance; `runs` must outlive the result.
std::vector<CaseEnsemble> case_ensembles(const std::vector<RunSummary>& runs);

// The paper's structure (classify.h's structure_of labels) of its pattern:
// ccw-two-eye and cw-two-eye -> two-eye.
std::string paper_structure(const analysis::PaperCase& c);

// Nothing when there is no ensemble.
void ensembles_section(Document& doc, const std::vector<CaseEnsemble>& ensembles);
nlohmann::ordered_json ensembles_json(const std::vector<CaseEnsemble>& ensembles);

}  // namespace drumseg::report
