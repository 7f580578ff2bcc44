#include "run_summary.h"

#include <cctype>
#include <fstream>
#include <stdexcept>

namespace drumseg::report {

using Json = nlohmann::ordered_json;
using analysis::FieldError;
using analysis::text;

void to_json(Json& j, const RunSummary& s) {
  j = static_cast<const analysis::RunRecord&>(s);
  j["case"] = s.name;
  j["parameters"] = s.parameters;
  j["drumseg_version"] = s.drumseg_version;
  j["file_date"] = s.file_date;
  j["paper_case"] = s.paper_case;
}

void from_json(const nlohmann::json& j, RunSummary& s) {
  s = RunSummary{};
  analysis::from_json(j, static_cast<analysis::RunRecord&>(s));
  s.name = text(j, "case");
  s.parameters = analysis::field<std::map<std::string, std::string>>(j, "parameters");
  s.drumseg_version = text(j, "drumseg_version");
  s.file_date = text(j, "file_date");
  s.paper_case = text(j, "paper_case");
}

RunSummary run_summary_from_json(const nlohmann::json& j) {
  try {
    return j.get<RunSummary>();
  } catch (const FieldError& e) {
    throw std::invalid_argument(std::string("not a drumseg report run entry: ") + e.what());
  }
}

bool looks_like_json(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char c = 0;
  while (in.get(c))
    if (!std::isspace(static_cast<unsigned char>(c))) return c == '{';
  return false;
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
  try {
    return analysis::elements<RunSummary>(j, "runs");
  } catch (const FieldError& e) {
    throw std::invalid_argument(path + ": not a drumseg report.json: " + e.what());
  }
}

}  // namespace drumseg::report
