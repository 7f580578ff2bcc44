#include "text.h"

#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include "analysis/theory_comparison.h"
#include "run_summary.h"

namespace drumseg::report {

namespace fs = std::filesystem;

namespace {
std::string utc(std::time_t t) {
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S UTC", std::gmtime(&t));
  return buf;
}
}  // namespace

std::string num(double v, int digits) {
  if (!std::isfinite(v)) return std::isinf(v) ? (v > 0 ? "inf" : "-inf") : "n/a";
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

std::string sig(double v, int digits) {
  if (!std::isfinite(v)) return std::isinf(v) ? (v > 0 ? "inf" : "-inf") : "n/a";
  std::ostringstream s;
  s << std::setprecision(digits) << v;
  return s.str();
}

std::string signed_num(double v, int digits) {
  const std::string s = num(v, digits);
  return std::isfinite(v) && v >= 0 ? "+" + s : s;
}

std::string now_iso() { return utc(std::time(nullptr)); }

std::string file_date(const std::string& path) {
  std::error_code ec;
  const auto ft = fs::last_write_time(path, ec);
  if (ec) return "";
  const auto sys = std::chrono::time_point_cast<std::chrono::seconds>(
      ft - fs::file_time_type::clock::now() + std::chrono::system_clock::now());
  return utc(std::chrono::system_clock::to_time_t(sys));
}

std::string direction_words(const std::optional<theory::Direction>& d) {
  if (d == theory::Direction::ccw) return "counterclockwise (ccw)";
  if (d == theory::Direction::cw) return "clockwise (cw)";
  return analysis::direction_text(d);
}

std::string estimate_text(const analysis::Estimate& e) { return sig(e.value, 4) + " ± " + sig(e.std_error, 2); }

std::string qbar_text(const RunSummary& r) { return estimate_text(r.used_flow().estimate.q_bar) + " s⁻¹"; }

std::string drive_models_text(const RunSummary& r) {
  if (!r.drive_models) return "n/a (an older report.json)";
  const analysis::FlowEntry& used = r.used_flow();
  const bool rolls = used.claim == analysis::SignificanceClaim::significant && used.estimate.q_bar.value != 0;
  // ✓ / ✗: the model's sense is / is not the significant roll's (Q̄ > 0: cw, a drive < 0: cw).
  auto one = [&](const char* name, double v) {
    if (!std::isfinite(v)) return std::string(name) + " n/a";
    return std::string(name) + " " + signed_num(v, 3) + (rolls ? ((v < 0) == (used.estimate.q_bar.value > 0) ? " ✓" : " ✗") : "");
  };
  const auto& d = *r.drive_models;
  return one("Eq. 4", d.eq4) + "; " + one("measured load", d.measured_load) + "; " +
         one("measured load, whole period", d.measured_load_whole_period) + "; " + one("slip-weighted", d.slip_weighted) +
         (rolls ? " (✓: the sense of the significant roll)" : " (no significant roll to judge them by)");
}

std::string paper_units_text(const analysis::FlowRateEstimate& e) {
  auto one = [](const analysis::Estimate& q) {
    return std::isfinite(q.value) ? sig(q.value, 3) + " ± " + sig(q.std_error, 2) + " s⁻¹" : std::string("n/a");
  };
  return "as volume flux " + one(e.volume_flux) + ", as box mean " + one(e.box_mean) +
         " (two readings of the paper's q_i,z; Q̄ above takes q_i,z = v_z)";
}

std::string scan_text(double block_time, double effective_samples) {
  if (!std::isfinite(effective_samples) || effective_samples <= 0) return "error scan n/a";
  return (std::isfinite(block_time) ? "blocks of " + sig(block_time, 2) + " s, " : std::string()) +
         num(effective_samples, 0) + " independent samples";
}

std::string stem_of(const std::string& path) {
  std::string name = fs::path(path).filename().string();
  for (const std::string e : {".gz", ".h5", ".hdf5", ".dump", ".lammpstrj", ".txt"})
    if (name.size() > e.size() && name.compare(name.size() - e.size(), e.size(), e) == 0)
      name.erase(name.size() - e.size());
  return name;
}

std::string mu_key(double mu) { return sig(mu, 6); }

}  // namespace drumseg::report
