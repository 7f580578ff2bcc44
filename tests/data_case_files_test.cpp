// The case files data/cases/*.ini (what data/run_cases.sh,
// calibrate_diameter.sh and calibration_screen.sh run, reading the paper's
// Phi and grain counts from them) agree with the paper's case table
// (analysis/paper_cases.cpp): each file is one case at one of the paper's
// frictions, with its Phi, N_h and N_l, and every case has a file per friction.
#include <gtest/gtest.h>

#include <boost/program_options.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "analysis/paper_cases.h"
#include "sim/config.h"
#include "theory/paper_parameters.h"

namespace {

namespace fs = std::filesystem;
namespace po = boost::program_options;
using namespace drumseg;

sim::SimConfig read_case_file(const fs::path& path) {
  sim::SimConfig c;
  const po::options_description opts = sim::sim_options(c);
  po::variables_map vm;
  std::ifstream in(path);
  po::store(po::parse_config_file(in, opts, /*allow_unregistered=*/false), vm);
  po::notify(vm);
  sim::finish_options(c, vm);
  return c;
}

std::string case_file_name(double Phi, double mu) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "phi%03ld_mu%03ld", std::lround(Phi * 100), std::lround(mu * 100));
  return buf;
}

TEST(CaseFiles, EachIsAPaperCaseWithItsPhiAndCounts) {
  const fs::path dir = fs::path(DRUMSEG_SOURCE_DIR) / "data" / "cases";
  std::set<std::string> seen;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".ini") continue;
    const std::string stem = entry.path().stem().string();
    SCOPED_TRACE(stem);
    const sim::SimConfig c = read_case_file(entry.path());
    const analysis::PaperCase* pc = analysis::paper_case_near(c.nominal_Phi);
    ASSERT_NE(pc, nullptr) << "nominal_Phi " << c.nominal_Phi << " is no paper case";
    EXPECT_EQ(c.nominal_Phi, pc->Phi);
    EXPECT_EQ(c.heavy.count, pc->n_heavy);
    EXPECT_EQ(c.light.count, pc->n_light);
    EXPECT_TRUE(c.friction == theory::kPaperFrictions[0] || c.friction == theory::kPaperFrictions[1]) << c.friction;
    EXPECT_LT(c.wall_friction, 0);  // the rim's friction is the grains'
    EXPECT_EQ(stem, case_file_name(pc->Phi, c.friction));
    EXPECT_EQ(c.name, stem);
    seen.insert(stem);
  }
  for (const auto& pc : analysis::paper_cases())
    for (const double mu : theory::kPaperFrictions)
      EXPECT_TRUE(seen.count(case_file_name(pc.Phi, mu))) << "no case file for " << pc.name() << " at mu " << mu;
}

}  // namespace
