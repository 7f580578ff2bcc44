// The list option of options/option_table.h: its range is written once (the
// help is generated from it), check() validates every value of every list,
// and numbers_value() gives them in order; error_text() makes Boost's
// messages in finite time whatever the bad input holds.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <future>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "options/option_table.h"

namespace {

using namespace drumseg::options;
namespace po = boost::program_options;

po::variables_map parse(const OptionTable& table, const std::vector<std::string>& args) {
  po::variables_map vm;
  po::store(po::command_line_parser(args).options(describe("t", table)).run(), vm);
  po::notify(vm);
  return vm;
}

std::string error_of(const OptionTable& table, const std::vector<std::string>& args) {
  try {
    check(parse(table, args), table);
  } catch (const OptionError& e) {
    return e.what();
  }
  return "";
}

const OptionTable kTable = {numbers("Phi", 0.05, 0.99, "0.3:0.5:0.1", "filling fractions"),
                            repeatable(numbers("mu", 0.0, 10.0, "0.28", "frictions"))};

TEST(OptionTableNumbers, TheHelpEndsWithTheRange) {
  std::ostringstream help;
  help << describe("t", kTable);
  EXPECT_NE(help.str().find("filling fractions, each in [0.05, 0.99]"), std::string::npos) << help.str();
  EXPECT_NE(help.str().find("--Phi arg (=0.3:0.5:0.1)"), std::string::npos) << help.str();
}

TEST(OptionTableNumbers, CheckValidatesEveryValueOfEveryList) {
  EXPECT_EQ(error_of(kTable, {"--Phi", "0.3,1"}), "Phi = 1 is out of range; allowed: [0.05, 0.99]");
  EXPECT_EQ(error_of(kTable, {"--Phi", "0.01:0.5:0.1"}), "Phi = 0.01 is out of range; allowed: [0.05, 0.99]");
  EXPECT_EQ(error_of(kTable, {"--mu", "0.1", "--mu", "0.2,12"}), "mu = 12 is out of range; allowed: [0, 10]");
  EXPECT_EQ(error_of(kTable, {"--mu", "inf"}), "mu = inf is out of range; allowed: [0, 10]");
  EXPECT_EQ(error_of(kTable, {"--Phi", "0.3,x"}),
            "Phi: 'x' is not a number (expected a,b,c or start:stop:step; allowed: [0.05, 0.99])");
  EXPECT_EQ(error_of(kTable, {"--Phi", "0.5:0.3:0.1"}), "Phi: range needs a finite step > 0 and stop >= start");
  EXPECT_EQ(error_of(kTable, {"--Phi", "0.3,0.4"}), "");
}

TEST(OptionTableNumbers, ValuesInOrderRepeatedListsJoined) {
  const auto vm = parse(kTable, {"--mu", "0.1,0.2", "--mu", "0.3"});
  EXPECT_EQ(numbers_value(vm, kTable, "mu"), (std::vector<double>{0.1, 0.2, 0.3}));
  const auto phis = numbers_value(vm, kTable, "Phi");  // the default range, stop included
  ASSERT_EQ(phis.size(), 3u);
  EXPECT_DOUBLE_EQ(phis[2], 0.5);
}

TEST(OptionTableNumbers, ADefaultListIsWrittenFromItsConstants) {
  EXPECT_EQ(numbers_text({0.1, 0.28}), "0.1,0.28");
  EXPECT_EQ(number_text(1e5), "1e+05");
}

// error_text(e) within ten seconds; a message still being made then (Boost's
// endless substitution) fails the test and ends the process, whose thread
// cannot be stopped.
std::string text_within_ten_seconds(const po::error& e) {
  auto text = std::async(std::launch::async, [&] { return error_text(e); });
  if (text.wait_for(std::chrono::seconds(10)) == std::future_status::ready) return text.get();
  ADD_FAILURE() << "error_text did not return within 10 s";
  std::cerr << "error_text did not return within 10 s\n";
  std::_Exit(1);
}

TEST(OptionTableErrors, AValueHoldingBoostsOwnTokenIsWrittenAsGiven) {
  const po::invalid_config_file_syntax line("x %invalid_line% y", po::invalid_syntax::unrecognized_line);
  EXPECT_EQ(text_within_ten_seconds(line),
            "the options configuration file contains an invalid line 'x %invalid_line% y'");
  po::invalid_option_value value("%value%");
  value.set_option_name("threads");
  EXPECT_EQ(text_within_ten_seconds(value), "the argument ('%value%') for option 'threads' is invalid");
  // The message can be made again: the values are given back as they were.
  EXPECT_EQ(text_within_ten_seconds(value), "the argument ('%value%') for option 'threads' is invalid");
}

TEST(OptionTableErrors, AnErrorWithoutSubstitutionsIsItsWhat) {
  const po::too_many_positional_options_error e;
  EXPECT_EQ(error_text(e), e.what());
}

}  // namespace

