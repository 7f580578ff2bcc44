#include "figure_data.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

#include "json_numbers.h"
#include "thin.h"
#include "theory/paper_parameters.h"

namespace drumseg::report {

using Json = nlohmann::ordered_json;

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

// The figures' heavy-or-not as the file's species ids (sim/species.h), which
// report.json's figure data stores, and back.
int species_id(bool heavy) { return heavy ? sim::kHeavy : sim::kLight; }

std::vector<int> species_ids(const std::vector<bool>& heavy) {
  std::vector<int> ids;
  for (const bool h : heavy) ids.push_back(species_id(h));
  return ids;
}

bool is_heavy(int id) {
  if (id != sim::kHeavy && id != sim::kLight)
    throw std::runtime_error("figure data: bad species " + std::to_string(id));
  return id == sim::kHeavy;
}

}  // namespace

Json figure_data_json(const RunData& d) {
  Json j;
  j["file"] = d.summary.path;
  j["drum_radius_m"] = d.drum_radius;
  j["last_frame"] = {{"title", d.last_frame.title},
                     {"x", short_array(d.last_frame.x, d.last_frame.x.size())},
                     {"z", short_array(d.last_frame.z, d.last_frame.z.size())},
                     {"species", species_ids(d.last_frame.heavy)},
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
    tracks.push_back({{"label", t.label}, {"species", species_id(t.heavy)}, {"x", short_array(t.x, kTrack)},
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
  if (d.flow_field) {
    const plots::FlowFieldMap& m = *d.flow_field;
    const size_t n = m.ux.size();
    j["flow_field"] = {{"title", m.title},        {"nx", m.nx},
                       {"nz", m.nz},              {"cell_m", m.cell},
                       {"x0_m", m.x0},            {"z0_m", m.z0},
                       {"ux", short_array(m.ux, n)}, {"uz", short_array(m.uz, n)},
                       {"grains", short_array(m.grains, n)}, {"heavy_share", short_array(m.heavy_share, n)}};
  }
  return j;
}

namespace {

RunData figure_data_from_json(const nlohmann::json& j, RunSummary summary) {
  RunData d;
  d.summary = std::move(summary);
  d.drum_radius = j.value("drum_radius_m", theory::kPaperDrumRadius);
  const auto& f = j.at("last_frame");
  d.last_frame.title = f.value("title", "");
  d.last_frame.x = doubles_of(f, "x");
  d.last_frame.z = doubles_of(f, "z");
  for (const int id : f.at("species").get<std::vector<int>>()) d.last_frame.heavy.push_back(is_heavy(id));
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
    g.heavy = is_heavy(t.value("species", static_cast<int>(sim::kLight)));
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
  if (j.contains("flow_field")) {
    const auto& m = j.at("flow_field");
    plots::FlowFieldMap f;
    f.title = m.value("title", "");
    f.nx = m.value("nx", 0);
    f.nz = m.value("nz", 0);
    f.cell = m.value("cell_m", 0.0);
    f.x0 = m.value("x0_m", 0.0);
    f.z0 = m.value("z0_m", 0.0);
    f.ux = doubles_of(m, "ux");
    f.uz = doubles_of(m, "uz");
    f.grains = doubles_of(m, "grains");
    f.heavy_share = doubles_of(m, "heavy_share");
    d.flow_field = std::move(f);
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


}  // namespace drumseg::report
