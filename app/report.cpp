#include "report.h"

#include <H5Cpp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <numbers>
#include <set>
#include <sstream>
#include <stdexcept>

#include "analysis/open_trajectory.h"
#include "analysis/paper_cases.h"
#include "analysis/theory_comparison.h"
#include "analysis/zero_crossings.h"
#include "plots/animation.h"
#include "plots/fig8b.h"
#include "sim/trajectory_writer.h"
#include "theory/buoyancy.h"
#include "theory/geometry.h"
#include "theory/wall_drive.h"

namespace drumseg::app {

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;
using namespace drumseg::analysis;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr const char* kVersion = "0.1.0";

// ---------------------------------------------------------------- text ---

std::string num(double v, int digits = 4) {
  if (!std::isfinite(v)) return std::isinf(v) ? (v > 0 ? "inf" : "-inf") : "n/a";
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

std::string sig(double v, int digits = 4) {
  if (!std::isfinite(v)) return std::isinf(v) ? (v > 0 ? "inf" : "-inf") : "n/a";
  std::ostringstream s;
  s << std::setprecision(digits) << v;
  return s.str();
}

std::string signed_num(double v, int digits = 4) {
  const std::string s = num(v, digits);
  return std::isfinite(v) && v >= 0 ? "+" + s : s;
}

std::string now_iso() {
  const std::time_t t = std::time(nullptr);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S UTC", std::gmtime(&t));
  return buf;
}

std::string file_date(const std::string& path) {
  std::error_code ec;
  const auto ft = fs::last_write_time(path, ec);
  if (ec) return "";
  const auto sys = std::chrono::time_point_cast<std::chrono::seconds>(
      ft - fs::file_time_type::clock::now() + std::chrono::system_clock::now());
  const std::time_t t = std::chrono::system_clock::to_time_t(sys);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S UTC", std::gmtime(&t));
  return buf;
}

std::string base64(const std::string& bytes) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    for (int s = 18; s >= 0; s -= 6) out += k[(v >> s) & 63];
  }
  if (i < bytes.size()) {
    unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    out += k[(v >> 18) & 63];
    out += k[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? k[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string html_escape(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string md_cell(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (c == '|') out += "\\|";
    else if (c == '\n') out += ' ';
    else out += c;
  }
  return out;
}

Json json_number(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }
double number_of(const nlohmann::json& j, const char* key) {
  if (!j.contains(key) || j[key].is_null()) return kNaN;
  if (j[key].is_string()) {
    const std::string s = j[key].get<std::string>();
    if (s == "inf") return std::numeric_limits<double>::infinity();
    return kNaN;
  }
  return j[key].get<double>();
}
// se may be +infinity (fewer than 2 blocks): written as the string "inf".
Json json_se(double v) { return std::isinf(v) && v > 0 ? Json("inf") : json_number(v); }

// ------------------------------------------------------- document model ---

struct Block {
  enum class Kind { h1, h2, h3, para, table, figure, list };
  Kind kind = Kind::para;
  std::string text;  // heading, paragraph, figure caption
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> items;
  std::string image;   // figure: path relative to the report
  std::string extra;   // figure: other files (SVG)
};

class Doc {
 public:
  void h1(std::string t) { add(Block::Kind::h1, std::move(t)); }
  void h2(std::string t) { add(Block::Kind::h2, std::move(t)); }
  void h3(std::string t) { add(Block::Kind::h3, std::move(t)); }
  void para(std::string t) { add(Block::Kind::para, std::move(t)); }
  void list(std::vector<std::string> items) {
    Block b;
    b.kind = Block::Kind::list;
    b.items = std::move(items);
    blocks_.push_back(std::move(b));
  }
  void table(std::vector<std::string> header, std::vector<std::vector<std::string>> rows) {
    Block b;
    b.kind = Block::Kind::table;
    b.header = std::move(header);
    b.rows = std::move(rows);
    blocks_.push_back(std::move(b));
  }
  void figure(std::string image, std::string caption, std::string extra) {
    Block b;
    b.kind = Block::Kind::figure;
    b.image = std::move(image);
    b.text = std::move(caption);
    b.extra = std::move(extra);
    blocks_.push_back(std::move(b));
  }

  std::string markdown() const {
    std::ostringstream out;
    for (const Block& b : blocks_) {
      switch (b.kind) {
        case Block::Kind::h1: out << "# " << b.text << "\n\n"; break;
        case Block::Kind::h2: out << "## " << b.text << "\n\n"; break;
        case Block::Kind::h3: out << "### " << b.text << "\n\n"; break;
        case Block::Kind::para: out << b.text << "\n\n"; break;
        case Block::Kind::list:
          for (const auto& i : b.items) out << "- " << i << "\n";
          out << "\n";
          break;
        case Block::Kind::table: {
          out << "|";
          for (const auto& h : b.header) out << " " << md_cell(h) << " |";
          out << "\n|";
          for (size_t k = 0; k < b.header.size(); ++k) out << " --- |";
          out << "\n";
          for (const auto& row : b.rows) {
            out << "|";
            for (const auto& c : row) out << " " << md_cell(c) << " |";
            out << "\n";
          }
          out << "\n";
          break;
        }
        case Block::Kind::figure:
          out << "![" << b.text << "](" << b.image << ")\n\n" << b.text;
          if (!b.extra.empty()) out << " (also " << b.extra << ")";
          out << "\n\n";
          break;
      }
    }
    return out.str();
  }

  // Figures are read from `base` and embedded as data URIs.
  std::string html(const fs::path& base, const std::string& title) const {
    std::ostringstream out;
    out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" << html_escape(title)
        << "</title>\n<style>\n"
           "body{font-family:'DejaVu Sans',Helvetica,Arial,sans-serif;max-width:1250px;margin:2em auto;padding:0 1em;"
           "color:#222;line-height:1.45}\n"
           "h1{border-bottom:2px solid #444}h2{border-bottom:1px solid #bbb;margin-top:2em}\n"
           "table{border-collapse:collapse;margin:0.6em 0 1.2em 0;font-size:0.9em}\n"
           "th,td{border:1px solid #bbb;padding:3px 8px;text-align:left;vertical-align:top}\n"
           "th{background:#eef1f5}tr:nth-child(even) td{background:#fafafa}\n"
           "td.agree{background:#d9f2d9 !important;font-weight:bold}\n"
           "td.disagree{background:#f8d4d0 !important;font-weight:bold}\n"
           "td.none{background:#f4efd2 !important}\n"
           "figure{margin:1em 0 2em 0}figure img{max-width:100%;border:1px solid #ddd}\n"
           "figcaption{font-size:0.9em;color:#444;margin-top:0.3em}\n"
           ".note{background:#fff7e0;border-left:4px solid #e0a800;padding:0.5em 1em}\n"
           "</style>\n</head>\n<body>\n";
    for (const Block& b : blocks_) {
      switch (b.kind) {
        case Block::Kind::h1: out << "<h1>" << html_escape(b.text) << "</h1>\n"; break;
        case Block::Kind::h2: out << "<h2>" << html_escape(b.text) << "</h2>\n"; break;
        case Block::Kind::h3: out << "<h3>" << html_escape(b.text) << "</h3>\n"; break;
        case Block::Kind::para: {
          const bool note = b.text.rfind("Note:", 0) == 0 || b.text.rfind("Magnitudes", 0) == 0;
          out << (note ? "<p class=\"note\">" : "<p>") << html_escape(b.text) << "</p>\n";
          break;
        }
        case Block::Kind::list:
          out << "<ul>\n";
          for (const auto& i : b.items) out << "<li>" << html_escape(i) << "</li>\n";
          out << "</ul>\n";
          break;
        case Block::Kind::table:
          out << "<table>\n<tr>";
          for (const auto& h : b.header) out << "<th>" << html_escape(h) << "</th>";
          out << "</tr>\n";
          for (const auto& row : b.rows) {
            out << "<tr>";
            for (const auto& c : row) {
              const char* cls = c.rfind("agree", 0) == 0          ? " class=\"agree\""
                                : c.rfind("disagree", 0) == 0     ? " class=\"disagree\""
                                : c.rfind("no convection", 0) == 0 ? " class=\"none\""
                                                                   : "";
              out << "<td" << cls << ">" << html_escape(c) << "</td>";
            }
            out << "</tr>\n";
          }
          out << "</table>\n";
          break;
        case Block::Kind::figure: {
          const std::string bytes = slurp(base / b.image);
          const std::string ext = fs::path(b.image).extension().string();
          const std::string mime = ext == ".gif" ? "image/gif" : ext == ".svg" ? "image/svg+xml" : "image/png";
          out << "<figure><img alt=\"" << html_escape(b.text) << "\" src=\"data:" << mime << ";base64,"
              << base64(bytes) << "\"><figcaption>" << html_escape(b.text) << "</figcaption></figure>\n";
          break;
        }
      }
    }
    out << "</body>\n</html>\n";
    return out.str();
  }

 private:
  void add(Block::Kind k, std::string t) {
    Block b;
    b.kind = k;
    b.text = std::move(t);
    blocks_.push_back(std::move(b));
  }
  std::vector<Block> blocks_;
};

// ------------------------------------------------------------ helpers ---

std::string drumseg_version_of(const std::string& path) {
  try {
    H5::Exception::dontPrint();
    H5::H5File f(path, H5F_ACC_RDONLY);
    if (!f.nameExists("/h5md/creator")) return "";
    H5::Group g = f.openGroup("/h5md/creator");
    if (!g.attrExists("version")) return "";
    H5::Attribute a = g.openAttribute("version");
    std::string v;
    a.read(a.getStrType(), v);
    return v;
  } catch (const H5::Exception&) {
    return "";
  }
}

std::string stem_of(const std::string& path) {
  fs::path p(path);
  std::string name = p.filename().string();
  for (const char* ext : {".gz", ".h5", ".hdf5", ".dump", ".lammpstrj", ".txt"}) {
    const std::string e = ext;
    if (name.size() > e.size() && name.compare(name.size() - e.size(), e.size(), e) == 0)
      name.erase(name.size() - e.size());
  }
  return name;
}


std::string direction_words(const std::optional<theory::Direction>& d) {
  if (d == theory::Direction::ccw) return "counterclockwise (ccw)";
  if (d == theory::Direction::cw) return "clockwise (cw)";
  return analysis::direction_text(d);
}

template <class T>
std::vector<T> thin(const std::vector<T>& v, size_t max_points) {
  if (v.size() <= max_points) return v;
  std::vector<T> out;
  const double step = static_cast<double>(v.size() - 1) / static_cast<double>(max_points - 1);
  for (size_t k = 0; k < max_points; ++k) out.push_back(v[static_cast<size_t>(std::lround(k * step))]);
  return out;
}

std::string mu_key(double mu) { return sig(mu, 6); }

}  // namespace

// --------------------------------------------------------------- JSON ---

Json to_json(const RunSummary& s) {
  Json j;
  j["file"] = s.path;
  j["format"] = s.format;
  j["case"] = s.name;
  j["grains"] = {{"heavy", s.heavy}, {"light", s.light}};
  j["frames"] = {{"read", s.frames}, {"in_window", s.window_frames}};
  j["time_s"] = {{"first", s.t_first}, {"last", s.t_last}, {"from", s.t_from}, {"to", s.t_to},
                 {"window_source", s.window_source}};
  j["Phi_nominal"] = json_number(s.nominal_Phi);
  j["Phi_nominal_source"] = s.nominal_Phi_source;
  j["Phi_measured"] = json_number(s.Phi);
  j["phi_measured_rad"] = json_number(s.phi);
  j["H_f_m"] = json_number(s.fill_height);
  j["mu"] = s.mu;
  j["Gamma"] = s.gamma;
  j["frequency_hz"] = s.frequency;
  j["g_m_s2"] = s.g;
  j["densities_kg_m3"] = {{"heavy", s.rho_heavy}, {"light", s.rho_light}, {"source", s.density_source}};
  j["theory"] = {{"eq4_drive_over_mg", json_number(s.eq4_over_mg)},
                 {"direction", analysis::direction_text(s.theory_direction)},
                 {"drive_buoyancy_ratio", json_number(s.drive_buoyancy_ratio)}};
  j["Qbar"] = json_number(s.qbar);
  j["Qbar_std_error"] = json_se(s.qbar_se);
  j["Qbar_plus"] = json_number(s.qbar_plus);
  j["Qbar_minus"] = json_number(s.qbar_minus);
  j["Qbar_source"] = s.qbar_source;
  j["Qbar_claim"] = s.qbar_claim;
  j["Qbar_block_time_s"] = json_number(s.qbar_block_time);
  j["Qbar_effective_samples"] = json_number(s.qbar_effective_samples);
  Json est = Json::array();
  for (const auto& e : s.estimates)
    est.push_back({{"name", e.name},
                   {"Qbar", json_number(e.qbar)},
                   {"std_error", json_se(e.se)},
                   {"Qbar_plus", json_number(e.plus)},
                   {"Qbar_minus", json_number(e.minus)},
                   {"samples", e.samples},
                   {"source", e.source},
                   {"minus_transport", json_number(e.minus_transport)},
                   {"minus_transport_std_error", json_se(e.minus_transport_se)},
                   {"block_time_s", json_number(e.block_time)},
                   {"effective_samples", json_number(e.effective_samples)},
                   {"claim", e.claim}});
  j["estimates"] = std::move(est);
  j["legacy_in_situ_ignored"] = s.legacy_in_situ;
  j["pattern"] = s.label;
  j["reason"] = s.reason;
  j["convection"] = s.convection;
  j["Qbar_significance"] = json_number(s.significance);
  j["column_speed_m_s"] = json_number(s.column_speed);
  j["measured_direction"] = theory::to_string(s.measured_direction);
  j["verdict"] = analysis::to_string(s.verdict);
  j["indices"] = {{"vertical", s.vertical}, {"radial", s.radial}, {"eyes", s.eyes}};
  j["mass_centres_m"] = {{"z_heavy", json_number(s.z_heavy)},
                         {"z_light", json_number(s.z_light)},
                         {"x_heavy", json_number(s.x_heavy)},
                         {"x_light", json_number(s.x_light)}};
  if (s.has_drive) {
    Json d;
    d["source"] = s.wall_map_source;
    d["periods"] = s.wall_periods;
    d["right_half_total_over_mg"] = json_number(s.drive_right_half_total);
    Json th = Json::array(), tot = Json::array(), per = Json::array(), rows = Json::array();
    for (size_t k = 0; k < s.drive_theta.size(); ++k) {
      th.push_back(s.drive_theta[k]);
      tot.push_back(json_number(s.drive_total[k]));
      per.push_back(json_number(s.drive_per_contact[k]));
      rows.push_back(s.drive_rows[k]);
    }
    d["theta_rad"] = std::move(th);
    d["total_over_mg"] = std::move(tot);
    d["per_contact_over_mg"] = std::move(per);
    d["rows"] = std::move(rows);
    j["wall_drive"] = std::move(d);
  }
  if (s.has_grain_drive) {
    j["wall_drive_per_grain"] = {{"source", s.grain_drive_source},
                                 {"blocks", s.grain_drive_blocks},
                                 {"mean_contacts", json_number(s.grain_mean_contacts)},
                                 {"friction_over_mg", json_number(s.grain_friction)},
                                 {"friction_std_error", json_se(s.grain_friction_se)},
                                 {"gravity_over_mg", json_number(s.grain_gravity)},
                                 {"gravity_std_error", json_se(s.grain_gravity_se)},
                                 {"total_over_mg", json_number(s.grain_total)},
                                 {"total_std_error", json_se(s.grain_total_se)},
                                 {"friction_rise_over_mg", json_number(s.grain_friction_rise)},
                                 {"friction_descent_over_mg", json_number(s.grain_friction_descent)},
                                 {"gravity_rise_over_mg", json_number(s.grain_gravity_rise)},
                                 {"gravity_descent_over_mg", json_number(s.grain_gravity_descent)},
                                 {"eq4_lift_over_mg", json_number(s.eq4_lift)},
                                 {"eq4_push_over_mg", json_number(s.eq4_push)},
                                 {"eq4_gravity_over_mg", json_number(s.eq4_gravity)},
                                 {"verdict", s.grain_drive_verdict}};
  }
  j["parameters"] = s.parameters;
  j["drumseg_version"] = s.drumseg_version;
  j["file_date"] = s.file_date;
  j["paper_case"] = s.paper_case;
  return j;
}

RunSummary run_summary_from_json(const nlohmann::json& j) {
  RunSummary s;
  try {
    s.path = j.at("file").get<std::string>();
    s.format = j.value("format", "");
    s.name = j.value("case", stem_of(s.path));
    s.heavy = j.at("grains").value("heavy", 0L);
    s.light = j.at("grains").value("light", 0L);
    s.frames = j.at("frames").value("read", 0L);
    s.window_frames = j.at("frames").value("in_window", 0L);
    const auto& t = j.at("time_s");
    s.t_first = number_of(t, "first");
    s.t_last = number_of(t, "last");
    s.t_from = number_of(t, "from");
    s.t_to = number_of(t, "to");
    s.window_source = t.value("window_source", "");
    s.nominal_Phi = number_of(j, "Phi_nominal");
    s.nominal_Phi_source = j.value("Phi_nominal_source", "");
    s.Phi = number_of(j, "Phi_measured");
    s.phi = number_of(j, "phi_measured_rad");
    s.fill_height = number_of(j, "H_f_m");
    s.mu = number_of(j, "mu");
    s.gamma = number_of(j, "Gamma");
    s.frequency = number_of(j, "frequency_hz");
    s.g = number_of(j, "g_m_s2");
    const auto& d = j.at("densities_kg_m3");
    s.rho_heavy = number_of(d, "heavy");
    s.rho_light = number_of(d, "light");
    s.density_source = d.value("source", "");
    const auto& th = j.at("theory");
    s.eq4_over_mg = number_of(th, "eq4_drive_over_mg");
    s.theory_direction = analysis::direction_from_text(th.value("direction", "n/a"));
    s.drive_buoyancy_ratio = number_of(th, "drive_buoyancy_ratio");
    s.qbar = number_of(j, "Qbar");
    s.qbar_se = number_of(j, "Qbar_std_error");
    s.qbar_plus = number_of(j, "Qbar_plus");
    s.qbar_minus = number_of(j, "Qbar_minus");
    s.qbar_source = j.value("Qbar_source", "");
    // report.json files from before the blocking scan have no claim: their
    // fixed-block errors are judged by the same rule, window not flagged.
    auto claim_of = [](const nlohmann::json& o, double q, double se) {
      return o.contains("claim") ? o["claim"].get<std::string>()
             : o.contains("Qbar_claim")
                 ? o["Qbar_claim"].get<std::string>()
                 : std::string(to_string(analysis::significance_claim(q, se, false, 3.0)));
    };
    s.qbar_claim = claim_of(j, s.qbar, s.qbar_se);
    s.qbar_block_time = number_of(j, "Qbar_block_time_s");
    s.qbar_effective_samples = number_of(j, "Qbar_effective_samples");
    for (const auto& e : j.at("estimates")) {
      RunSummary::Estimate x{};
      x.name = e.value("name", "");
      if (x.name == "stroboscopic") x.name = "transport";  // older drumseg: the same estimator
      else if (x.name == "in-situ" || x.name == "frames") x.name += " (mixed)";
      x.qbar = number_of(e, "Qbar");
      x.se = number_of(e, "std_error");
      x.plus = number_of(e, "Qbar_plus");
      x.minus = number_of(e, "Qbar_minus");
      x.samples = e.value("samples", 0L);
      x.source = e.value("source", "");
      x.minus_transport = e.contains("minus_transport") ? number_of(e, "minus_transport") : kNaN;
      x.minus_transport_se = e.contains("minus_transport_std_error") ? number_of(e, "minus_transport_std_error") : kNaN;
      x.block_time = number_of(e, "block_time_s");
      x.effective_samples = number_of(e, "effective_samples");
      x.claim = claim_of(e, x.qbar, x.se);
      s.estimates.push_back(std::move(x));
    }
    s.legacy_in_situ = j.value("legacy_in_situ_ignored", false);
    s.label = j.at("pattern").get<std::string>();
    s.reason = j.value("reason", "");
    s.convection = j.at("convection").get<bool>();
    s.significance = number_of(j, "Qbar_significance");
    s.column_speed = number_of(j, "column_speed_m_s");
    s.measured_direction = analysis::direction_from_text(j.value("measured_direction", "none"))
                               .value_or(theory::Direction::none);
    s.verdict = analysis::verdict_from_string(j.at("verdict").get<std::string>());
    const auto& ix = j.at("indices");
    s.vertical = number_of(ix, "vertical");
    s.radial = number_of(ix, "radial");
    s.eyes = number_of(ix, "eyes");
    const auto& mc = j.at("mass_centres_m");
    s.z_heavy = number_of(mc, "z_heavy");
    s.z_light = number_of(mc, "z_light");
    s.x_heavy = number_of(mc, "x_heavy");
    s.x_light = number_of(mc, "x_light");
    if (j.contains("wall_drive")) {
      const auto& w = j["wall_drive"];
      s.has_drive = true;
      s.wall_map_source = w.value("source", "");
      s.wall_periods = number_of(w, "periods");
      s.drive_right_half_total = number_of(w, "right_half_total_over_mg");
      for (size_t k = 0; k < w.at("theta_rad").size(); ++k) {
        s.drive_theta.push_back(w["theta_rad"][k].get<double>());
        s.drive_total.push_back(w["total_over_mg"][k].is_null() ? kNaN : w["total_over_mg"][k].get<double>());
        s.drive_per_contact.push_back(w["per_contact_over_mg"][k].is_null() ? kNaN
                                                                            : w["per_contact_over_mg"][k].get<double>());
        s.drive_rows.push_back(w["rows"][k].get<long>());
      }
    }
    if (j.contains("wall_drive_per_grain")) {
      const auto& w = j["wall_drive_per_grain"];
      s.has_grain_drive = true;
      s.grain_drive_source = w.value("source", "");
      s.grain_drive_verdict = w.value("verdict", "");
      s.grain_drive_blocks = w.value("blocks", 0L);
      s.grain_mean_contacts = number_of(w, "mean_contacts");
      s.grain_friction = number_of(w, "friction_over_mg");
      s.grain_friction_se = number_of(w, "friction_std_error");
      s.grain_gravity = number_of(w, "gravity_over_mg");
      s.grain_gravity_se = number_of(w, "gravity_std_error");
      s.grain_total = number_of(w, "total_over_mg");
      s.grain_total_se = number_of(w, "total_std_error");
      s.grain_friction_rise = number_of(w, "friction_rise_over_mg");
      s.grain_friction_descent = number_of(w, "friction_descent_over_mg");
      s.grain_gravity_rise = number_of(w, "gravity_rise_over_mg");
      s.grain_gravity_descent = number_of(w, "gravity_descent_over_mg");
      s.eq4_lift = number_of(w, "eq4_lift_over_mg");
      s.eq4_push = number_of(w, "eq4_push_over_mg");
      s.eq4_gravity = number_of(w, "eq4_gravity_over_mg");
    }
    if (j.contains("parameters"))
      for (const auto& [k, v] : j["parameters"].items()) s.parameters[k] = v.get<std::string>();
    s.drumseg_version = j.value("drumseg_version", "");
    s.file_date = j.value("file_date", "");
    s.paper_case = j.value("paper_case", "");
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("not a drumseg report run entry: ") + e.what());
  }
  return s;
}

bool looks_like_json(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char c = 0;
  while (in.get(c))
    if (!std::isspace(static_cast<unsigned char>(c))) return c == '{';
  return false;
}

// ------------------------------------------- figure data in report.json ---

namespace {

// Five significant digits: what a figure needs, and short JSON.
double short_number(double v) {
  if (!std::isfinite(v)) return v;
  char b[32];
  std::snprintf(b, sizeof b, "%.5g", v);
  return std::strtod(b, nullptr);
}

Json short_array(const std::vector<double>& v, size_t max_points) {
  Json a = Json::array();
  for (const double x : thin(v, max_points)) a.push_back(json_number(short_number(x)));
  return a;
}

std::vector<double> doubles_of(const nlohmann::json& j, const char* key) {
  std::vector<double> out;
  if (!j.contains(key)) return out;
  for (const auto& v : j.at(key)) out.push_back(v.is_number() ? v.get<double>() : std::nan(""));
  return out;
}

// What the per-run figures (3b, 5, 6, 9) need, decimated: report.json keeps
// it so that `drumseg report report.json` redraws them without the runs.
Json figure_data_json(const RunData& d) {
  Json j;
  j["file"] = d.summary.path;
  j["drum_radius_m"] = d.drum_radius;
  j["last_frame"] = {{"title", d.last_frame.title},
                     {"x", short_array(d.last_frame.x, d.last_frame.x.size())},
                     {"z", short_array(d.last_frame.z, d.last_frame.z.size())},
                     {"species", d.last_frame.species},
                     {"radius", short_array(d.last_frame.radius, d.last_frame.radius.size())}};
  constexpr size_t kSeries = 1000, kTrack = 500;
  j["mass_centres"] = {{"title", d.centres.title},
                       {"t", short_array(d.centres.t, kSeries)},
                       {"z_heavy", short_array(d.centres.z_heavy, kSeries)},
                       {"z_light", short_array(d.centres.z_light, kSeries)},
                       {"x_heavy", short_array(d.centres.x_heavy, kSeries)},
                       {"x_light", short_array(d.centres.x_light, kSeries)}};
  Json tracks = Json::array();
  for (const auto& t : d.tracks)
    tracks.push_back({{"label", t.label}, {"species", t.species}, {"x", short_array(t.x, kTrack)},
                      {"z", short_array(t.z, kTrack)}});
  j["tracks"] = std::move(tracks);
  if (d.flow)
    j["flow"] = {{"title", d.flow->title},
                 {"t", short_array(d.flow->t, d.flow->t.size())},
                 {"q_bottom", short_array(d.flow->q_bottom, d.flow->t.size())},
                 {"q_middle", short_array(d.flow->q_middle, d.flow->t.size())},
                 {"q_top", short_array(d.flow->q_top, d.flow->t.size())},
                 {"drum_z", short_array(d.flow->drum_z, d.flow->t.size())},
                 {"qbar_plus", d.flow->qbar_plus},
                 {"qbar_minus", d.flow->qbar_minus},
                 {"boxes", {d.box_bottom, d.box_middle, d.box_top}}};
  if (d.wall_map) {
    const size_t n = d.wall_map->fn.size();
    j["wall_map"] = {{"title", d.wall_map->title},
                     {"theta_bins", d.wall_map->theta_bins},
                     {"phase_bins", d.wall_map->phase_bins},
                     {"periods_averaged", d.wall_map->periods_averaged},
                     {"fn", short_array(d.wall_map->fn, n)},
                     {"ftau", short_array(d.wall_map->ftau, n)}};
  }
  return j;
}

RunData figure_data_from_json(const nlohmann::json& j, RunSummary summary) {
  RunData d;
  d.summary = std::move(summary);
  d.drum_radius = j.value("drum_radius_m", 0.05);
  const auto& f = j.at("last_frame");
  d.last_frame.title = f.value("title", "");
  d.last_frame.x = doubles_of(f, "x");
  d.last_frame.z = doubles_of(f, "z");
  d.last_frame.species = f.at("species").get<std::vector<int>>();
  d.last_frame.radius = doubles_of(f, "radius");
  const auto& c = j.at("mass_centres");
  d.centres.title = c.value("title", "");
  d.centres.t = doubles_of(c, "t");
  d.centres.z_heavy = doubles_of(c, "z_heavy");
  d.centres.z_light = doubles_of(c, "z_light");
  d.centres.x_heavy = doubles_of(c, "x_heavy");
  d.centres.x_light = doubles_of(c, "x_light");
  for (const auto& t : j.at("tracks")) {
    plots::GrainTrack g;
    g.label = t.value("label", "");
    g.species = t.value("species", 0);
    g.x = doubles_of(t, "x");
    g.z = doubles_of(t, "z");
    d.tracks.push_back(std::move(g));
  }
  if (j.contains("flow")) {
    const auto& q = j.at("flow");
    plots::FlowRateSeries s;
    s.title = q.value("title", "");
    s.t = doubles_of(q, "t");
    s.q_bottom = doubles_of(q, "q_bottom");
    s.q_middle = doubles_of(q, "q_middle");
    s.q_top = doubles_of(q, "q_top");
    s.drum_z = doubles_of(q, "drum_z");
    s.qbar_plus = q.value("qbar_plus", 0.0);
    s.qbar_minus = q.value("qbar_minus", 0.0);
    const auto boxes = q.at("boxes").get<std::vector<int>>();
    if (boxes.size() == 3) {
      d.box_bottom = boxes[0];
      d.box_middle = boxes[1];
      d.box_top = boxes[2];
    }
    d.flow = std::move(s);
  }
  if (j.contains("wall_map")) {
    const auto& m = j.at("wall_map");
    plots::WallForceMap w;
    w.title = m.value("title", "");
    w.theta_bins = m.value("theta_bins", 0);
    w.phase_bins = m.value("phase_bins", 0);
    w.periods_averaged = m.value("periods_averaged", 0.0);
    w.fn = doubles_of(m, "fn");
    w.ftau = doubles_of(m, "ftau");
    d.wall_map = std::move(w);
  }
  return d;
}

}  // namespace

std::vector<RunData> read_report_figure_data(const std::string& path, const std::vector<RunSummary>& runs) {
  std::ifstream in(path);
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  std::vector<RunData> out;
  if (j.is_discarded() || !j.contains("figure_data")) return out;
  for (const auto& f : j["figure_data"]) {
    const std::string file = f.value("file", "");
    const auto it = std::find_if(runs.begin(), runs.end(), [&](const RunSummary& r) { return r.path == file; });
    if (it == runs.end()) continue;
    try {
      out.push_back(figure_data_from_json(f, *it));
    } catch (const nlohmann::json::exception& e) {
      throw std::invalid_argument(path + ": figure data of " + file + ": " + e.what());
    }
  }
  return out;
}

std::vector<RunSummary> read_report_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": no such file");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(path + ": not valid JSON (" + e.what() + ")");
  }
  if (!j.is_object() || !j.contains("drumseg_report") || !j.contains("runs") || !j["runs"].is_array())
    throw std::invalid_argument(path + ": not a drumseg report.json (no \"drumseg_report\" and \"runs\")");
  std::vector<RunSummary> runs;
  for (const auto& r : j["runs"]) {
    try {
      runs.push_back(run_summary_from_json(r));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(path + ": " + e.what());
    }
  }
  return runs;
}

// -------------------------------------------------------- one run pass ---

RunData collect_run(const std::string& path, const ReportOptions& o, bool with_animation) {
  if (!fs::exists(path)) throw std::invalid_argument(path + ": no such file");
  const WarningSink warn = o.warn ? WarningSink(o.warn) : stderr_warnings();
  auto frames = open_frames(path, o.dump, warn);
  const GrainTable& grains = frames->grains();
  const DrumDescription& drum = frames->drum();
  RunData data;
  data.drum_radius = drum.radius;

  // Tracked grains: evenly spaced in each species' list.
  std::vector<size_t> tracked;
  std::vector<int> tracked_species;
  for (const int s : {kHeavy, kLight}) {
    std::vector<size_t> of;
    for (size_t k = 0; k < grains.size(); ++k)
      if (grains.species[k] == s) of.push_back(k);
    const int want = s == kHeavy ? (o.tracks + 1) / 2 : o.tracks / 2;
    for (int k = 0; k < want && !of.empty(); ++k) {
      const size_t pick = of[(static_cast<size_t>(k) * 2 + 1) * of.size() / (2 * static_cast<size_t>(want))];
      tracked.push_back(pick);
      tracked_species.push_back(s == kHeavy ? 1 : 0);
    }
  }
  data.tracks.resize(tracked.size());
  for (size_t k = 0; k < tracked.size(); ++k) {
    data.tracks[k].species = tracked_species[k];
    data.tracks[k].label = std::string(tracked_species[k] ? "heavy" : "light") + " grain " +
                           std::to_string(grains.id[tracked[k]]);
  }

  long stride = 1;
  if (with_animation && o.animation_frames > 0) {
    const TimeRange range = frames->time_range();
    stride = std::max(1L, (range.frames + o.animation_frames - 1) / o.animation_frames);
  }

  std::vector<double> mc_t, mc_zh, mc_zl, mc_xh, mc_xl;
  std::vector<double> flow_t, flow_drum;
  std::vector<std::vector<double>> flow_q;
  std::vector<double> last_x, last_z;
  double last_t = 0;
  long index = 0;
  const auto observer = [&](const FrameMeasures& m) {
    const auto& c = m.centres;
    if (std::isfinite(c.z_heavy) && std::isfinite(c.z_light) && std::isfinite(c.x_heavy) &&
        std::isfinite(c.x_light) && (mc_t.empty() || m.frame.time > mc_t.back())) {
      mc_t.push_back(m.frame.time);
      mc_zh.push_back(c.z_heavy);
      mc_zl.push_back(c.z_light);
      mc_xh.push_back(c.x_heavy);
      mc_xl.push_back(c.x_light);
    }
    if (m.in_window) {
      if (flow_t.empty() || m.frame.time > flow_t.back()) {
        flow_t.push_back(m.frame.time);
        flow_drum.push_back(m.frame.drum_position);
        flow_q.push_back(m.q);
      }
      for (size_t k = 0; k < tracked.size(); ++k) {
        data.tracks[k].x.push_back(m.frame.x[tracked[k]]);
        data.tracks[k].z.push_back(m.frame.z[tracked[k]]);
      }
    }
    last_x = m.frame.x;
    last_z = m.frame.z;
    last_t = m.frame.time;
    if (with_animation && index % stride == 0 && static_cast<int>(data.animation.size()) < o.animation_frames) {
      plots::Snapshot s;
      s.title = "t = " + num(m.frame.time, 2) + " s";
      s.x = m.frame.x;
      s.z = m.frame.z;
      s.species.assign(grains.species.begin(), grains.species.end());
      s.radius = grains.radius;
      data.animation.push_back(std::move(s));
    }
    ++index;
  };
  const AnalysisResult r = analyze_file(path, o.dump, o.analysis, o.thresholds, observer, warn);

  RunSummary& s = data.summary;
  s.path = path;
  s.format = r.format;
  s.heavy = r.heavy;
  s.light = r.light;
  s.frames = r.frames;
  s.window_frames = r.window_frames;
  s.t_first = r.t_first;
  s.t_last = r.t_last;
  s.t_from = r.t_from;
  s.window_source = r.window_source;
  s.t_to = r.t_to;
  s.nominal_Phi = r.nominal_Phi;
  s.nominal_Phi_source = r.nominal_Phi_source;
  s.Phi = r.filling.Phi;
  s.phi = r.filling.phi;
  s.fill_height = r.filling.height;
  s.mu = r.mu;
  s.gamma = r.gamma;
  s.frequency = drum.frequency;
  s.g = drum.g;
  s.name = stem_of(path);
  if (r.format == "drumseg-hdf5") {
    s.parameters = sim::read_parameters(path);
    const auto it = s.parameters.find("case.name");
    if (it != s.parameters.end() && !it->second.empty() && it->second != "drum") s.name = it->second;
    const sim::SimConfig cfg = sim::read_config(path);
    s.rho_heavy = cfg.heavy.density;
    s.rho_light = cfg.light.density;
    s.density_source = "file config";
    s.drumseg_version = drumseg_version_of(path);
  } else {
    double vol[2] = {0, 0}, mass[2] = {0, 0};
    bool masses = true;
    for (size_t k = 0; k < grains.size(); ++k) {
      const double r3 = grains.radius[k] * grains.radius[k] * grains.radius[k];
      if (!std::isfinite(grains.mass[k])) masses = false;
      vol[grains.species[k] == kHeavy] += 4.0 / 3.0 * std::numbers::pi * r3;
      mass[grains.species[k] == kHeavy] += grains.mass[k];
    }
    if (masses && vol[0] > 0 && vol[1] > 0) {
      s.rho_heavy = mass[1] / vol[1];
      s.rho_light = mass[0] / vol[0];
      s.density_source = "dump mass and radius columns";
    } else {
      s.rho_heavy = 7900;
      s.rho_light = 2500;
      s.density_source = "assumed steel/glass (the dump has no mass column)";
    }
    std::ostringstream dt;
    dt << o.dump.dt;
    s.parameters = {{"reader.drum.radius", sig(drum.radius, 6)},
                    {"reader.drum.thickness", sig(drum.thickness, 6)},
                    {"reader.drum.centre", sig(drum.centre_x, 6) + "," + sig(drum.centre_y, 6) + "," +
                                               sig(drum.centre_z, 6)},
                    {"reader.drum.axis", std::string(1, drum.axis)},
                    {"reader.frame", drum.lab_frame ? "lab" : "drum"},
                    {"reader.frequency", sig(drum.frequency, 6)},
                    {"reader.gamma", sig(drum.gamma, 6)},
                    {"reader.g", sig(drum.g, 6)},
                    {"reader.phase0", sig(drum.phase0, 6)},
                    {"reader.dt", std::isfinite(o.dump.dt) ? dt.str() : "ITEM: TIME"}};
  }
  s.file_date = file_date(path);
  const analysis::TheoryPrediction theory =
      analysis::predict_at_filling(s.phi, s.Phi, s.mu, s.gamma, s.rho_heavy, s.rho_light);
  s.eq4_over_mg = theory.eq4_over_mg;
  s.theory_direction = theory.direction;
  s.drive_buoyancy_ratio = theory.drive_buoyancy_ratio;
  const FlowRateEstimate& used = r.flow(r.flow_used);
  s.qbar = used.q_bar;
  s.qbar_se = used.std_error;
  s.qbar_plus = used.q_plus;
  s.qbar_minus = used.q_minus;
  s.qbar_source = analysis::to_string(r.flow_used);
  s.qbar_claim = to_string(r.classification.claim);
  s.qbar_block_time = used.block_time;
  s.qbar_effective_samples = used.effective_samples;
  for (const FlowEstimator e : analysis::kFlowEstimators) {
    const FlowRateEstimate& f = r.flow(e);
    RunSummary::Estimate x{};
    x.name = analysis::to_string(e);
    x.qbar = f.q_bar;
    x.se = f.std_error;
    x.plus = f.q_plus;
    x.minus = f.q_minus;
    x.samples = f.samples;
    x.source = r.flow_source(e);
    x.block_time = f.block_time;
    x.effective_samples = f.effective_samples;
    x.claim = to_string(analysis::significance_claim(f.q_bar, f.std_error, f.window_too_short,
                                                     r.thresholds.significance));
    if (e != FlowEstimator::transport) {
      const FlowDifference d = r.minus_transport(e);
      x.minus_transport = d.value;
      x.minus_transport_se = d.std_error;
    }
    s.estimates.push_back(std::move(x));
  }
  s.legacy_in_situ = r.legacy_in_situ;
  s.label = r.classification.label;
  s.reason = r.classification.reason;
  s.convection = r.classification.convection;
  s.significance = r.classification.significance;
  s.column_speed = r.classification.column_speed;
  s.measured_direction = analysis::measured_direction(s.qbar, s.convection);
  s.verdict = analysis::verdict_of(s.theory_direction, s.measured_direction, r.classification.claim);
  s.vertical = r.indices.vertical;
  s.radial = r.indices.radial;
  s.eyes = r.indices.eyes;
  s.z_heavy = r.centres.z_heavy;
  s.z_light = r.centres.z_light;
  s.x_heavy = r.centres.x_heavy;
  s.x_light = r.centres.x_light;
  if (r.drive && r.wall_map) {
    s.has_drive = true;
    s.wall_map_source = r.wall_map_source;
    s.wall_periods = r.wall_map->periods();
    s.drive_right_half_total = r.drive->right_half_total_over_mg;
    s.drive_theta = r.drive->theta;
    s.drive_total = r.drive->total_over_mg;
    s.drive_per_contact = r.drive->per_contact_over_mg;
    s.drive_rows = r.drive->rows;
  }
  if (const WallDriveMeasure* m = used_wall_drive(r)) {
    s.has_grain_drive = true;
    s.grain_drive_source = m->source;
    s.grain_drive_verdict = wall_drive_verdict(*m, r.thresholds.significance);
    s.grain_drive_blocks = m->blocks;
    s.grain_mean_contacts = m->mean_contacts;
    s.grain_friction = m->friction;
    s.grain_friction_se = m->friction_error;
    s.grain_gravity = m->gravity;
    s.grain_gravity_se = m->gravity_error;
    s.grain_total = m->total;
    s.grain_total_se = m->total_error;
    s.grain_friction_rise = m->friction_rise;
    s.grain_friction_descent = m->friction_descent;
    s.grain_gravity_rise = m->gravity_rise;
    s.grain_gravity_descent = m->gravity_descent;
    s.eq4_lift = m->eq4.lift;
    s.eq4_push = m->eq4.push;
    s.eq4_gravity = m->eq4.gravity;
  }
  if (const PaperCase* c = paper_case_near(s.nominal_Phi)) s.paper_case = c->name();

  const std::string title = s.name + " (Φ = " + num(s.Phi, 2) + ")";
  // Fig. 3b: the last frame.
  data.last_frame.title = s.name + ": " + s.label + ", t = " + num(last_t, 1) + " s";
  data.last_frame.x = std::move(last_x);
  data.last_frame.z = std::move(last_z);
  data.last_frame.species.assign(grains.species.begin(), grains.species.end());
  data.last_frame.radius = grains.radius;
  // Fig. 5.
  {
    std::vector<size_t> idx(mc_t.size());
    for (size_t k = 0; k < idx.size(); ++k) idx[k] = k;
    idx = thin(idx, 3000);
    data.centres.title = title;
    for (const size_t k : idx) {
      data.centres.t.push_back(mc_t[k]);
      data.centres.z_heavy.push_back(mc_zh[k]);
      data.centres.z_light.push_back(mc_zl[k]);
      data.centres.x_heavy.push_back(mc_xh[k]);
      data.centres.x_light.push_back(mc_xl[k]);
    }
    for (auto& t : data.tracks) {
      t.x = thin(t.x, 1500);
      t.z = thin(t.z, 1500);
    }
  }
  // Fig. 9: bottom, middle and top (surface) subregions; the last
  // max(8 periods, 120 frames) of the window.
  if (flow_t.size() >= 2) {
    FlowRegions regions = o.analysis.regions;
    int top = regions.count - 1;
    const double r0 = grains.size() ? grains.radius[0] : 0.002;
    if (std::isfinite(s.fill_height))
      top = std::clamp(static_cast<int>(std::floor((s.fill_height - r0 - regions.bottom) / regions.height)), 0,
                       regions.count - 1);
    data.box_bottom = 0;
    data.box_top = top;
    data.box_middle = top / 2;
    const double span = 8.0 / std::max(s.frequency, 1e-9);
    size_t first = flow_t.size() >= 120 ? flow_t.size() - 120 : 0;
    while (first > 0 && flow_t.back() - flow_t[first] < span) --first;
    plots::FlowRateSeries f;
    f.title = title;
    // The series are eulerian-lab Q_z,j (the paper's Eq. 6): Q̄± of the same estimator.
    const FlowRateEstimate& eq6 = r.flow(FlowEstimator::eulerian_lab);
    f.qbar_plus = std::max(0.0, eq6.q_plus);
    f.qbar_minus = std::min(0.0, eq6.q_minus);
    for (size_t k = first; k < flow_t.size(); ++k) {
      f.t.push_back(flow_t[k]);
      f.drum_z.push_back(flow_drum[k]);
      f.q_bottom.push_back(flow_q[k][static_cast<size_t>(data.box_bottom)]);
      f.q_middle.push_back(flow_q[k][static_cast<size_t>(data.box_middle)]);
      f.q_top.push_back(flow_q[k][static_cast<size_t>(data.box_top)]);
    }
    if (f.t.size() >= 2 && std::isfinite(f.qbar_plus) && std::isfinite(f.qbar_minus)) data.flow = std::move(f);
  }
  // Fig. 6.
  if (r.wall_map && r.wall_map->theta_bins >= 2 && r.wall_map->phase_bins >= 2) {
    const WallForceMap& m = *r.wall_map;
    plots::WallForceMap p;
    p.title = title;
    p.theta_bins = m.theta_bins;
    p.phase_bins = m.phase_bins;
    p.periods_averaged = std::isfinite(m.periods()) ? std::max(0.0, m.periods()) : 0.0;
    for (int i = 0; i < m.theta_bins; ++i)
      for (int k = 0; k < m.phase_bins; ++k) {
        p.fn.push_back(m.mean_fn(i, k));
        p.ftau.push_back(m.mean_ftau(i, k));
      }
    data.wall_map = std::move(p);
  }
  return data;
}

// ------------------------------------------------------------ Fig. 10 ---

namespace {

struct Group {
  double mu, gamma;
  std::vector<const RunSummary*> runs;  // sorted by measured Phi
};

std::vector<Group> groups_by_mu(const std::vector<RunSummary>& runs) {
  std::vector<Group> groups;
  for (const auto& r : runs) {
    auto it = std::find_if(groups.begin(), groups.end(), [&](const Group& g) { return mu_key(g.mu) == mu_key(r.mu); });
    if (it == groups.end()) {
      groups.push_back({r.mu, r.gamma, {}});
      it = groups.end() - 1;
    }
    it->runs.push_back(&r);
  }
  for (auto& g : groups)
    std::stable_sort(g.runs.begin(), g.runs.end(), [](const RunSummary* a, const RunSummary* b) {
      const double pa = std::isfinite(a->Phi) ? a->Phi : a->nominal_Phi;
      const double pb = std::isfinite(b->Phi) ? b->Phi : b->nominal_Phi;
      return pa < pb;
    });
  std::sort(groups.begin(), groups.end(), [](const Group& a, const Group& b) { return a.mu < b.mu; });
  return groups;
}

double plotted_Phi(const RunSummary& r) { return std::isfinite(r.Phi) ? r.Phi : r.nominal_Phi; }

}  // namespace

std::vector<plots::QbarCurve> qbar_curves(const std::vector<RunSummary>& runs, const std::string& estimate) {
  std::vector<plots::QbarCurve> curves;
  for (const auto& g : groups_by_mu(runs)) {
    plots::QbarCurve c;
    c.mu = g.mu;
    for (const RunSummary* r : g.runs) {
      const double Phi = plotted_Phi(*r);
      double q = r->qbar, se = r->qbar_se;
      if (!estimate.empty()) {
        const auto it = std::find_if(r->estimates.begin(), r->estimates.end(),
                                     [&](const RunSummary::Estimate& e) { return e.name == estimate; });
        if (it == r->estimates.end()) continue;
        q = it->qbar;
        se = it->se;
      }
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
  for (const auto& [name, title] : {std::pair<const char*, const char*>{"transport", "transport: the grains' drift (the roll)"},
                                    {"eulerian-lab", "eulerian-lab: fixed boxes, lab v_z (the paper's Eq. 6)"}}) {
    auto curves = qbar_curves(runs, name);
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

// -------------------------------------------------------------- report ---

namespace {

struct Figure {
  std::string stem, caption;
  std::vector<std::string> files;  // relative to out_dir
  std::string error;
};

class FigureWriter {
 public:
  FigureWriter(fs::path out_dir, std::function<void(const std::string&)> warn)
      : out_(std::move(out_dir)), warn_(std::move(warn)) {}

  // Draws `stem` as PNG and SVG with draw(path).
  void draw(const std::string& stem, const std::string& caption, const std::function<void(const std::string&)>& fn,
            const std::vector<std::string>& exts = {".png", ".svg"}) {
    Figure f{stem, caption, {}, ""};
    for (const auto& ext : exts) {
      const std::string rel = "figures/" + stem + ext;
      try {
        fn((out_ / rel).string());
        f.files.push_back(rel);
      } catch (const std::exception& e) {
        f.error = e.what();
        warn_("figure " + stem + ext + " not drawn: " + e.what());
        break;
      }
    }
    figures_.push_back(std::move(f));
  }
  void skip(const std::string& stem, const std::string& why) { figures_.push_back({stem, "", {}, why}); }
  const std::vector<Figure>& figures() const { return figures_; }

 private:
  fs::path out_;
  std::function<void(const std::string&)> warn_;
  std::vector<Figure> figures_;
};

const char* kMagnitudes =
    "Magnitudes: the simulation's parameters are not tuned to the paper (DESIGN.md, \"Magnitudes\"). The paper's "
    "material table is not in our copy (reference/parameters.md gives the values used and why), so |Q̄| and the "
    "wall forces are reported as measured; compare signs, trends and zero crossings with the paper, not magnitudes.";

std::string qbar_text(const RunSummary& r) {
  return sig(r.qbar, 4) + " ± " + sig(r.qbar_se, 2) + " s⁻¹";
}

// The error's scan in words: "blocks of 3.2 s, 14 independent samples".
std::string scan_text(double block_time, double effective_samples) {
  if (!std::isfinite(effective_samples) || effective_samples <= 0) return "error scan n/a";
  return (std::isfinite(block_time) ? "blocks of " + sig(block_time, 2) + " s, " : std::string()) +
         num(effective_samples, 0) + " independent samples";
}

std::string verdict_sentence(const RunSummary& r) {
  std::ostringstream s;
  s << r.name << ": theory (Eq. 4 at the measured Φ = " << num(r.Phi, 3) << ", μ = " << sig(r.mu) << ", Γ = "
    << sig(r.gamma) << ") gives F̄τ/(mg) = " << signed_num(r.eq4_over_mg) << ", i.e. "
    << direction_words(r.theory_direction) << " drive; the simulation measures Q̄ = " << qbar_text(r) << " ("
    << r.qbar_source << ", " << num(r.significance, 1) << " standard errors; "
    << scan_text(r.qbar_block_time, r.qbar_effective_samples) << ")";
  if (r.verdict == Verdict::window_too_short) {
    s << ", but the window is too short for a claim on Q̄ (its error has not levelled off with enough blocks): "
         "the direction cannot be checked.";
  } else if (r.measured_direction == theory::Direction::none) {
    s << ", which is not significant convection: no convection measured, so the direction cannot be checked";
    if (r.theory_direction == theory::Direction::ccw || r.theory_direction == theory::Direction::cw)
      s << " (theory predicts " << theory::to_string(*r.theory_direction) << ")";
    s << ".";
  } else {
    s << " → " << direction_words(r.measured_direction) << " convection: " << to_string(r.verdict);
    if (r.verdict == Verdict::agree) s << " — theory and simulation give the same direction.";
    else if (r.verdict == Verdict::disagree) s << " — theory and simulation give opposite directions.";
    else s << ".";
  }
  return s.str();
}

void zero_crossing_section(Doc& doc, const std::vector<RunSummary>& runs, Json& out) {
  doc.h2("Zero crossings: theory Φ* vs the sign change of the measured Q̄(Φ)");
  doc.para(
      "Eq. 4 changes sign (+ to −, ccw to cw drive) at φ* = 2 atan(μΓ) when μΓ ≤ 1, else at π − asin(1/(μΓ)); as Q̄ "
      "this is a change from Q̄ < 0 below Φ* to Q̄ > 0 above it. The measured crossing is bracketed by adjacent runs "
      "(ordered by measured Φ) whose Q̄ are significant and of opposite sign, and placed by linear interpolation.");
  out = Json::array();
  std::vector<std::vector<std::string>> rows;
  for (const auto& g : groups_by_mu(runs)) {
    const std::vector<double> theory =
        g.gamma > 0 ? theory::zero_crossing_fractions(g.mu, g.gamma) : std::vector<double>{};
    std::string theory_text;
    for (const double p : theory) theory_text += (theory_text.empty() ? "" : ", ") + num(p, 4);
    if (theory_text.empty()) theory_text = "none";
    std::vector<QbarPoint> points;
    for (const RunSummary* r : g.runs) points.push_back({r->Phi, r->nominal_Phi, r->qbar, r->convection});
    const ZeroCrossingComparison z = compare_zero_crossings(points, theory);
    std::string measured, comparison;
    Json jm = Json::array();
    switch (z.outcome) {
      case CrossingOutcome::too_few_runs:
        measured = "too few runs (" + std::to_string(g.runs.size()) + ") to locate a sign change";
        comparison = "needs runs on both sides of Φ*";
        break;
      case CrossingOutcome::differ:
      case CrossingOutcome::not_spanned:
        measured = "no sign change of a significant Q̄ over Φ = " + num(z.Phi_low, 3) + " … " + num(z.Phi_high, 3) +
                   " (" + std::to_string(g.runs.size()) + " runs, " + std::to_string(z.significant) +
                   " with significant Q̄)";
        comparison = z.outcome == CrossingOutcome::differ
                         ? "theory's Φ* lies inside the range but no sign change was measured: they differ"
                         : "the runs do not span the theory's Φ*: too few runs to test it";
        break;
      case CrossingOutcome::sign_change:
        for (size_t k = 0; k < z.changes.size(); ++k) {
          const SignChange& c = z.changes[k];
          const std::string dir = c.ccw_to_cw ? "Q̄ < 0 → Q̄ > 0" : "Q̄ > 0 → Q̄ < 0";
          measured += (measured.empty() ? "" : "; ") + dir + " between Φ = " + num(c.from_Phi, 3) + " (" +
                      g.runs[c.from]->name + ") and " + num(c.to_Phi, 3) + " (" + g.runs[c.to]->name +
                      "), interpolated Φ ≈ " + num(c.interpolated_Phi, 3);
          jm.push_back({{"from_Phi", c.from_Phi}, {"to_Phi", c.to_Phi}, {"interpolated_Phi", c.interpolated_Phi},
                        {"sense", c.ccw_to_cw ? "ccw_to_cw" : "cw_to_ccw"}});
          std::string cmp;
          for (const CrossingOffset& o : z.offsets[k])
            cmp += (cmp.empty() ? "" : "; ") + std::string("Φ* = ") + num(o.theory_Phi, 4) +
                   (o.inside ? " lies inside the bracket" : " lies outside the bracket") + " (interpolated − Φ* = " +
                   signed_num(o.offset, 3) + ")";
          if (!c.ccw_to_cw) cmp += (cmp.empty() ? "" : "; ") + std::string("this sense (cw → ccw) is not one Eq. 4 has");
          comparison += (comparison.empty() ? "" : "; ") + (cmp.empty() ? std::string("theory has no crossing") : cmp);
        }
        break;
    }
    rows.push_back({sig(g.mu), sig(g.gamma), std::to_string(g.runs.size()), theory_text, measured, comparison});
    out.push_back({{"mu", g.mu}, {"Gamma", g.gamma}, {"runs", g.runs.size()}, {"theory_Phi", theory},
                   {"measured", jm}, {"measured_text", measured}, {"comparison", comparison}});
  }
  doc.table({"μ", "Γ", "runs", "theory Φ* (Eq. 4)", "measured sign change of Q̄", "comparison"}, rows);
}

void wall_drive_section(Doc& doc, const std::vector<RunSummary>& runs) {
  doc.h2("Measured tangential wall drive vs Eq. 4");
  doc.para(
      "Eq. 4 is a drive per grain at the wall: the wall friction while the drum rises minus the tangential weight "
      "while it descends, averaged over the period and integrated over the wetted arc 0 ≤ θ ≤ φ. It is measured as "
      "such (analysis/wall_drive_measure.h): per cylinder contact on the right half, the friction F_τ/(m_i g) in units "
      "of that grain's weight and the weight term −sin θ, averaged over the contacts and uniformly over the phase, "
      "times φ (Eq. 4's integral over the arc, one grain per radian); the halves split the period by the drum's "
      "velocity. Eq. 4's terms at the measured φ stand beside them: friction while rising ½μΓ sin(min(φ, π/2)), "
      "friction of the upper wall while descending −½μΓ(1 − sin φ) for φ > π/2, weight while descending "
      "−½(1 − cos φ) (−½ above π/2); Eq. 4 has no weight while rising. Errors: standard error over blocks of the "
      "run's block time. Verdict: the measured total against the sign of Eq. 4's, undecided within 3 standard errors "
      "of zero.");
  bool any = false;
  auto pm = [](double v, double se) { return signed_num(v) + " ± " + (std::isfinite(se) ? sig(se, 2) : "∞"); };
  for (const auto& r : runs) {
    if (!r.has_grain_drive) continue;
    any = true;
    doc.h3(r.name + " — wall drive per grain (" + r.grain_drive_source + ", " + std::to_string(r.grain_drive_blocks) +
           " blocks, " + num(r.grain_mean_contacts, 1) + " right-half wall contacts per step)");
    const theory::Direction measured_dir =
        std::isfinite(r.grain_total) ? theory::direction_of(r.grain_total) : theory::Direction::none;
    const double eq4_total = r.eq4_lift + r.eq4_push + r.eq4_gravity;
    doc.para("Measured total = " + pm(r.grain_total, r.grain_total_se) + " (" + direction_words(measured_dir) +
             "); Eq. 4 at φ = " + num(r.phi * 180 / std::numbers::pi, 1) + "° gives " + signed_num(eq4_total) + " (" +
             direction_words(r.theory_direction) + "): " +
             (r.grain_drive_verdict == "agree"      ? "the signs agree."
              : r.grain_drive_verdict == "disagree" ? "the signs disagree."
              : r.grain_drive_verdict == "window too short"
                  ? "window too short (the total's error has not levelled off over enough blocks: no claim)."
                  : "undecided (the measured total is not significant, or has no error bar)."));
    doc.table({"term (× φ, per wall grain, / mg)", "measured", "Eq. 4 at φ"},
              {{"friction, drum rising", signed_num(r.grain_friction_rise), signed_num(r.eq4_lift)},
               {"friction, drum descending", signed_num(r.grain_friction_descent), signed_num(r.eq4_push)},
               {"friction, whole period", pm(r.grain_friction, r.grain_friction_se),
                signed_num(r.eq4_lift + r.eq4_push)},
               {"weight −sin θ, drum rising", signed_num(r.grain_gravity_rise), "—"},
               {"weight −sin θ, drum descending", signed_num(r.grain_gravity_descent), signed_num(r.eq4_gravity)},
               {"weight, whole period", pm(r.grain_gravity, r.grain_gravity_se), signed_num(r.eq4_gravity)},
               {"total", pm(r.grain_total, r.grain_total_se), signed_num(eq4_total)}});
    if (!r.has_drive) continue;
    // The θ profile of the wall-force map; its summed column is the older measure.
    std::vector<std::vector<std::string>> rows;
    for (size_t k = 0; k < r.drive_theta.size(); ++k) {
      if (r.drive_rows[k] == 0) continue;
      const double deg = r.drive_theta[k] * 180 / std::numbers::pi;
      rows.push_back({num(deg, 1), signed_num(r.drive_per_contact[k]), signed_num(-std::sin(r.drive_theta[k])),
                      signed_num(r.drive_total[k]), std::to_string(r.drive_rows[k]),
                      r.drive_theta[k] <= r.phi ? "yes" : "no"});
    }
    if (!rows.empty()) {
      doc.para("Profile over θ (wall-force map, " + r.wall_map_source + ", " + num(r.wall_periods, 1) +
               " periods). The summed friction on all wall grains of a bin (older measure, in mean grain weights) is "
               "counterclockwise from statics alone — wall friction holds the bed up against its weight — and is not "
               "Eq. 4's quantity; its right-half sum is " + signed_num(r.drive_right_half_total) + ".");
      doc.table({"θ [°]", "friction per contact F_τ/(mg)", "weight −sin θ", "summed F_τ / (m̄g)", "rows",
                 "θ ≤ φ (wetted)"},
                rows);
    }
  }
  if (!any)
    doc.para(
        "No run has a measured wall drive (LAMMPS dumps carry no wall contacts; drumseg files need the in-situ "
        "wall-drive blocks or output.wall_sample_interval > 0): it cannot be compared with Eq. 4.");
}

std::vector<std::vector<std::string>> run_rows(const RunSummary& r) {
  std::vector<std::vector<std::string>> rows = {
      {"file", r.path + " (" + r.format + ")"},
      {"case", r.name},
      {"grains", std::to_string(r.heavy) + " heavy + " + std::to_string(r.light) + " light"},
      {"Φ nominal", num(r.nominal_Phi, 3) + " (" + r.nominal_Phi_source + ")"},
      {"Φ measured", num(r.Phi, 4) + " (φ = " + num(r.phi * 180 / std::numbers::pi, 1) + "°, H_f = " +
                         num(r.fill_height * 1e3, 1) + " mm)"},
      {"μ (grain–wall)", sig(r.mu)},
      {"Γ", sig(r.gamma)},
      {"window", num(r.t_from, 3) + " … " + num(r.t_to, 3) + " s" +
                     (r.window_source.empty() ? "" : ", from the " + r.window_source) + " (" +
                     std::to_string(r.window_frames) + " of " +
                     std::to_string(r.frames) + " frames; file " + num(r.t_first, 3) + " … " + num(r.t_last, 3) +
                     " s)"},
      {"theory F̄τ/(mg) at measured Φ", signed_num(r.eq4_over_mg)},
      {"theory direction", direction_words(r.theory_direction)},
      {"drive / buoyancy ratio", num(r.drive_buoyancy_ratio, 3) + " (ρ_h = " + sig(r.rho_heavy) + ", ρ_l = " +
                                     sig(r.rho_light) + " kg/m³, " + r.density_source + ")"},
      {"Q̄ ± se", qbar_text(r) + " (" + r.qbar_source + ")"},
      {"Q̄⁺", sig(r.qbar_plus, 4) + " s⁻¹"},
      {"Q̄⁻", sig(r.qbar_minus, 4) + " s⁻¹"},
  };
  for (const auto& e : r.estimates) {
    std::string text = sig(e.qbar, 4) + " ± " + sig(e.se, 2) + " s⁻¹ (Q̄⁺ " + sig(e.plus, 4) + ", Q̄⁻ " +
                       sig(e.minus, 4) + ", " + std::to_string(e.samples) + " samples" +
                       (e.source.empty() ? "" : ", " + e.source) + "; " +
                       scan_text(e.block_time, e.effective_samples) + "; " + e.claim + ")";
    if (std::isfinite(e.minus_transport))
      text += "; − transport = " + sig(e.minus_transport, 4) + " ± " + sig(e.minus_transport_se, 2) + " s⁻¹";
    rows.push_back({"estimate: " + e.name, text});
  }
  if (r.legacy_in_situ)
    rows.push_back({"in-situ flow rate", "older file: its mixed-frame in-situ Q̄ (drum boxes, lab v_z) is ignored; "
                                         "the Eulerian estimates come from the frames"});
  rows.push_back({"significance", num(r.significance, 1) + " se; column speed u_c = " + sig(r.column_speed, 3) +
                                      " m/s; Q̄ " + r.qbar_claim + " (" +
                                      scan_text(r.qbar_block_time, r.qbar_effective_samples) + "); convection " +
                                      (r.convection ? "significant" : "not significant")});
  rows.push_back({"label", r.label});
  rows.push_back({"reason", r.reason});
  rows.push_back({"indices", "I_v = " + num(r.vertical, 3) + ", I_r = " + num(r.radial, 3) + ", I_e = " +
                                 num(r.eyes, 3)});
  rows.push_back({"measured direction", direction_words(r.measured_direction)});
  rows.push_back({"theory vs simulation", to_string(r.verdict)});
  if (const PaperCase* c = paper_case_near(r.nominal_Phi))
    rows.push_back({"paper (case " + c->name() + ", Φ = " + num(c->Phi, 2) + ")",
                    std::string(c->pattern) + ", Q̄ = " + sig(c->qbar, 5) + " s⁻¹, convection " +
                        theory::to_string(c->convection)});
  return rows;
}

// Wall time and throughput of each drumseg run, from its /parameters.
void time_to_result_section(Doc& doc, const std::vector<RunSummary>& runs) {
  doc.h2("Time to result");
  doc.para("Per drumseg run, from the file's /parameters: the fill (pour, settle and, for a target Φ, the attempts) "
           "and the vibrated run, on the machine that made it. Dumps carry no timing.");
  std::vector<std::vector<std::string>> rows;
  for (const auto& r : runs) {
    if (r.format != "drumseg-hdf5") continue;
    auto get = [&](const char* k) {
      const auto it = r.parameters.find(k);
      return it == r.parameters.end() ? std::string("n/a") : it->second;
    };
    auto number = [&](const char* k, int digits) {
      try {
        return sig(std::stod(get(k)), digits);
      } catch (const std::exception&) {
        return std::string("n/a");
      }
    };
    rows.push_back({r.name, std::to_string(r.heavy + r.light), number("run.duration", 4), number("fill.wall_seconds", 3),
                    number("run.wall_seconds", 4), number("run.particle_steps_per_second", 3), get("run.threads")});
  }
  if (rows.empty()) doc.para("No drumseg run among the inputs.");
  else
    doc.table({"case", "N", "simulated [s]", "fill wall [s]", "run wall [s]", "particle-steps/s", "threads"}, rows);
}

// Each LAMMPS/LIGGGHTS dump next to the drumseg runs of the same μ and
// nominal Φ (within 0.03): mass centres, Q̄ and the label side by side.
void peer_section(Doc& doc, const std::vector<RunSummary>& runs) {
  std::vector<std::vector<std::string>> rows;
  for (const auto& peer : runs) {
    if (peer.format != "lammps-dump") continue;
    // The drumseg run a dump was exported from: its name prefixes the dump's
    // (export's case.name convention, e.g. phi060_mu028 -> phi060_mu028_lammps);
    // without one, every drumseg run of the same mu and Phi (within 0.03).
    auto named = [&](const RunSummary& own) { return peer.name.rfind(own.name + "_", 0) == 0; };
    const bool any_named = std::any_of(runs.begin(), runs.end(), [&](const RunSummary& own) {
      return own.format == "drumseg-hdf5" && named(own);
    });
    for (const auto& own : runs) {
      if (own.format != "drumseg-hdf5" || mu_key(own.mu) != mu_key(peer.mu)) continue;
      if (any_named ? !named(own)
                    : !(std::abs(own.nominal_Phi - peer.nominal_Phi) <= 0.03 || std::abs(own.Phi - peer.Phi) <= 0.03))
        continue;
      auto strobe = [](const RunSummary& r) {
        for (const auto& e : r.estimates)
          if (e.name == "transport") return sig(e.qbar, 4) + " ± " + sig(e.se, 2);
        return std::string("n/a");
      };
      auto row = [&](const RunSummary& r) {
        return std::vector<std::string>{r.name, r.format == "lammps-dump" ? "LAMMPS" : "drumseg",
                                        std::to_string(r.heavy + r.light), num(r.Phi, 3),
                                        num(r.t_from, 1) + " … " + num(r.t_to, 1),
                                        num(r.z_heavy * 1e3, 2), num(r.z_light * 1e3, 2), num(r.x_heavy * 1e3, 2),
                                        num(r.x_light * 1e3, 2), qbar_text(r) + " (" + r.qbar_source + ")",
                                        strobe(r), r.label, theory::to_string(r.measured_direction)};
      };
      rows.push_back(row(own));
      rows.push_back(row(peer));
      const bool same_sign = own.measured_direction == peer.measured_direction;
      // Transport sense: Q̄ < 0 ccw, > 0 cw, when significant
      // (analysis/significance.h); "window too short" when it cannot say.
      auto strobe_sense = [](const RunSummary& r) {
        for (const auto& e : r.estimates) {
          if (e.name != "transport") continue;
          if (e.claim == "significant") return std::string(e.qbar < 0 ? "ccw" : "cw");
          if (e.claim == "window too short") return e.claim;
        }
        return std::string("none");
      };
      const std::string ss = strobe_sense(own), sp = strobe_sense(peer);
      rows.push_back({"→", same_sign ? "agree" : "disagree", "", "", "", "", "", "", "", "",
                      ss == sp ? "same (" + ss + ")" : "differ (" + ss + " vs " + sp + ")",
                      own.label == peer.label ? "same label" : "labels differ",
                      same_sign ? "same convection" : "convection differs"});
    }
  }
  if (rows.empty()) return;
  doc.h2("Cross-check with a peer code");
  doc.para("A LAMMPS/LIGGGHTS dump of the same drum (same contact constants, deck from `drumseg export lammps`) next "
           "to the drumseg run of the same μ and Φ: window means of the mass centres [mm], the Q̄ ± se each is "
           "judged by (--flow; the Eulerian ones of a drumseg run come from its in-situ accumulators, a dump's from "
           "its frames), the transport Q̄ of both (from the frames of both: the like-for-like comparison) and "
           "the label; Fig. 5 shows both species' mass centres of both runs over time.");
  doc.table({"run", "code", "N", "Φ measured", "window [s]", "z̄_h", "z̄_l", "x̄_h", "x̄_l", "Q̄ ± se (used)",
             "Q̄ transport", "label", "convection"},
            rows);
}

void provenance_section(Doc& doc, const std::vector<RunSummary>& runs) {
  doc.h2("Parameters and provenance");
  for (const auto& r : runs) {
    doc.h3(r.name + " — " + r.path);
    auto get = [&](const char* k) {
      const auto it = r.parameters.find(k);
      return it == r.parameters.end() ? std::string("n/a") : it->second;
    };
    std::vector<std::string> items = {
        "format: " + r.format,
        "drumseg version (file): " + (r.drumseg_version.empty() ? std::string("n/a") : r.drumseg_version),
        "file date (modified): " + (r.file_date.empty() ? std::string("n/a") : r.file_date),
    };
    if (r.format == "drumseg-hdf5") {
      items.push_back("fill: measured Φ " + get("fill.measured_Phi") + ", settle time " + get("fill.settle_time") +
                      " s, settled " + get("fill.settled") + ", wall seconds " + get("fill.wall_seconds"));
      items.push_back("run: wall seconds " + get("run.wall_seconds") + ", particle-steps/s " +
                      get("run.particle_steps_per_second") + ", threads " + get("run.threads"));
    }
    doc.list(items);
    // Three key/value pairs per row, in key order down the columns.
    const std::vector<std::pair<std::string, std::string>> kv(r.parameters.begin(), r.parameters.end());
    const size_t per_column = (kv.size() + 2) / 3;
    std::vector<std::vector<std::string>> rows;
    for (size_t i = 0; i < per_column; ++i) {
      std::vector<std::string> row;
      for (size_t c = 0; c < 3; ++c) {
        const size_t k = c * per_column + i;
        row.push_back(k < kv.size() ? kv[k].first : "");
        row.push_back(k < kv.size() ? kv[k].second : "");
      }
      rows.push_back(std::move(row));
    }
    if (rows.empty()) doc.para("The file carries no parameters.");
    else doc.table({"parameter", "value", "parameter", "value", "parameter", "value"}, rows);
  }
}

}  // namespace

void write_report(const std::vector<std::string>& runs, const std::string& out_dir, const ReportOptions& o) {
  const auto warn = o.warn ? o.warn : [](const std::string& m) { std::cerr << "warning: " << m << "\n"; };
  const auto note = o.note ? o.note : [](const std::string&) {};
  if (runs.empty()) throw std::invalid_argument("no run given");
  if (out_dir.empty()) throw std::invalid_argument("no output directory given");
  const fs::path out(out_dir);
  if (fs::exists(out) && !fs::is_directory(out)) throw std::invalid_argument(out_dir + " is not a directory");
  if (fs::exists(out) && !fs::is_empty(out) && !o.force)
    throw std::invalid_argument("output directory " + out_dir +
                                " exists and is not empty; pass --force to overwrite its files");
  for (const auto& r : runs)
    if (!fs::exists(r)) throw std::invalid_argument(r + ": no such file");

  // Analyse everything before writing anything.
  std::vector<RunData> data;
  std::vector<RunSummary> summaries;
  bool animated = false;
  for (const auto& path : runs) {
    if (looks_like_json(path)) {
      std::vector<RunSummary> runs_of_json = read_report_json(path);
      for (auto& d : read_report_figure_data(path, runs_of_json)) data.push_back(std::move(d));
      for (auto& s : runs_of_json) summaries.push_back(std::move(s));
      note(path + ": " + "runs read from a report.json");
      continue;
    }
    note("analysing " + path);
    const bool anim = o.animation && !animated;
    data.push_back(collect_run(path, o, anim));
    animated = animated || anim;
    summaries.push_back(data.back().summary);
  }

  fs::create_directories(out / "figures");
  for (const char* stem : {"fig3b_snapshots", "fig5_mass_centres", "fig6_wall_force_maps", "fig8b_theory",
                           "fig9_flow_rates", "fig10_qbar_vs_phi", "animation"})
    for (const char* ext : {".png", ".svg", ".gif"}) fs::remove(out / "figures" / (std::string(stem) + ext));

  // Figures.
  FigureWriter figs(out, warn);
  const double R = data.empty() ? 0.05 : data.front().drum_radius;
  auto first_n = [](size_t n, size_t limit) { return std::min(n, limit); };
  if (!data.empty()) {
    std::vector<plots::Snapshot> panels;
    for (size_t k = 0; k < first_n(data.size(), 8); ++k) panels.push_back(data[k].last_frame);
    figs.draw("fig3b_snapshots",
              "Fig. 3b: front view of the last frame of each run (pale: light glass, dark: heavy steel)" +
                  std::string(data.size() > 8 ? "; the first 8 runs" : ""),
              [&](const std::string& p) { plots::plot_snapshots(p, panels, R); });
  } else {
    figs.skip("fig3b_snapshots", "no trajectory among the runs");
  }
  {
    std::vector<plots::MassCentreSeries> series;
    std::vector<std::vector<plots::GrainTrack>> tracks;
    for (const auto& d : data) {
      if (series.size() == 6) break;
      if (d.centres.t.size() < 2) continue;
      series.push_back(d.centres);
      std::vector<plots::GrainTrack> t;
      for (const auto& g : d.tracks)
        if (!g.x.empty() && t.size() < 6) t.push_back(g);
      tracks.push_back(std::move(t));
    }
    if (!series.empty())
      figs.draw("fig5_mass_centres",
                "Fig. 5: mass centres z̄ and x̄ of heavy (solid) and light (open) grains vs time, and a few grain "
                "tracks over the analysis window" +
                    std::string(data.size() > 6 ? "; the first 6 runs" : ""),
                [&](const std::string& p) { plots::plot_mass_centres(p, series, tracks, R); });
    else
      figs.skip("fig5_mass_centres", data.empty() ? "no trajectory among the runs" : "fewer than 2 frames per run");
  }
  {
    std::vector<plots::WallForceMap> maps;
    for (const auto& d : data)
      if (d.wall_map && maps.size() < 6) maps.push_back(*d.wall_map);
    if (!maps.empty())
      figs.draw("fig6_wall_force_maps",
                "Fig. 6: phase-averaged normal and tangential wall forces vs wall angle θ and time t/T (runs with a "
                "wall-force map)",
                [&](const std::string& p) { plots::plot_wall_force_maps(p, maps); });
    else
      figs.skip("fig6_wall_force_maps",
                "no run has a wall-force map (dumps carry none; drumseg files need wall samples or in-situ maps)");
  }
  {
    std::vector<double> mus = {0.1, 0.28};  // the paper's, then the runs'
    for (const auto& s : summaries)
      if (std::none_of(mus.begin(), mus.end(), [&](double m) { return mu_key(m) == mu_key(s.mu); }) && mus.size() < 6)
        mus.push_back(s.mu);
    std::sort(mus.begin(), mus.end());
    const double gamma = summaries.front().gamma;
    figs.draw("fig8b_theory",
              "Fig. 8b: Eq. 4 mean tangential wall drive F̄τ/(mg) vs filling angle φ at Γ = " + sig(gamma) +
                  " for the paper's μ = 0.1, 0.28 and the runs' μ, with its zero crossings",
              [&](const std::string& p) { plots::plot_fig8b(p, mus, gamma); });
  }
  {
    std::vector<plots::FlowRateSeries> series;
    std::string boxes;
    for (const auto& d : data) {
      if (!d.flow || series.size() == 8) continue;
      series.push_back(*d.flow);
      boxes += (boxes.empty() ? "" : "; ") + d.summary.name + ": j = " + std::to_string(d.box_bottom) + ", " +
               std::to_string(d.box_middle) + ", " + std::to_string(d.box_top);
    }
    if (!series.empty())
      figs.draw("fig9_flow_rates",
                "Fig. 9: local flow rate Q_z,j (eulerian-lab: boxes fixed in the lab, lab v_z) of the bottom, middle "
                "and top (surface) subregions over the last frames of the window, with its Q̄⁺ (dashed), Q̄⁻ "
                "(dash-dot) and the drum position (" +
                    boxes + ")",
                [&](const std::string& p) { plots::plot_flow_rates(p, series); });
    else
      figs.skip("fig9_flow_rates", data.empty() ? "no trajectory among the runs" : "fewer than 2 frames in a window");
  }
  {
    const auto panels = qbar_panels(summaries);
    const auto letters = qbar_letters(summaries);
    if (!panels.empty())
      figs.draw("fig10_qbar_vs_phi",
                "Fig. 10: Q̄ ± se vs measured Φ, one curve per μ, the transport (the roll) and the paper's Eq. 6 "
                "(eulerian-lab) side by side, with the theory's zero crossings Φ* (dashed); letters mark runs at "
                "the paper's cases A–D",
                [&](const std::string& p) { plots::plot_qbar_panels(p, panels, letters); });
    else
      figs.skip("fig10_qbar_vs_phi", "no run has a finite Q̄ and Φ");
  }
  if (o.animation) {
    const RunData* first = nullptr;
    for (const auto& d : data)
      if (!d.animation.empty()) {
        first = &d;
        break;
      }
    if (first)
      figs.draw("animation",
                "Animation of " + first->summary.name + " (" + std::to_string(first->animation.size()) + " frames)",
                [&](const std::string& p) { plots::animate_snapshots(p, first->animation, R, o.animation_delay); },
                {".gif"});
    else
      figs.skip("animation", "no trajectory among the runs");
  }

  // The document.
  Doc doc;
  const std::string generated = now_iso();
  doc.h1("drumseg report: theory (Eq. 4 + Eq. 5) vs simulation");
  doc.para("Generated " + generated + " by drumseg " + kVersion + " from " + std::to_string(summaries.size()) +
           " run" + (summaries.size() == 1 ? "" : "s") + ". Analysis window: " +
           (std::isnan(o.analysis.t_from) ? std::string("from each run's steady-state time (mass centres without drift, "
                                                         "analysis/steady_state.h), the last half of a run without one")
                                           : "from " + sig(o.analysis.t_from) + " s") +
           (std::isnan(o.analysis.t_to) ? "" : " to " + sig(o.analysis.t_to) + " s") + ".");
  doc.para(kMagnitudes);
  doc.para(
      "Signs: F̄τ > 0 is a counterclockwise (ccw) drive on the right half of the drum; Q̄ > 0 is upward flow at the "
      "centre = clockwise (cw) convection, Q̄ < 0 counterclockwise. Theory and simulation agree when theory says ccw "
      "and Q̄ < 0 is significant, or theory says cw and Q̄ > 0 is significant; when Q̄ is not significant (the "
      "classifier's convection test) the report says \"no convection measured\". Significant: |Q̄| ≥ " +
      sig(o.thresholds.significance) + " standard errors, the error from a blocking scan of the Q̄ series (block "
      "length doubled until the error levels off, analysis/blocking.h); when it does not level off while at least " +
      std::to_string(o.analysis.blocks) + " blocks remain the window is too short for any claim, and the report "
      "says \"window too short\".");

  doc.h2("Summary");
  {
    std::vector<std::vector<std::string>> rows;
    for (const auto& r : summaries) {
      std::string paper = "—", vs_paper = "—";
      if (const PaperCase* c = paper_case_near(r.nominal_Phi)) {
        paper = c->name() + ": " + c->pattern + ", Q̄ = " + sig(c->qbar, 5);
        vs_paper = std::string(r.label == c->pattern ? "pattern same" : "pattern differs") + "; " +
                   (r.measured_direction == c->convection ? "convection same" : "convection differs");
      }
      rows.push_back({r.name, std::to_string(r.heavy + r.light), num(r.nominal_Phi, 3), num(r.Phi, 3), sig(r.mu), sig(r.gamma),
                      signed_num(r.eq4_over_mg), analysis::direction_text(r.theory_direction),
                      num(r.drive_buoyancy_ratio, 3), qbar_text(r), r.label, to_string(r.verdict), paper, vs_paper});
    }
    doc.table({"case", "N", "Φ nominal / target", "Φ measured", "μ", "Γ", "F̄τ/(mg) Eq. 4", "theory", "drive/buoyancy",
               "Q̄ ± se", "label", "theory vs simulation", "paper (case: pattern, Q̄ s⁻¹)", "vs paper"},
              rows);
    std::vector<std::string> sentences;
    for (const auto& r : summaries) sentences.push_back(verdict_sentence(r));
    doc.list(sentences);
  }

  doc.h2("Runs");
  for (const auto& r : summaries) {
    doc.h3(r.name);
    doc.table({"quantity", "value"}, run_rows(r));
  }

  doc.h2("The paper's reference values");
  doc.para(std::string("Paper values (shared/reference/paper_values.json) next to our runs of the same nominal Φ. ") +
           "Our magnitudes are not tuned to the paper's; compare the pattern and the sign of Q̄.");
  {
    std::vector<std::vector<std::string>> rows;
    for (const auto& c : paper_cases()) {
      std::string ours;
      for (const auto& r : summaries)
        if (paper_case_near(r.nominal_Phi) == &c)
          ours += (ours.empty() ? "" : "; ") + r.name + ": " + r.label + ", Q̄ = " + qbar_text(r) + " at Φ = " +
                  num(r.Phi, 3) + " (μ = " + sig(r.mu) + ")";
      if (ours.empty()) ours = "no run at this nominal Φ";
      rows.push_back({c.name(), num(c.Phi, 2), std::to_string(c.n_heavy) + " + " + std::to_string(c.n_light),
                      c.pattern, theory::to_string(c.convection), sig(c.qbar, 6), ours});
    }
    doc.table({"case", "Φ", "N_h + N_l", "paper pattern", "paper convection", "paper Q̄ [s⁻¹]", "ours"}, rows);
  }

  Json zero_json;
  zero_crossing_section(doc, summaries, zero_json);
  peer_section(doc, summaries);
  time_to_result_section(doc, summaries);
  wall_drive_section(doc, summaries);

  doc.h2("Figures");
  Json fig_json = Json::object();
  std::vector<std::string> not_drawn;
  for (const auto& f : figs.figures()) {
    if (f.files.empty()) {
      not_drawn.push_back(f.stem + ": " + f.error);
      fig_json[f.stem] = {{"files", Json::array()}, {"not_drawn", f.error}};
      continue;
    }
    std::string shown = f.files.front(), extra;
    for (size_t k = 1; k < f.files.size(); ++k) extra += (extra.empty() ? "" : ", ") + f.files[k];
    doc.figure(shown, f.caption, extra);
    fig_json[f.stem] = {{"files", f.files}};
    if (!f.error.empty()) {
      not_drawn.push_back(f.stem + " (partly): " + f.error);
      fig_json[f.stem]["error"] = f.error;
    }
  }
  if (!not_drawn.empty()) {
    doc.para("Figures not drawn:");
    doc.list(not_drawn);
  }

  provenance_section(doc, summaries);

  // Files.
  auto write_file = [&](const fs::path& p, const std::string& text) {
    std::ofstream f(p, std::ios::binary);
    f << text;
    if (!f) throw std::runtime_error("cannot write " + p.string());
  };
  write_file(out / "report.md", doc.markdown());
  write_file(out / "report.html", doc.html(out, "drumseg report"));
  Json j;
  j["drumseg_report"] = 1;
  j["generated"] = generated;
  j["drumseg_version"] = kVersion;
  j["magnitudes"] = kMagnitudes;
  j["window"] = {{"from", json_number(o.analysis.t_from)}, {"to", json_number(o.analysis.t_to)},
                 {"default", "last half of each file"}};
  Json rj = Json::array();
  for (const auto& s : summaries) rj.push_back(to_json(s));
  j["runs"] = std::move(rj);
  j["zero_crossings"] = std::move(zero_json);
  Json pj = Json::array();
  for (const auto& c : paper_cases())
    pj.push_back({{"case", c.name()}, {"Phi", c.Phi}, {"N_heavy", c.n_heavy}, {"N_light", c.n_light},
                  {"pattern", c.pattern}, {"convection", theory::to_string(c.convection)}, {"Qbar_s-1", c.qbar}});
  j["paper_reference"] = std::move(pj);
  j["figures"] = std::move(fig_json);
  Json fd = Json::array();
  for (const auto& d : data) fd.push_back(figure_data_json(d));
  j["figure_data"] = std::move(fd);
  // Compact: the decimated figure arrays of a 20-run sweep are 4 MB (6.5 MB
  // indented); report.md is the human-readable view.
  write_file(out / "report.json", j.dump() + "\n");
}

}  // namespace drumseg::app
