// The one options idiom of every command and of the options the Python
// module shares, modelled on the field table of sim/config.cpp: a table of
// options, each with its name, what it holds, its default (as written, shown
// by --help), the allowed range or words and its help. describe() builds the
// Boost.Program_options description of a table (the help ends with the range
// or the words); check() validates the parsed values once, throwing
// OptionError with one line naming the option as its INI key and the allowed
// values ("threads = 0 is out of range; allowed: [1, 1024]"). The libraries
// throw it (it names keys, never command-line words); the command line exits
// 2 on it and the Python module raises ValueError. The commands' own tables
// live in app/, the shared reader, analysis and classifier tables in
// schema/analysis_options.h; the simulation keys have their own field table
// (sim/config.h) with the same message.
#pragma once

#include <boost/program_options.hpp>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "theory/number_text.h"

namespace drumseg::options {

// A value outside its option's range or words.
struct OptionError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

enum class OptionKind {
  flag,     // present or not (bool_switch)
  text,     // one string
  texts,    // strings, repeatable / positional
  real,     // double
  integer,  // int
  numbers,  // doubles: a comma list a,b,c or a range start:stop:step, each in [lo, hi]
};

struct Option {
  std::string name;  // "threads", or "out,o" with a one-letter form
  OptionKind kind = OptionKind::text;
  std::string help;
  std::string default_value;  // as written; empty: none (absent unless given)
  double lo = -std::numeric_limits<double>::infinity();  // real, integer: allowed [lo, hi]
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;            // the range excludes lo
  bool hi_open = false;            // the range excludes hi
  std::vector<std::string> words;  // text: the allowed values (empty: any)
  bool repeatable = false;         // numbers: may be given more than once, the lists joined
};
using OptionTable = std::vector<Option>;

Option flag(const std::string& name, const std::string& help);
Option text(const std::string& name, const std::string& help, const std::string& default_value = "");
Option texts(const std::string& name, const std::string& help, const std::string& default_value = "");
Option choice(const std::string& name, const std::vector<std::string>& words, const std::string& default_value,
              const std::string& help);
Option real(const std::string& name, double lo, double hi, const std::string& default_value, const std::string& help);
Option integer(const std::string& name, int lo, int hi, const std::string& default_value, const std::string& help);
// A list of numbers, "a,b,c" or "start:stop:step" (stop included when it lies
// on the step grid), every value (and a range's start and stop) in [lo, hi];
// the help ends with ", each in [lo, hi]".
Option numbers(const std::string& name, double lo, double hi, const std::string& default_value,
               const std::string& help);
// The same list option, given any number of times (its lists joined).
Option repeatable(Option o);
// The same option with the range open at lo: (lo, hi].
Option open_below(Option o);
// The same option with the range open at hi: [lo, hi).
Option open_above(Option o);

boost::program_options::options_description describe(const std::string& caption, const OptionTable& table);

// Throws OptionError for the first given or default value out of its range
// or words.
void check(const boost::program_options::variables_map& vm, const OptionTable& table);
// Throws OptionError, with check()'s message, unless v lies in the range of
// the table's number option `name` (for values set without a command line).
void check_value(const OptionTable& table, const std::string& name, double v);
// The same for one option (e.g. the table's option with a range narrowed by
// another option's value).
void check_value(const Option& option, double v);
// The table's option `name`; std::logic_error when there is none.
const Option& option_named(const OptionTable& table, const std::string& name);

// The values of a list option (numbers): parsed and checked as check() does,
// in the order given; empty when absent.
std::vector<double> numbers_value(const boost::program_options::variables_map& vm, const OptionTable& table,
                                  const std::string& name);
// One list of a list option, parsed and checked; OptionError names the option.
std::vector<double> parse_numbers(const Option& option, const std::string& text);

// A flag's value: given or not.
bool given(const boost::program_options::variables_map& vm, const std::string& name);
// A text option's value; empty when absent.
std::string text_value(const boost::program_options::variables_map& vm, const std::string& name);

// "[lo, hi]" or "(lo, hi]" of a number option; "a, b, c" of a choice.
std::string allowed_text(const Option& o);
// The shortest text that reads back as v (0.05, not 0.050000000000000003):
// a default written from its constant.
using theory::number_text;
// "a,b,c" of number_text: a list option's default written from its constants.
std::string numbers_text(const std::vector<double>& values);

// The message of a Boost.Program_options error. Use it, never e.what():
// Boost fills a message by replacing each %token% until none is left, so a
// value holding its own token (a config line "x %invalid_line%") never ends.
std::string error_text(const boost::program_options::error& e);

}  // namespace drumseg::options
