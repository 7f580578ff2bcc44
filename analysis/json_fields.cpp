#include "json_fields.h"

namespace drumseg::analysis {

namespace {

const nlohmann::json& present(const nlohmann::json& j, const char* key) {
  if (!j.is_object()) throw FieldError(key, std::string("expected an object around it, got ") + j.type_name());
  if (!j.contains(key)) throw FieldError(key, "missing");
  return j.at(key);
}

FieldError wrong(const char* key, const char* expected, const nlohmann::json& v) {
  return FieldError(key, std::string("expected ") + expected + ", got " + v.type_name());
}

}  // namespace

nlohmann::ordered_json json_numbers(const std::vector<double>& v) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (const double x : v) a.push_back(json_number(x));
  return a;
}

double number_value(const nlohmann::json& v, const std::string& field) {
  if (v.is_null()) return std::numeric_limits<double>::quiet_NaN();
  if (v.is_number()) return v.get<double>();
  if (v.is_string() && v.get<std::string>() == "inf") return std::numeric_limits<double>::infinity();
  throw FieldError(field, std::string("expected a number (or null, \"inf\"), got ") +
                              (v.is_string() ? "\"" + v.get<std::string>() + "\"" : v.type_name()));
}

double number(const nlohmann::json& j, const char* key) { return number_value(present(j, key), key); }

double number_or(const nlohmann::json& j, const char* key, double fallback) {
  return j.is_object() && j.contains(key) ? number(j, key) : fallback;
}

std::string text(const nlohmann::json& j, const char* key) {
  const auto& v = present(j, key);
  if (!v.is_string()) throw wrong(key, "a string", v);
  return v.get<std::string>();
}

std::string text_or(const nlohmann::json& j, const char* key, const std::string& fallback) {
  return j.is_object() && j.contains(key) ? text(j, key) : fallback;
}

long integer(const nlohmann::json& j, const char* key) {
  const auto& v = present(j, key);
  if (!v.is_number_integer()) throw wrong(key, "an integer", v);
  return v.get<long>();
}

bool boolean(const nlohmann::json& j, const char* key) {
  const auto& v = present(j, key);
  if (!v.is_boolean()) throw wrong(key, "true or false", v);
  return v.get<bool>();
}

bool boolean_or(const nlohmann::json& j, const char* key, bool fallback) {
  return j.is_object() && j.contains(key) ? boolean(j, key) : fallback;
}

std::vector<double> numbers(const nlohmann::json& j, const char* key) {
  const auto& a = present(j, key);
  if (!a.is_array()) throw wrong(key, "an array", a);
  std::vector<double> out;
  for (size_t k = 0; k < a.size(); ++k) out.push_back(number_value(a[k], std::string(key) + "[" + std::to_string(k) + "]"));
  return out;
}

void to_json(nlohmann::ordered_json& j, const MassCentres& c) {
  j = {{"z_heavy", json_number(c.z_heavy)},
       {"z_light", json_number(c.z_light)},
       {"x_heavy", json_number(c.x_heavy)},
       {"x_light", json_number(c.x_light)}};
}

void from_json(const nlohmann::json& j, MassCentres& c) {
  c.z_heavy = number(j, "z_heavy");
  c.z_light = number(j, "z_light");
  c.x_heavy = number(j, "x_heavy");
  c.x_light = number(j, "x_light");
  c.n_heavy = c.n_light = 0;
}

void to_json(nlohmann::ordered_json& j, const Filling& f) {
  j = {{"H_f_m", json_number(f.height)},
       {"phi_rad", json_number(f.phi)},
       {"Phi_measured", json_number(f.Phi)},
       {"Phi_nominal", json_number(f.nominal_Phi)},
       {"Phi_nominal_source", f.nominal_Phi_source},
       {"wall_grains", f.wall_grains}};
}

void from_json(const nlohmann::json& j, Filling& f) {
  f.height = number(j, "H_f_m");
  f.phi = number(j, "phi_rad");
  f.Phi = number(j, "Phi_measured");
  f.nominal_Phi = number(j, "Phi_nominal");
  f.nominal_Phi_source = text(j, "Phi_nominal_source");
  f.wall_grains = integer(j, "wall_grains");
}

void to_json(nlohmann::ordered_json& j, const SegregationIndices& s) {
  j = {{"vertical", json_number(s.vertical)},
       {"radial", json_number(s.radial)},
       {"eyes", json_number(s.eyes)},
       {"eye_symmetry", json_number(s.eye_symmetry)}};
}

void from_json(const nlohmann::json& j, SegregationIndices& s) {
  s.vertical = number(j, "vertical");
  s.radial = number(j, "radial");
  s.eyes = number(j, "eyes");
  s.eye_symmetry = number_or(j, "eye_symmetry", std::numeric_limits<double>::quiet_NaN());
}

const char* to_string(WindowSource w) {
  switch (w) {
    case WindowSource::given: return "given";
    case WindowSource::steady_state: return "steady state";
    case WindowSource::second_half: return "second half";
  }
  return "";
}

std::optional<WindowSource> window_source_from(const std::string& text) {
  for (const WindowSource w : {WindowSource::given, WindowSource::steady_state, WindowSource::second_half})
    if (text == to_string(w)) return w;
  return std::nullopt;
}

void to_json(nlohmann::ordered_json& j, const TimeWindow& t) {
  j = {{"first", t.first},
       {"last", t.last},
       {"from", t.from},
       {"to", t.to},
       {"window_source", t.source ? to_string(*t.source) : ""}};
}

void from_json(const nlohmann::json& j, TimeWindow& t) {
  t.first = number(j, "first");
  t.last = number(j, "last");
  t.from = number(j, "from");
  t.to = number(j, "to");
  t.source.reset();
  const std::string w = text_or(j, "window_source", "");
  if (w.empty()) return;
  t.source = window_source_from(w);
  if (!t.source) throw FieldError("window_source", "\"" + w + "\" is not one of given, steady state, second half");
}

}  // namespace drumseg::analysis
