#include "qbar_curves.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "text.h"
#include "theory/wall_drive.h"

namespace drumseg::report {

std::vector<MuGroup> groups_by_mu(const std::vector<RunSummary>& runs) {
  std::vector<MuGroup> groups;
  for (const auto& r : runs) {
    auto it = std::find_if(groups.begin(), groups.end(), [&](const MuGroup& g) { return mu_key(g.mu) == mu_key(r.drum.mu); });
    if (it == groups.end()) {
      groups.push_back({r.drum.mu, r.drum.gamma, {}});
      it = groups.end() - 1;
    }
    it->runs.push_back(&r);
  }
  for (auto& g : groups)
    std::stable_sort(g.runs.begin(), g.runs.end(), [](const RunSummary* a, const RunSummary* b) {
      const double pa = std::isfinite(a->filling.Phi) ? a->filling.Phi : a->filling.nominal_Phi;
      const double pb = std::isfinite(b->filling.Phi) ? b->filling.Phi : b->filling.nominal_Phi;
      return pa < pb;
    });
  std::sort(groups.begin(), groups.end(), [](const MuGroup& a, const MuGroup& b) { return a.mu < b.mu; });
  return groups;
}

double plotted_Phi(const RunSummary& r) { return std::isfinite(r.filling.Phi) ? r.filling.Phi : r.filling.nominal_Phi; }


std::vector<plots::QbarCurve> qbar_curves(const std::vector<RunSummary>& runs, std::optional<analysis::FlowEstimator> estimate) {
  std::vector<plots::QbarCurve> curves;
  for (const auto& g : groups_by_mu(runs)) {
    plots::QbarCurve c;
    c.mu = g.mu;
    for (const RunSummary* r : g.runs) {
      const double Phi = plotted_Phi(*r);
      const analysis::FlowEntry* e = estimate ? r->flow_entry(*estimate) : &r->used_flow();
      if (!e) continue;
      const double q = e->estimate.q_bar.value, se = e->estimate.q_bar.std_error;
      if (!std::isfinite(Phi) || !std::isfinite(q)) continue;
      c.points.push_back({std::clamp(Phi, 0.0, 1.0), q, std::isfinite(se) ? se : 0.0});
    }
    if (g.gamma > 0) c.theory_zero_crossings_Phi = theory::zero_crossing_fractions(g.mu, g.gamma);
    if (!c.points.empty()) curves.push_back(std::move(c));
  }
  return curves;
}

std::vector<plots::QbarPanel> qbar_panels(const std::vector<RunSummary>& runs) {
  std::vector<plots::QbarPanel> panels;
  for (const auto& [kind, title] :
       {std::pair<analysis::FlowEstimator, const char*>{analysis::FlowEstimator::transport, "transport: the grains' drift (the roll)"},
        {analysis::FlowEstimator::eulerian_lab, "eulerian-lab: fixed boxes, lab v_z (the paper's Eq. 6)"}}) {
    auto curves = qbar_curves(runs, kind);
    if (!curves.empty()) panels.push_back({title, std::move(curves)});
  }
  if (panels.empty()) {
    auto curves = qbar_curves(runs);
    if (!curves.empty()) panels.push_back({"", std::move(curves)});
  }
  return panels;
}

std::vector<std::pair<std::string, double>> qbar_letters(const std::vector<RunSummary>& runs) {
  std::vector<std::pair<std::string, double>> out;
  std::set<std::string> seen;
  for (const auto& r : runs) {
    if (r.paper_case.empty() || !std::isfinite(plotted_Phi(r)) || seen.count(r.paper_case)) continue;
    seen.insert(r.paper_case);
    out.emplace_back(r.paper_case, std::clamp(plotted_Phi(r), 0.0, 1.0));
  }
  return out;
}


}  // namespace drumseg::report
