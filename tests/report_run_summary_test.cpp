// report.json both ways: a run summary with every field set, written and
// read back, writes the same JSON again (NaN as null, an infinite error as
// "inf", enums as their words); an older file's estimator names are read as
// today's; a missing or mistyped field is refused with its path named.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "report/run_summary.h"

namespace {

using namespace drumseg::report;
using drumseg::analysis::FileFormat;
using drumseg::analysis::SignificanceClaim;
using drumseg::analysis::Verdict;
using drumseg::theory::Direction;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Estimate estimate(EstimateKind kind, double qbar, double se, const char* source, double minus_transport,
                  SignificanceClaim claim) {
  Estimate e;
  e.kind = kind;
  e.qbar = qbar;
  e.se = se;
  e.plus = qbar + 1.5;
  e.minus = -1.5;
  e.samples = 40;
  e.source = source;
  e.minus_transport = minus_transport;
  e.minus_transport_se = std::isnan(minus_transport) ? kNaN : 0.6;
  e.block_time = 2.0;
  e.effective_samples = 12.0;
  e.claim = claim;
  return e;
}

// Every field differs from its default, so a field the reader drops shows.
RunSummary sample() {
  RunSummary s;
  s.path = "runs/phi073.h5";
  s.format = FileFormat::lammps_dump;
  s.name = "phi073_mu028";
  s.heavy = 850;
  s.light = 851;
  s.frames = 400;
  s.window_frames = 200;
  s.time = {0.5, 30.0, 15.0, 29.5, drumseg::analysis::WindowSource::steady_state};
  s.filling = {0.75, "case.target_Phi", 0.731, 2.04, kNaN, 57};
  s.drum = {0.28, 2.4, 12.0, 9.81, 7900, 2500, "file config"};
  s.theory.eq4_over_mg = -0.1;
  s.theory.direction = Direction::cw;
  s.theory.drive_buoyancy_ratio = 3.5;
  s.used = {EstimateKind::eulerian_drum, "in-situ", -4.2, 0.5, 1.0, -5.2, 2.5, 11.0};
  s.estimates.push_back(estimate(EstimateKind::transport, -4.2, 0.5, "frames", kNaN, SignificanceClaim::significant));
  s.estimates.push_back(
      estimate(EstimateKind::eulerian_lab, 0.3, kInf, "in-situ", 4.5, SignificanceClaim::not_significant));
  s.estimates.push_back(
      estimate(EstimateKind::eulerian_drum, 6.0, 1.0, "in-situ", 10.2, SignificanceClaim::window_too_short));
  s.judge_estimates();
  s.legacy_in_situ = true;
  s.classification.label = "ccw-two-eye";
  s.classification.reason = "Q̄ = -4.2";
  s.classification.convection = true;
  s.classification.significance = 8.4;
  s.classification.column_speed = 3e-5;
  s.classification.claim = SignificanceClaim::significant;
  s.measured_direction = Direction::ccw;
  s.verdict = Verdict::disagree;
  s.indices = {0.1, 0.2, 0.3, 0.4};
  s.centres = {0.01, 0.02, -0.03, 0.04, 0, 0};
  s.drive = WallDriveProfile{"wall contacts", 12.5, {{0.1, 0.3}, {0.01, kNaN}, {0.2, 0.4}, {3, 0}, 0.05}};
  GrainDrive& g = s.grain_drive.emplace();
  g = {"in-situ", drumseg::analysis::DriveVerdict::disagree, 6, 30.5, 0.1, 0.01, -0.2, 0.02, -0.1, kInf, 0.3, -0.1, -0.4, 0.05, 0.2, 0.1, -0.3};
  s.parameters = {{"case.name", "phi073_mu028"}, {"contact.friction", "0.28"}};
  s.drumseg_version = "1.2.3";
  s.file_date = "2026-12-01 10:00 UTC";
  s.paper_case = "B";
  return s;
}

nlohmann::ordered_json written(const RunSummary& s) { return s; }

RunSummary read_back(const nlohmann::ordered_json& j) { return run_summary_from_json(nlohmann::json::parse(j.dump())); }

TEST(ReportRunSummary, WrittenAndReadBackWritesTheSameJson) {
  const RunSummary a = sample();
  const RunSummary b = read_back(written(a));
  EXPECT_EQ(written(b).dump(), written(a).dump());
  // And the typed values themselves, where the JSON has a special form.
  EXPECT_EQ(b.format, FileFormat::lammps_dump);
  EXPECT_TRUE(std::isnan(b.filling.height));
  EXPECT_TRUE(std::isinf(b.estimates[1].se));
  EXPECT_TRUE(std::isnan(b.estimates[0].minus_transport));
  EXPECT_EQ(b.used.kind, EstimateKind::eulerian_drum);
  EXPECT_EQ(written(a)["Qbar_estimator"], "eulerian-drum");  // the names of summary.json
  EXPECT_EQ(written(a)["Qbar_source"], "in-situ");
  EXPECT_EQ(b.estimates[2].claim, SignificanceClaim::window_too_short);
  EXPECT_EQ(b.theory.direction, Direction::cw);
  EXPECT_EQ(b.measured_direction, Direction::ccw);
  EXPECT_EQ(b.verdict, Verdict::disagree);
  ASSERT_TRUE(b.drive && b.grain_drive);
  EXPECT_TRUE(std::isnan(b.drive->drive.total_over_mg[1]));
  EXPECT_EQ(b.drive->drive.rows[0], 3);
  EXPECT_TRUE(std::isinf(b.grain_drive->total_se));
  EXPECT_EQ(b.grain_drive->verdict, drumseg::analysis::DriveVerdict::disagree);
  EXPECT_DOUBLE_EQ(b.indices.eye_symmetry, 0.4);
  EXPECT_DOUBLE_EQ(b.centres.x_heavy, -0.03);
}

TEST(ReportRunSummary, NoPredictionIsWrittenAsNa) {
  RunSummary a = sample();
  a.theory.direction.reset();
  a.verdict = Verdict::no_measured_filling;
  const auto j = written(a);
  EXPECT_EQ(j["theory"]["direction"], "n/a");
  EXPECT_EQ(j["verdict"], "n/a (no measured filling)");
  const RunSummary b = read_back(j);
  EXPECT_FALSE(b.theory.direction);
  EXPECT_EQ(b.verdict, Verdict::no_measured_filling);
}

TEST(ReportRunSummary, OlderEstimatorNamesAreReadAsToday) {
  auto j = written(sample());
  j["estimates"][0]["name"] = "stroboscopic";
  j["estimates"][1]["name"] = "in-situ";
  j["estimates"][2]["name"] = "frames";
  j.erase("Qbar_estimator");  // an older drumseg named the estimator Qbar_source
  j["Qbar_source"] = "stroboscopic";
  const RunSummary b = read_back(j);
  EXPECT_EQ(b.estimates[0].kind, EstimateKind::transport);
  EXPECT_EQ(b.estimates[1].kind, EstimateKind::in_situ_mixed);
  EXPECT_EQ(b.estimates[2].kind, EstimateKind::frames_mixed);
  EXPECT_EQ(b.used.kind, EstimateKind::transport);
  EXPECT_EQ(b.used.source, "frames");  // the transport entry's
  EXPECT_STREQ(to_string(EstimateKind::in_situ_mixed), "in-situ (mixed)");
}

// The message of the error reading j, or "" when it reads.
std::string refusal(const nlohmann::ordered_json& j) {
  try {
    read_back(j);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(ReportRunSummary, FillingIsNestedWithSummaryJsonsNames) {
  const auto j = written(sample());
  ASSERT_TRUE(j.contains("filling"));
  EXPECT_FALSE(j.contains("Phi_measured"));
  drumseg::analysis::AnalysisResult r;
  r.filling = {0.03, 1.9, 0.6, 40};
  r.nominal_Phi = 0.62;
  const auto summary = drumseg::analysis::to_json(r)["filling"];
  std::vector<std::string> report_keys, summary_keys;
  for (const auto& [k, v] : j["filling"].items()) report_keys.push_back(k);
  for (const auto& [k, v] : summary.items()) summary_keys.push_back(k);
  EXPECT_EQ(report_keys, summary_keys);
  EXPECT_EQ(j["filling"]["wall_grains"], 57);
  EXPECT_EQ(summary["Phi_measured"], 0.6);
  EXPECT_EQ(read_back(j).filling.wall_grains, 57);
}

TEST(ReportRunSummary, AnOlderReportsFlatFillingIsRead) {
  auto j = written(sample());
  j.erase("filling");
  j["Phi_nominal"] = 0.75;
  j["Phi_nominal_source"] = "case.target_Phi";
  j["Phi_measured"] = 0.731;
  j["phi_measured_rad"] = 2.04;
  j["H_f_m"] = nullptr;
  const RunSummary b = read_back(j);
  EXPECT_DOUBLE_EQ(b.filling.nominal_Phi, 0.75);
  EXPECT_EQ(b.filling.nominal_Phi_source, "case.target_Phi");
  EXPECT_DOUBLE_EQ(b.filling.Phi, 0.731);
  EXPECT_DOUBLE_EQ(b.filling.phi, 2.04);
  EXPECT_TRUE(std::isnan(b.filling.height));
  EXPECT_EQ(b.filling.wall_grains, 0);  // not in older files
  j.erase("Phi_measured");
  EXPECT_NE(refusal(j).find("Phi_measured: missing"), std::string::npos) << refusal(j);
}

TEST(ReportRunSummary, EstimateNamesReadBackAndOthersAreRejected) {
  for (const EstimateKind k : {EstimateKind::transport, EstimateKind::eulerian_lab, EstimateKind::eulerian_drum,
                               EstimateKind::period_mean_eulerian, EstimateKind::frames_mixed,
                               EstimateKind::in_situ_mixed})
    EXPECT_EQ(estimate_kind_from(to_string(k)), k);
  EXPECT_THROW(estimate_kind_from("eulerian_lab"), std::invalid_argument);
}

TEST(ReportRunSummary, AMissingFieldIsRefusedByName) {
  auto j = written(sample());
  j.erase("pattern");
  EXPECT_NE(refusal(j).find("pattern: missing"), std::string::npos) << refusal(j);
  j = written(sample());
  j["time_s"].erase("first");
  EXPECT_NE(refusal(j).find("time_s.first: missing"), std::string::npos) << refusal(j);
  j = written(sample());
  j["wall_drive_per_grain"].erase("eq4_push_over_mg");
  EXPECT_NE(refusal(j).find("wall_drive_per_grain.eq4_push_over_mg: missing"), std::string::npos) << refusal(j);
}

TEST(ReportRunSummary, AMistypedFieldIsRefusedByName) {
  auto j = written(sample());
  j["estimates"][1]["Qbar"] = "large";
  EXPECT_NE(refusal(j).find("estimates[1].Qbar: expected a number"), std::string::npos) << refusal(j);
  j = written(sample());
  j["convection"] = "yes";
  EXPECT_NE(refusal(j).find("convection: expected true or false, got string"), std::string::npos) << refusal(j);
  j = written(sample());
  j["verdict"] = "probably";
  EXPECT_NE(refusal(j).find("verdict: verdict: \"probably\" is not one of"), std::string::npos) << refusal(j);
  j = written(sample());
  j["format"] = "xyz";
  EXPECT_NE(refusal(j).find("format: \"xyz\" is not one of drumseg-hdf5, lammps-dump"), std::string::npos);
  j = written(sample());
  j["estimates"][0]["claim"] = "very";
  EXPECT_NE(refusal(j).find("estimates[0].claim: \"very\" is not one of"), std::string::npos) << refusal(j);
  j = written(sample());
  j["wall_drive_per_grain"]["verdict"] = "maybe";
  EXPECT_NE(refusal(j).find("wall_drive_per_grain.verdict: \"maybe\" is not one of agree, disagree"), std::string::npos)
      << refusal(j);
  j = written(sample());
  j["time_s"]["window_source"] = "first half";
  EXPECT_NE(refusal(j).find("time_s.window_source: \"first half\" is not one of"), std::string::npos) << refusal(j);
  j = written(sample());
  j["wall_drive"]["rows"] = {1};
  EXPECT_NE(refusal(j).find("wall_drive.theta_rad"), std::string::npos) << refusal(j);
}

TEST(ReportRunSummary, AReportFileNamesTheRunOfABadField) {
  const auto path = std::filesystem::temp_directory_path() / "drumseg_run_summary_test_report.json";
  nlohmann::ordered_json bad = written(sample());
  bad["grains"]["light"] = 1.5;
  {
    std::ofstream out(path);
    out << nlohmann::ordered_json{{"drumseg_report", 1}, {"runs", {written(sample()), bad}}}.dump();
  }
  try {
    read_report_json(path.string());
    ADD_FAILURE() << "read";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(path.string() + ": not a drumseg report.json: runs[1].grains.light: "
                                                         "expected an integer, got number"),
              std::string::npos)
        << e.what();
  }
  std::filesystem::remove(path);
}

// Fields an older drumseg did not write are optional: no claims (judged by
// today's rule from the fixed-block error), no scan, no window source.
TEST(ReportRunSummary, AnOlderFileWithoutTheNewerFieldsIsRead) {
  auto j = written(sample());
  for (const char* k : {"Qbar_claim", "Qbar_block_time_s", "Qbar_effective_samples", "legacy_in_situ_ignored",
                        "wall_drive", "wall_drive_per_grain"})
    j.erase(k);
  j["time_s"].erase("window_source");
  j["indices"].erase("eye_symmetry");
  for (auto& e : j["estimates"])
    for (const char* k : {"claim", "source", "minus_transport", "minus_transport_std_error", "block_time_s",
                          "effective_samples", "direction", "verdict"})
      e.erase(k);
  const RunSummary b = read_back(j);
  EXPECT_EQ(b.classification.claim, SignificanceClaim::significant);  // 4.2 / 0.5 > 3
  EXPECT_EQ(b.estimates[1].claim, SignificanceClaim::not_significant);
  EXPECT_EQ(b.estimates[2].claim, SignificanceClaim::significant);  // 6 / 1: no window flag in old files
  EXPECT_TRUE(std::isnan(b.used.block_time));
  EXPECT_FALSE(b.time.source);
  EXPECT_FALSE(b.drive || b.grain_drive);
}

// Each estimate judged alone against Eq. 4 (cw here): a significant
// Q̄ < 0 is ccw and disagrees, a significant Q̄ > 0 agrees, an insignificant
// one measures no convection, a too-short window makes no claim; written
// and read back, and recomputed for a file that lacks them.
TEST(ReportRunSummary, EachEstimateIsJudgedAgainstEq4ByTheLibraryRules) {
  RunSummary s = sample();
  s.estimates.clear();
  s.estimates.push_back(estimate(EstimateKind::transport, -4.2, 0.5, "frames", kNaN, SignificanceClaim::significant));
  s.estimates.push_back(
      estimate(EstimateKind::eulerian_lab, 0.3, kInf, "in-situ", 4.5, SignificanceClaim::not_significant));
  s.estimates.push_back(estimate(EstimateKind::eulerian_drum, 6.0, 1.0, "in-situ", 10.2, SignificanceClaim::significant));
  s.estimates.push_back(estimate(EstimateKind::frames_mixed, 6.0, 1.0, "frames", 0, SignificanceClaim::window_too_short));
  s.judge_estimates();
  const Direction directions[] = {Direction::ccw, Direction::none, Direction::cw, Direction::none};
  const Verdict verdicts[] = {Verdict::disagree, Verdict::no_convection_measured, Verdict::agree,
                              Verdict::window_too_short};
  auto j = written(s);
  const RunSummary back = read_back(j);
  for (auto& e : j["estimates"]) {
    e["direction"] = "cw";  // not trusted: judged again
    e.erase("verdict");
  }
  const RunSummary old = read_back(j);
  for (size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(s.estimates[k].direction, directions[k]) << k;
    EXPECT_EQ(s.estimates[k].verdict, verdicts[k]) << k;
    EXPECT_EQ(back.estimates[k].verdict, verdicts[k]) << k;
    EXPECT_EQ(old.estimates[k].verdict, verdicts[k]) << k;
    EXPECT_EQ(old.estimates[k].direction, directions[k]) << k;
  }
  EXPECT_EQ(written(s)["estimates"][2]["verdict"], "agree");
  EXPECT_EQ(written(s)["estimates"][0]["direction"], "ccw");
}

}  // namespace
