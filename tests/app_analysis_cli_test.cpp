// End-to-end tests of `drumseg analyze` and `drumseg classify`: runs the
// built executable (DRUMSEG_EXE) on synthetic files and checks exit codes,
// the files written, summary.json, --force, the JSON array of classify,
// --flow, the bed's order and lateral segregation, and the one-line errors
// for bad input.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "analysis_synthetic.h"

namespace {

namespace fs = std::filesystem;
using namespace drumseg::analysis;
using namespace drumseg::io;

struct Result {
  int code = -1;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class AnalysisCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    std::random_device seed;
    dir_ = fs::temp_directory_path() / ("drumseg-analysis-cli-" + std::to_string(seed()));
    fs::create_directories(dir_);
    synthetic::Spec s;
    s.pattern = synthetic::Pattern::ccw_two_eye;
    s.grains = 300;
    s.duration = 8.0;  // a window of 4 s = 8 roll periods
    synthetic::Trajectory a(s), b(s);
    synthetic::write_hdf5(a, (dir_ / "ccw.h5").string());
    synthetic::DumpStyle style;
    style.gzip = true;
    style.mass_column = false;
    style.radius_column = false;
    synthetic::write_dump(b, (dir_ / "ccw.dump.gz").string(), style);
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  static Result run(const std::string& args) {
    const auto out = dir_ / "stdout", err = dir_ / "stderr";
    const std::string cmd = std::string("cd '") + dir_.string() + "' && '" + DRUMSEG_EXE + "' " + args + " >'" +
                            out.string() + "' 2>'" + err.string() + "'";
    const int status = std::system(cmd.c_str());
    Result r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(out);
    r.err = slurp(err);
    return r;
  }
  static fs::path dir_;
};

fs::path AnalysisCli::dir_;

TEST_F(AnalysisCli, AnalyzeWritesSummaryAndSeriesAndRefusesToOverwrite) {
  const Result r = run("analyze ccw.h5 --out res");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"summary.json", "mass_centres.csv", "indices.csv", "flow_rates.csv", "flow_summary.csv",
                        "trajectories.csv"})
    EXPECT_TRUE(fs::exists(dir_ / "res" / f)) << f;
  const auto j = nlohmann::json::parse(slurp(dir_ / "res" / "summary.json"));
  EXPECT_EQ(j["pattern"], "ccw-two-eye");
  EXPECT_LT(j["Qbar"].get<double>(), 0);
  EXPECT_EQ(j["Qbar_estimator"], "transport");
  for (const char* e : {"transport", "eulerian-lab", "eulerian-drum"}) {
    EXPECT_EQ(j["flow"][e]["Qbar_j"].size(), 25u) << e;
    EXPECT_TRUE(j["flow"][e]["std_error"].is_number()) << e;
    EXPECT_EQ(j["flow"][e]["source"], "frames") << e;
  }
  EXPECT_DOUBLE_EQ(j["Qbar"].get<double>(), j["flow"]["transport"]["Qbar"].get<double>());
  EXPECT_NEAR(j["flow"]["eulerian-lab"]["minus_transport"]["Qbar"].get<double>(),
              j["flow"]["eulerian-lab"]["Qbar"].get<double>() - j["flow"]["transport"]["Qbar"].get<double>(), 1e-9);
  EXPECT_TRUE(j["flow"]["eulerian-drum"]["minus_transport"]["std_error"].is_number());
  EXPECT_DOUBLE_EQ(j["time_s"]["from"].get<double>(), 4.0);
  // One line per frame plus the header; 25 subregions plus t, z_vib, sum.
  std::ifstream flows(dir_ / "res" / "flow_rates.csv");
  std::string header, line;
  std::getline(flows, header);
  EXPECT_EQ(std::count(header.begin(), header.end(), ','), 27);
  int lines = 0;
  while (std::getline(flows, line)) ++lines;
  EXPECT_EQ(lines, 641);  // 8 s of frames every 0.0125 s

  const Result again = run("analyze ccw.h5 --out res");
  EXPECT_EQ(again.code, 2);
  EXPECT_NE(again.err.find("pass --force"), std::string::npos) << again.err;
  const Result forced = run("analyze ccw.h5 --out res --force --from 2.0 --to 3.0");
  EXPECT_EQ(forced.code, 0) << forced.err;
  const auto k = nlohmann::json::parse(slurp(dir_ / "res" / "summary.json"));
  EXPECT_EQ(k["frames"]["in_window"], 81);

  // An analysis that fails at its last file (a directory where summary.json
  // goes) leaves the earlier results whole: flow_summary.csv, written just
  // before it and of another window here, is not replaced.
  const std::string summary_csv = slurp(dir_ / "res" / "flow_summary.csv");
  fs::remove(dir_ / "res" / "summary.json");
  fs::create_directories(dir_ / "res" / "summary.json" / "in-the-way");
  const Result blocked = run("analyze ccw.h5 --out res --force");
  EXPECT_NE(blocked.code, 0);
  EXPECT_NE(blocked.err.find("summary.json"), std::string::npos) << blocked.err;
  EXPECT_EQ(slurp(dir_ / "res" / "flow_summary.csv"), summary_csv);
  for (const auto& e : fs::directory_iterator(dir_ / "res"))
    EXPECT_EQ(e.path().filename().string().find(".drumseg-partial"), std::string::npos) << e.path();
  fs::remove_all(dir_ / "res" / "summary.json");
}

TEST_F(AnalysisCli, ClassifyJsonArrayForBothFormats) {
  const Result r = run("classify ccw.h5 ccw.dump.gz --heavy-types 2 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.size(), 2u);
  for (const auto& e : j) {
    EXPECT_EQ(e["pattern"], "ccw-two-eye") << e.dump();
    EXPECT_EQ(e["structure"]["label"], "two-eye") << e.dump();
    EXPECT_EQ(e["roll_sense"]["text"], "ccw") << e.dump();
    EXPECT_EQ(e["roll_sense"]["counted"], "ccw") << e.dump();
    EXPECT_LT(e["Qbar"].get<double>(), 0);
    EXPECT_TRUE(e["indices"].contains("vertical"));
    EXPECT_TRUE(e["indices"].contains("radial"));
    EXPECT_TRUE(e["indices"].contains("eyes"));
    // Random centres, mirror-symmetric eyes: no crystal, no side taken.
    const auto& s = e.at("bed_structure");
    EXPECT_LT(std::abs(s["lateral_segregation_index"]["mean"].get<double>()), 0.1) << s.dump();
    EXPECT_LT(s["crystalline_fraction"]["mean"].get<double>(), 0.1) << s.dump();
    EXPECT_LT(s["gap_layering_contrast"]["mean"].get<double>(), 0.8) << s.dump();
    EXPECT_GT(s["mean_q6"]["frames"].get<long>(), 1);
  }
  EXPECT_NEAR(j[0]["bed_structure"]["lateral_segregation_index"]["mean"].get<double>(),
              j[1]["bed_structure"]["lateral_segregation_index"]["mean"].get<double>(), 1e-5);
  EXPECT_EQ(j[0]["file"], "ccw.h5");
  EXPECT_EQ(j[1]["file"], "ccw.dump.gz");
  // The two formats agree (float32 in HDF5, 9 digits in the dump).
  EXPECT_NEAR(j[0]["Qbar"].get<double>(), j[1]["Qbar"].get<double>(), 1e-3 * std::abs(j[0]["Qbar"].get<double>()));

  const Result text = run("classify ccw.h5");
  EXPECT_EQ(text.code, 0) << text.err;
  EXPECT_EQ(text.out.rfind("ccw.h5  ccw-two-eye  (structure two-eye, roll ccw)  Qbar = -", 0), 0u) << text.out;
}

// A file name that is not UTF-8 (a byte 0xff from another file system's
// encoding) is written into the JSON as U+FFFD, not refused with the JSON
// library's exception.
TEST_F(AnalysisCli, ClassifyJsonOfANonUtf8FileName) {
  fs::copy_file(dir_ / "ccw.h5", dir_ / "bad\xff.h5", fs::copy_options::overwrite_existing);
  const Result r = run("classify --json \"$(printf 'bad\\377.h5')\"");  // sh has no $'...'
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j[0]["file"], "bad\xef\xbf\xbd.h5");
  EXPECT_EQ(j[0]["pattern"], "ccw-two-eye");
}

// --flow names the Q̄ the label uses (default: the transport); all three
// estimates are in the JSON either way. The synthetic file has frames every
// quarter period and no in-situ accumulators.
TEST_F(AnalysisCli, FlowChoosesTheEstimateTheLabelUses) {
  const Result transport = run("classify ccw.h5 --json");
  ASSERT_EQ(transport.code, 0) << transport.err;
  const auto t = nlohmann::json::parse(transport.out).at(0);
  EXPECT_EQ(t["Qbar_estimator"], "transport");
  EXPECT_EQ(t["pattern"], "ccw-two-eye");
  for (const char* e : {"transport", "eulerian-lab", "eulerian-drum"})
    EXPECT_TRUE(t["flow"][e]["Qbar"].is_number() && t["flow"][e]["std_error"].is_number()) << e;
  const Result lab = run("classify ccw.h5 --json --flow eulerian-lab");
  ASSERT_EQ(lab.code, 0) << lab.err;
  const auto l = nlohmann::json::parse(lab.out).at(0);
  EXPECT_EQ(l["Qbar_estimator"], "eulerian-lab");
  EXPECT_EQ(l["Qbar_source"], "frames");
  EXPECT_DOUBLE_EQ(l["Qbar"].get<double>(), t["flow"]["eulerian-lab"]["Qbar"].get<double>());
  EXPECT_NE(l["Qbar"].get<double>(), t["Qbar"].get<double>());
  const Result text = run("classify ccw.h5 --flow eulerian-drum");
  ASSERT_EQ(text.code, 0) << text.err;
  EXPECT_NE(text.out.find("(eulerian-drum, "), std::string::npos) << text.out;
  for (const char* old : {"auto", "in-situ", "stroboscopic", "frames", "eulerian"}) {
    const Result bad = run(std::string("classify ccw.h5 --flow ") + old);
    EXPECT_EQ(bad.code, 2) << old;
    EXPECT_NE(bad.err.find(std::string("flow = '") + old +
                           "' is not allowed; allowed: transport, eulerian-lab, eulerian-drum"),
              std::string::npos)
        << bad.err;
    EXPECT_EQ(std::count(bad.err.begin(), bad.err.end(), '\n'), 1) << bad.err;
  }
}

TEST_F(AnalysisCli, BadInputGivesOneClearLine) {
  // No species information in the dump: a clear error, other files still done.
  const Result r = run("classify ccw.dump.gz ccw.h5");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("ccw.dump.gz: cannot tell heavy from light grains"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("ccw.h5  ccw-two-eye"), std::string::npos) << r.out;
  const Result missing = run("analyze nothing.h5 --out x");
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("nothing.h5: no such file"), std::string::npos) << missing.err;
  // A directory is named as one; a window before t = 0 is a usage error.
  const Result directory = run("classify " + dir_.string());
  EXPECT_EQ(directory.code, 1);
  EXPECT_NE(directory.err.find(dir_.string() + ": is a directory, not a trajectory file"), std::string::npos)
      << directory.err;
  const Result negative = run("classify ccw.h5 --to -5");
  EXPECT_EQ(negative.code, 2);
  EXPECT_NE(negative.err.find("to = -5 is out of range"), std::string::npos) << negative.err;
  const Result bad_option = run("classify ccw.h5 --frame sideways");
  EXPECT_EQ(bad_option.code, 2);
  EXPECT_NE(bad_option.err.find("frame"), std::string::npos) << bad_option.err;
  const Result threshold = run("classify ccw.h5 --vertical-threshold 2");
  EXPECT_EQ(threshold.code, 2);
  EXPECT_NE(threshold.err.find("vertical-threshold = 2 is out of range"), std::string::npos) << threshold.err;
  std::ofstream(dir_ / "junk.dump") << "hello\n";
  const Result junk = run("classify junk.dump --heavy-types 2");
  EXPECT_EQ(junk.code, 1);
  EXPECT_NE(junk.err.find("junk.dump: frame 0, line 1: expected 'ITEM: TIMESTEP'"), std::string::npos) << junk.err;
}

}  // namespace
