#include "run_record.h"

namespace drumseg::analysis {

void judge(FlowEntry& e, const std::optional<theory::Direction>& theory) {
  e.direction = measured_direction(e.estimate.q_bar.value, e.claim == SignificanceClaim::significant);
  e.verdict = verdict_of(theory, e.direction, e.claim);
}

const FlowEntry* RunRecord::flow_entry(FlowEstimator estimator) const {
  for (const FlowEntry& e : flow)
    if (e.estimator == estimator) return &e;
  return nullptr;
}

const FlowEntry& RunRecord::used_flow() const {
  static const FlowEntry none;  // a transport entry
  const FlowEntry* e = flow_entry(flow_used);
  return e ? *e : none;
}

void RunRecord::judge_flow() {
  for (FlowEntry& e : flow) judge(e, theory.direction);
}

}  // namespace drumseg::analysis
