// The keys a report tabulates per run: those whose values differ between
// the runs, not those of how a run went (wall time, fill report, name).
#include "report/varied_parameters.h"

#include <gtest/gtest.h>

namespace drumseg::report {
namespace {

TEST(VariedKeys, OnlyTheSimulatedKeysThatDiffer) {
  const std::vector<std::map<std::string, std::string>> runs = {
      {{"case.name", "a"}, {"light.diameter", "0.004"}, {"contact.friction", "0.28"}, {"run.wall_seconds", "10"},
       {"fill.attempts", "2"}, {"run.seed", "1"}},
      {{"case.name", "b"}, {"light.diameter", "0.0042"}, {"contact.friction", "0.28"}, {"run.wall_seconds", "12"},
       {"fill.attempts", "3"}, {"run.seed", "1"}},
      {{"case.name", "c"}, {"light.diameter", "0.004"}, {"contact.friction", "0.28"}, {"run.wall_seconds", "11"},
       {"fill.attempts", "2"}}};
  // run.seed is missing in the third run: "" differs from "1".
  EXPECT_EQ(varied_keys(runs), (std::vector<std::string>{"light.diameter", "run.seed"}));
  EXPECT_TRUE(varied_keys({runs[0]}).empty()) << "one run varies nothing";
  EXPECT_TRUE(varied_keys({}).empty());
}

// The fill's method makes the bed (lattice or poured): a difference a
// report must show, though the other fill.* keys say how the fill went.
TEST(VariedKeys, TheFillMethodIsPhysics) {
  const std::vector<std::map<std::string, std::string>> runs = {
      {{"fill.method", "lattice"}, {"fill.attempts", "2"}}, {{"fill.method", "pour"}, {"fill.attempts", "3"}}};
  EXPECT_EQ(varied_keys(runs), (std::vector<std::string>{"fill.method"}));
}

}  // namespace
}  // namespace drumseg::report
