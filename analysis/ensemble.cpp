#include "ensemble.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace drumseg::analysis {

Proportion wilson_interval(long count, long total, double z) {
  if (count < 0 || total < 0 || count > total)
    throw std::invalid_argument("wilson_interval: need 0 <= count <= total (got " + std::to_string(count) + " of " +
                                std::to_string(total) + ")");
  Proportion r;
  r.count = count;
  r.total = total;
  if (total == 0) return r;
  const double n = static_cast<double>(total), p = static_cast<double>(count) / n, z2 = z * z;
  const double centre = (p + z2 / (2 * n)) / (1 + z2 / n);
  const double half = z * std::sqrt(p * (1 - p) / n + z2 / (4 * n * n)) / (1 + z2 / n);
  r.p = p;
  r.low = count == 0 ? 0.0 : std::max(0.0, centre - half);
  r.high = count == total ? 1.0 : std::min(1.0, centre + half);
  return r;
}

BetweenRuns between_runs(const std::vector<double>& values, const std::vector<double>& within_errors) {
  BetweenRuns b;
  double sum = 0;
  for (const double v : values)
    if (std::isfinite(v)) {
      sum += v;
      ++b.runs;
    }
  b.mean = b.runs > 0 ? sum / static_cast<double>(b.runs) : std::numeric_limits<double>::quiet_NaN();
  double ss = 0;
  for (const double v : values)
    if (std::isfinite(v)) ss += (v - b.mean) * (v - b.mean);
  b.std_error = b.runs > 1 ? std::sqrt(ss / static_cast<double>(b.runs - 1) / static_cast<double>(b.runs))
                           : std::numeric_limits<double>::infinity();
  double se2 = 0;
  long n = 0;
  for (size_t k = 0; k < within_errors.size() && k < values.size(); ++k)
    if (std::isfinite(values[k]) && std::isfinite(within_errors[k])) {
      se2 += within_errors[k] * within_errors[k];
      ++n;
    }
  b.within_error = n > 0 ? std::sqrt(se2 / static_cast<double>(n)) : std::numeric_limits<double>::quiet_NaN();
  return b;
}

namespace {

std::vector<LabelShare> shares(const std::vector<std::string>& labels, const std::vector<std::string>& allowed,
                               const char* what) {
  std::vector<LabelShare> out;
  for (const std::string& a : allowed) {
    const long k = std::count(labels.begin(), labels.end(), a);
    out.push_back({a, wilson_interval(k, static_cast<long>(labels.size()))});
  }
  for (const std::string& l : labels)
    if (std::find(allowed.begin(), allowed.end(), l) == allowed.end())
      throw std::invalid_argument(std::string("summarize_ensemble: ") + what + " \"" + l + "\" is not one of " +
                                  [&] {
                                    std::string s;
                                    for (const auto& a : allowed) s += (s.empty() ? "" : ", ") + a;
                                    return s;
                                  }());
  return out;
}

}  // namespace

Ensemble summarize_ensemble(const std::vector<EnsembleMember>& members) {
  Ensemble e;
  e.runs = static_cast<long>(members.size());
  std::vector<std::string> structures, rolls;
  std::vector<double> q, q_se, vf, vf_se, bm, bm_se, x, x_se;
  for (const EnsembleMember& m : members) {
    structures.push_back(m.structure);
    rolls.push_back(m.roll);
    q.push_back(m.q_bar.value);
    q_se.push_back(m.q_bar.std_error);
    vf.push_back(m.q_volume_flux.value);
    vf_se.push_back(m.q_volume_flux.std_error);
    bm.push_back(m.q_box_mean.value);
    bm_se.push_back(m.q_box_mean.std_error);
    x.push_back(m.lateral.value);
    x_se.push_back(m.lateral.std_error);
  }
  e.structures = shares(structures, kStructures, "structure");
  e.rolls = shares(rolls, kRollSenses, "roll sense");
  e.q_bar = between_runs(q, q_se);
  e.q_volume_flux = between_runs(vf, vf_se);
  e.q_box_mean = between_runs(bm, bm_se);
  e.lateral = between_runs(x, x_se);
  return e;
}

Proportion share_of(const std::vector<LabelShare>& shares, const std::string& label) {
  for (const LabelShare& s : shares)
    if (s.label == label) return s.share;
  return wilson_interval(0, shares.empty() ? 0 : shares.front().share.total);
}

}  // namespace drumseg::analysis
