// JSON both ways, field by field, for drumseg's output files (summary.json,
// report.json). Written: NaN as null, an infinite standard error as "inf".
// Read: a missing required field or a field of the wrong type throws
// FieldError naming the field's path, e.g.
//   time_s.first: expected a number, got string
// (a struct's from_json reads its fields with these; field() prefixes the
// enclosing key, so nested structs name the whole path).
#pragma once

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "bed_measures.h"
#include "segregation.h"
#include "time_window.h"

namespace drumseg::analysis {

class FieldError : public std::invalid_argument {
 public:
  FieldError(std::string field, const std::string& problem)
      : std::invalid_argument(field + ": " + problem), field_(std::move(field)), problem_(problem) {}
  const std::string& field() const { return field_; }
  // The same problem one level up: "outer.field" (or "outer[k]" style when
  // `outer` ends in ']').
  FieldError within(const std::string& outer) const {
    return FieldError(outer + (field_.front() == '[' ? "" : ".") + field_, problem_);
  }

 private:
  std::string field_, problem_;
};

inline nlohmann::ordered_json json_number(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}
inline nlohmann::ordered_json json_se(double v) {
  return std::isinf(v) && v > 0 ? nlohmann::ordered_json("inf") : json_number(v);
}
nlohmann::ordered_json json_numbers(const std::vector<double>& v);

// A number: null is NaN, "inf" is +infinity.
double number_value(const nlohmann::json& v, const std::string& field);
// j[key], which must be present.
double number(const nlohmann::json& j, const char* key);
// j[key], or `fallback` when absent (fields an older drumseg did not write).
double number_or(const nlohmann::json& j, const char* key, double fallback);
std::string text(const nlohmann::json& j, const char* key);
std::string text_or(const nlohmann::json& j, const char* key, const std::string& fallback);
long integer(const nlohmann::json& j, const char* key);
bool boolean(const nlohmann::json& j, const char* key);
bool boolean_or(const nlohmann::json& j, const char* key, bool fallback);
std::vector<double> numbers(const nlohmann::json& j, const char* key);

// j[key] read by T's from_json; throws FieldError naming key when absent or
// mistyped (its own fields' errors prefixed with key).
template <class T>
T field(const nlohmann::json& j, const char* key) {
  if (!j.is_object()) throw FieldError(key, std::string("expected an object around it, got ") + j.type_name());
  if (!j.contains(key)) throw FieldError(key, "missing");
  try {
    return j.at(key).get<T>();
  } catch (const FieldError& e) {
    throw e.within(key);
  } catch (const nlohmann::json::exception& e) {
    throw FieldError(key, std::string("wrong type (") + j.at(key).type_name() + "): " + e.what());
  }
}

// Element k of a JSON array read by T's from_json, errors prefixed "[k]".
template <class T>
std::vector<T> elements(const nlohmann::json& j, const char* key) {
  if (!j.contains(key)) throw FieldError(key, "missing");
  const auto& a = j.at(key);
  if (!a.is_array()) throw FieldError(key, std::string("expected an array, got ") + a.type_name());
  std::vector<T> out;
  for (size_t k = 0; k < a.size(); ++k) {
    try {
      out.push_back(a[k].get<T>());
    } catch (const FieldError& e) {
      throw e.within(std::string(key) + "[" + std::to_string(k) + "]");
    } catch (const nlohmann::json::exception& e) {
      throw FieldError(std::string(key) + "[" + std::to_string(k) + "]", e.what());
    }
  }
  return out;
}

// summary.json's and report.json's "mass_centres_m" {z_heavy, z_light,
// x_heavy, x_light} and "indices" {vertical, radial, eyes, eye_symmetry;
// eye_symmetry NaN when absent: older report.json}.
void to_json(nlohmann::ordered_json& j, const MassCentres& c);
void from_json(const nlohmann::json& j, MassCentres& c);
void to_json(nlohmann::ordered_json& j, const SegregationIndices& s);
void from_json(const nlohmann::json& j, SegregationIndices& s);
// "filling" {H_f_m, phi_rad, Phi_measured, Phi_nominal, Phi_nominal_source,
// wall_grains}.
void to_json(nlohmann::ordered_json& j, const Filling& f);
void from_json(const nlohmann::json& j, Filling& f);

// "time_s" {first, last, from, to, window_source}; window_source absent or
// empty: none (an older report.json), another unknown word refused.
void to_json(nlohmann::ordered_json& j, const TimeWindow& t);
void from_json(const nlohmann::json& j, TimeWindow& t);

}  // namespace drumseg::analysis
