#include "ensembles.h"

#include <algorithm>
#include <cmath>

#include "analysis/classify.h"
#include "json_numbers.h"
#include "text.h"

namespace drumseg::report {

const std::vector<std::string> kModelKeys = {
    "fill.method",          "light.diameter",           "heavy.diameter",          "light.diameter_spread",
    "heavy.diameter_spread", "light.youngs",            "heavy.youngs",            "wall.youngs",
    "contact.tangential",   "contact.friction",         "contact.wall_friction",   "contact.plate_friction",
    "contact.restitution",  "contact.wall_restitution", "contact.plate_restitution", "contact.rolling_friction",
    "vibration.gamma",      "vibration.frequency",      "run.dt"};

std::string paper_structure(const analysis::PaperCase& c) { return to_string(analysis::structure_of(c.pattern)); }

namespace {

std::string model_of(const RunSummary& r) {
  std::string m;
  for (const std::string& k : kModelKeys) {
    const auto it = r.parameters.find(k);
    if (it != r.parameters.end()) m += (m.empty() ? "" : ", ") + k + " = " + it->second;
  }
  return m;
}

analysis::EnsembleMember member_of(const RunSummary& r) {
  analysis::EnsembleMember m;
  m.structure = to_string(r.classification.structure.label);
  m.roll = r.classification.roll.counted();
  const analysis::FlowRateEstimate& used = r.used_flow().estimate;
  m.q_bar = used.q_bar;
  m.q_volume_flux = used.volume_flux;
  m.q_box_mean = used.box_mean;
  m.lateral.value = r.structure ? r.structure->lateral_segregation_index.mean : NAN;
  m.lateral.std_error = r.structure ? r.structure->lateral_segregation_index.std_error : NAN;
  return m;
}

std::string between_text(const analysis::BetweenRuns& b) {
  return b.runs > 0 ? sig(b.mean, 3) + " ± " + sig(b.std_error, 2) : std::string("n/a");
}

std::string share_text(const analysis::Proportion& p) {
  return std::to_string(p.count) + "/" + std::to_string(p.total) + " [" + num(p.low, 2) + ", " + num(p.high, 2) + "]";
}

std::string shares_text(const std::vector<analysis::LabelShare>& shares) {
  std::string t;
  for (const auto& s : shares)
    if (s.share.count > 0) t += (t.empty() ? "" : "; ") + s.label + " " + share_text(s.share);
  return t;
}

}  // namespace

std::vector<CaseEnsemble> case_ensembles(const std::vector<RunSummary>& runs) {
  std::vector<CaseEnsemble> out;
  for (const analysis::PaperCase& c : analysis::paper_cases()) {
    std::vector<std::pair<std::string, std::vector<const RunSummary*>>> groups;  // by model, in order
    for (const RunSummary& r : runs) {
      if (analysis::paper_case_near(r.filling.nominal_Phi) != &c) continue;
      const std::string m = model_of(r);
      auto it = std::find_if(groups.begin(), groups.end(), [&](const auto& g) { return g.first == m; });
      if (it == groups.end()) groups.push_back({m, {&r}});
      else it->second.push_back(&r);
    }
    for (const auto& [model, members] : groups) {
      if (members.size() < 2) continue;
      CaseEnsemble e;
      e.paper = &c;
      e.runs = members;
      e.model = groups.size() > 1 ? model : "";
      std::vector<analysis::EnsembleMember> m;
      long structure = 0, roll = 0, both = 0;
      const std::string want_structure = paper_structure(c), want_roll = theory::to_string(c.convection);
      for (const RunSummary* r : members) {
        m.push_back(member_of(*r));
        const bool s = m.back().structure == want_structure, o = m.back().roll == want_roll;
        structure += s;
        roll += o;
        both += s && o;
      }
      e.summary = analysis::summarize_ensemble(m);
      const long n = static_cast<long>(members.size());
      e.paper_structure = analysis::wilson_interval(structure, n);
      e.paper_roll = analysis::wilson_interval(roll, n);
      e.paper_both = analysis::wilson_interval(both, n);
      out.push_back(std::move(e));
    }
  }
  return out;
}

void ensembles_section(Document& doc, const std::vector<CaseEnsemble>& ensembles) {
  if (ensembles.empty()) return;
  doc.h2("Ensembles: independent runs of one case");
  doc.para(
      "Runs at one paper case on one model of the bed, taken as independent pours (their seeds). Shares are "
      "k/n with the 95 % Wilson interval of the probability. Structure: the arrangement alone (two-eye, bne, rbne, "
      "dumpling, mixed, from the segregation indices); roll: the sense the classifier claims (ccw, cw; none when "
      "the roll is not significant or slower than the convection floor). Q̄ of the estimate each label used: the "
      "mean over the runs ± the between-run standard error, and in brackets the runs' own (within-run, rms) "
      "error; beside it in the paper's units, read as volume flux and as box mean (n/a for runs analysed before "
      "they were measured), and the paper's own value.");
  std::vector<Row> rows;
  for (const CaseEnsemble& e : ensembles) {
    const analysis::Ensemble& s = e.summary;
    std::string name = e.paper->name() + " (Φ " + num(e.paper->Phi, 2) + ")";
    if (!e.model.empty()) name += "; " + e.model;
    rows.push_back({name, std::to_string(s.runs),
                    paper_structure(*e.paper) + ", " + theory::to_string(e.paper->convection),
                    shares_text(s.structures), shares_text(s.rolls), share_text(e.paper_structure),
                    share_text(e.paper_roll), share_text(e.paper_both),
                    sig(s.q_bar.mean, 3) + " ± " + sig(s.q_bar.std_error, 2) + " (" + sig(s.q_bar.within_error, 2) + ")",
                    between_text(s.q_volume_flux) + " / " + between_text(s.q_box_mean) + "; paper " + sig(e.paper->qbar, 3),
                    signed_num(s.lateral.mean, 3) + " ± " + sig(s.lateral.std_error, 2)});
  }
  doc.table({"case", "runs", "paper", "structure", "roll", "structure as the paper", "roll as the paper", "both",
             "Q̄ [s⁻¹]", "Q̄ as volume flux / box mean [s⁻¹]", "I_x"},
            rows);
}

nlohmann::ordered_json ensembles_json(const std::vector<CaseEnsemble>& ensembles) {
  using Json = nlohmann::ordered_json;
  const auto proportion = [](const analysis::Proportion& p) {
    return Json{{"count", p.count}, {"runs", p.total}, {"p", p.p}, {"wilson95_low", p.low}, {"wilson95_high", p.high}};
  };
  const auto shares = [&](const std::vector<analysis::LabelShare>& v) {
    Json j = Json::object();
    for (const auto& s : v) j[s.label] = proportion(s.share);
    return j;
  };
  const auto between = [](const analysis::BetweenRuns& b) {
    return Json{{"mean", json_number(b.mean)}, {"between_run_std_error", json_se(b.std_error)},
                {"within_run_std_error_rms", json_number(b.within_error)}, {"runs", b.runs}};
  };
  Json a = Json::array();
  for (const CaseEnsemble& e : ensembles) {
    Json files = Json::array();
    for (const RunSummary* r : e.runs) files.push_back(r->path);
    a.push_back({{"case", e.paper->name()},
                 {"model", e.model},
                 {"runs", e.summary.runs},
                 {"files", files},
                 {"paper", {{"structure", paper_structure(*e.paper)}, {"roll", theory::to_string(e.paper->convection)}}},
                 {"structure", shares(e.summary.structures)},
                 {"roll_sense", shares(e.summary.rolls)},
                 {"as_the_paper",
                  {{"structure", proportion(e.paper_structure)},
                   {"roll", proportion(e.paper_roll)},
                   {"both", proportion(e.paper_both)}}},
                 {"Qbar_s-1", between(e.summary.q_bar)},
                 {"Qbar_volume_flux_s-1", between(e.summary.q_volume_flux)},
                 {"Qbar_box_mean_s-1", between(e.summary.q_box_mean)},
                 {"paper_Qbar_s-1", json_number(e.paper->qbar)},
                 {"lateral_segregation_index", between(e.summary.lateral)}});
  }
  return a;
}

}  // namespace drumseg::report
