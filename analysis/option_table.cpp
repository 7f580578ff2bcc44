#include "option_table.h"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace drumseg::analysis {

namespace {

std::string long_name(const Option& o) { return o.name.substr(0, o.name.find(',')); }

std::string help_of(const Option& o) {
  const bool bounded = std::isfinite(o.lo) || std::isfinite(o.hi);
  if ((o.kind == OptionKind::real || o.kind == OptionKind::integer) && bounded) return o.help + ", in " + allowed_text(o);
  if (!o.words.empty()) return o.help + ", one of: " + allowed_text(o);
  return o.help;
}

bool in_range(const Option& o, double v) {
  return (o.lo_open ? v > o.lo : v >= o.lo) && (o.hi_open ? v < o.hi : v <= o.hi);
}

// The fields every kind has; the rest keep their defaults.
Option option(const std::string& name, OptionKind kind, const std::string& help, const std::string& default_value) {
  Option o;
  o.name = name;
  o.kind = kind;
  o.help = help;
  o.default_value = default_value;
  return o;
}

void check_number(const Option& o, double v) {
  if (!in_range(o, v))
    throw OptionError(long_name(o) + " = " + number_text(v) + " is out of range; allowed: " + allowed_text(o));
}

}  // namespace

Option flag(const std::string& name, const std::string& help) { return option(name, OptionKind::flag, help, ""); }

Option text(const std::string& name, const std::string& help, const std::string& default_value) {
  return option(name, OptionKind::text, help, default_value);
}

Option texts(const std::string& name, const std::string& help, const std::string& default_value) {
  return option(name, OptionKind::texts, help, default_value);
}

Option choice(const std::string& name, const std::vector<std::string>& words, const std::string& default_value,
              const std::string& help) {
  Option o = option(name, OptionKind::text, help, default_value);
  o.words = words;
  return o;
}

Option real(const std::string& name, double lo, double hi, const std::string& default_value, const std::string& help) {
  Option o = option(name, OptionKind::real, help, default_value);
  o.lo = lo;
  o.hi = hi;
  return o;
}

Option integer(const std::string& name, int lo, int hi, const std::string& default_value, const std::string& help) {
  Option o = option(name, OptionKind::integer, help, default_value);
  o.lo = lo;
  o.hi = hi;
  return o;
}

Option open_below(Option o) {
  o.lo_open = true;
  return o;
}

Option open_above(Option o) {
  o.hi_open = true;
  return o;
}

std::string number_text(double v) {
  char buf[64];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

std::string allowed_text(const Option& o) {
  if (!o.words.empty()) {
    std::string s;
    for (const auto& w : o.words) s += (s.empty() ? "" : ", ") + w;
    return s;
  }
  return (o.lo_open ? "(" : "[") + number_text(o.lo) + ", " + number_text(o.hi) + (o.hi_open ? ")" : "]");
}

boost::program_options::options_description describe(const std::string& caption, const OptionTable& table) {
  namespace po = boost::program_options;
  po::options_description d(caption);
  for (const Option& o : table) {
    const std::string& def = o.default_value;
    const std::string help = help_of(o);
    switch (o.kind) {
      case OptionKind::flag: d.add_options()(o.name.c_str(), po::bool_switch(), help.c_str()); break;
      case OptionKind::texts:
        if (def.empty()) d.add_options()(o.name.c_str(), po::value<std::vector<std::string>>()->composing(), help.c_str());
        else
          d.add_options()(o.name.c_str(),
                          po::value<std::vector<std::string>>()->composing()->default_value({def}, def), help.c_str());
        break;
      case OptionKind::text:
        if (def.empty()) d.add_options()(o.name.c_str(), po::value<std::string>(), help.c_str());
        else d.add_options()(o.name.c_str(), po::value<std::string>()->default_value(def), help.c_str());
        break;
      case OptionKind::real:
        if (def.empty()) d.add_options()(o.name.c_str(), po::value<double>(), help.c_str());
        else d.add_options()(o.name.c_str(), po::value<double>()->default_value(std::stod(def), def), help.c_str());
        break;
      case OptionKind::integer:
        if (def.empty()) d.add_options()(o.name.c_str(), po::value<int>(), help.c_str());
        else d.add_options()(o.name.c_str(), po::value<int>()->default_value(std::stoi(def), def), help.c_str());
        break;
    }
  }
  return d;
}

void check(const boost::program_options::variables_map& vm, const OptionTable& table) {
  for (const Option& o : table) {
    const std::string name = long_name(o);
    if (!vm.count(name)) continue;
    if (o.kind == OptionKind::real || o.kind == OptionKind::integer) {
      check_number(o, o.kind == OptionKind::real ? vm[name].as<double>() : vm[name].as<int>());
    } else if (o.kind == OptionKind::text && !o.words.empty()) {
      const std::string v = vm[name].as<std::string>();
      if (std::find(o.words.begin(), o.words.end(), v) == o.words.end())
        throw OptionError(name + " = '" + v + "' is not allowed; allowed: " + allowed_text(o));
    }
  }
}

void check_value(const OptionTable& table, const std::string& name, double v) {
  for (const Option& o : table)
    if (long_name(o) == name) return check_number(o, v);
  throw std::logic_error("no option " + name + " in the table");
}

bool given(const boost::program_options::variables_map& vm, const std::string& name) {
  return vm.count(name) && vm[name].as<bool>();
}

std::string text_value(const boost::program_options::variables_map& vm, const std::string& name) {
  return vm.count(name) ? vm[name].as<std::string>() : std::string();
}

}  // namespace drumseg::analysis
