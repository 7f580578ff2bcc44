#include "zero_crossings.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace drumseg::analysis {

double QbarPoint::Phi() const { return std::isfinite(Phi_measured) ? Phi_measured : Phi_nominal; }

ZeroCrossingComparison compare_zero_crossings(const std::vector<QbarPoint>& points,
                                              const std::vector<double>& theory_Phi) {
  ZeroCrossingComparison c;
  c.order.resize(points.size());
  std::iota(c.order.begin(), c.order.end(), size_t{0});
  std::stable_sort(c.order.begin(), c.order.end(),
                   [&](size_t a, size_t b) { return points[a].Phi() < points[b].Phi(); });
  if (points.size() < 2) return c;
  c.Phi_low = points[c.order.front()].Phi();
  c.Phi_high = points[c.order.back()].Phi();
  std::vector<size_t> sig;
  for (const size_t k : c.order)
    if (points[k].convection && std::isfinite(points[k].Phi_measured)) sig.push_back(k);
  c.significant = sig.size();
  for (size_t k = 0; k + 1 < sig.size(); ++k) {
    const QbarPoint& a = points[sig[k]];
    const QbarPoint& b = points[sig[k + 1]];
    if ((a.qbar < 0) == (b.qbar < 0)) continue;
    SignChange s{sig[k], sig[k + 1], a.Phi_measured, b.Phi_measured,
                 a.Phi_measured + (b.Phi_measured - a.Phi_measured) * (0 - a.qbar) / (b.qbar - a.qbar), a.qbar < 0};
    std::vector<CrossingOffset> off;
    for (const double p : theory_Phi)
      off.push_back({p, p >= std::min(s.from_Phi, s.to_Phi) && p <= std::max(s.from_Phi, s.to_Phi),
                     s.interpolated_Phi - p});
    c.changes.push_back(s);
    c.offsets.push_back(std::move(off));
  }
  if (!c.changes.empty()) {
    c.outcome = CrossingOutcome::sign_change;
  } else {
    const bool spans = std::any_of(theory_Phi.begin(), theory_Phi.end(),
                                   [&](double p) { return p >= c.Phi_low && p <= c.Phi_high; });
    c.outcome = spans ? CrossingOutcome::differ : CrossingOutcome::not_spanned;
  }
  return c;
}

}  // namespace drumseg::analysis
