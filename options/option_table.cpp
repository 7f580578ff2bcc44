#include "option_table.h"
#include "theory/number_text.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace drumseg::options {

namespace {

std::string long_name(const Option& o) { return o.name.substr(0, o.name.find(',')); }

std::string help_of(const Option& o) {
  const bool bounded = std::isfinite(o.lo) || std::isfinite(o.hi);
  if ((o.kind == OptionKind::real || o.kind == OptionKind::integer) && bounded) return o.help + ", in " + allowed_text(o);
  if (o.kind == OptionKind::numbers) return o.help + ", each in " + allowed_text(o);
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
    throw OptionError(theory::out_of_range_message(long_name(o), v, allowed_text(o)));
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

Option numbers(const std::string& name, double lo, double hi, const std::string& default_value,
               const std::string& help) {
  Option o = option(name, OptionKind::numbers, help, default_value);
  o.lo = lo;
  o.hi = hi;
  return o;
}

Option repeatable(Option o) {
  o.repeatable = true;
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

std::string numbers_text(const std::vector<double>& values) {
  std::string s;
  for (const double v : values) {
    if (!s.empty()) s += ',';
    s += number_text(v);
  }
  return s;
}

std::string allowed_text(const Option& o) {
  if (!o.words.empty()) {
    std::string s;
    for (const auto& w : o.words) {
      if (!s.empty()) s += ", ";
      s += w;
    }
    return s;
  }
  std::string s(o.lo_open ? "(" : "[");  // appended in place: GCC 12 warns (-Wrestrict) on literal + temporary
  s += number_text(o.lo);
  s += ", ";
  s += number_text(o.hi);
  s += o.hi_open ? ')' : ']';
  return s;
}

boost::program_options::options_description describe(const std::string& caption, const OptionTable& table) {
  namespace po = boost::program_options;
  po::options_description d(caption);
  for (const Option& o : table) {
    const std::string& def = o.default_value;
    const std::string help = help_of(o);
    switch (o.kind) {
      case OptionKind::flag: d.add_options()(o.name.c_str(), po::bool_switch(), help.c_str()); break;
      case OptionKind::numbers:
        if (!o.repeatable) {
          if (def.empty()) d.add_options()(o.name.c_str(), po::value<std::string>(), help.c_str());
          else d.add_options()(o.name.c_str(), po::value<std::string>()->default_value(def), help.c_str());
          break;
        }
        [[fallthrough]];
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
    } else if (o.kind == OptionKind::numbers) {
      (void)numbers_value(vm, table, name);
    } else if (o.kind == OptionKind::text && !o.words.empty()) {
      const std::string v = vm[name].as<std::string>();
      if (std::find(o.words.begin(), o.words.end(), v) == o.words.end())
        throw OptionError(name + " = '" + v + "' is not allowed; allowed: " + allowed_text(o));
    }
  }
}

const Option& option_named(const OptionTable& table, const std::string& name) {
  for (const Option& o : table)
    if (long_name(o) == name) return o;
  throw std::logic_error("no option " + name + " in the table");
}

void check_value(const OptionTable& table, const std::string& name, double v) {
  check_number(option_named(table, name), v);
}

void check_value(const Option& option, double v) { check_number(option, v); }

std::vector<double> parse_numbers(const Option& o, const std::string& text) {
  const std::string key = long_name(o);
  auto number = [&](const std::string& s) {
    try {
      size_t used = 0;
      const double v = std::stod(s, &used);
      if (used == s.size()) return v;
    } catch (const std::exception&) {
    }
    throw OptionError(key + ": '" + s + "' is not a number (expected a,b,c or start:stop:step; allowed: " +
                      allowed_text(o) + ")");
  };
  auto checked = [&](const std::string& s) {
    const double v = number(s);
    check_number(o, v);  // also refuses inf and nan
    return v;
  };
  std::vector<std::string> parts;
  const char sep = text.find(':') != std::string::npos ? ':' : ',';
  std::string part;
  std::istringstream in(text);
  while (std::getline(in, part, sep)) parts.push_back(part);
  if (parts.empty()) throw OptionError(key + ": empty list");

  std::vector<double> values;
  if (sep == ':') {
    if (parts.size() != 3) throw OptionError(key + ": a range is start:stop:step");
    const double start = checked(parts[0]), stop = checked(parts[1]);
    const double step = number(parts[2]);
    if (!(step > 0 && std::isfinite(step)) || stop < start)
      throw OptionError(key + ": range needs a finite step > 0 and stop >= start");
    // Counted in double first: a huge span would not fit the integer.
    const double span = std::floor((stop - start) / step + 1e-9);
    if (!(span < 1e6)) throw OptionError(key + ": range has more than 1e6 values");
    const auto n = static_cast<long>(span);
    for (long i = 0; i <= n; ++i) values.push_back(start + static_cast<double>(i) * step);
  } else {
    for (const auto& p : parts) values.push_back(checked(p));
  }
  return values;
}

std::vector<double> numbers_value(const boost::program_options::variables_map& vm, const OptionTable& table,
                                  const std::string& name) {
  const Option& o = option_named(table, name);
  if (o.kind != OptionKind::numbers) throw std::logic_error(name + " is not a list option");
  std::vector<double> values;
  if (!vm.count(name)) return values;
  const std::vector<std::string> lists =
      o.repeatable ? vm[name].as<std::vector<std::string>>() : std::vector<std::string>{vm[name].as<std::string>()};
  for (const auto& text : lists)
    for (const double v : parse_numbers(o, text)) values.push_back(v);
  return values;
}

bool given(const boost::program_options::variables_map& vm, const std::string& name) {
  return vm.count(name) && vm[name].as<bool>();
}

std::string text_value(const boost::program_options::variables_map& vm, const std::string& name) {
  return vm.count(name) ? vm[name].as<std::string>() : std::string();
}

namespace {

// The substitutions are protected; a derived class may name them.
struct SubstitutionsOf : boost::program_options::error_with_option_name {
  using error_with_option_name::m_substitutions;
};

}  // namespace

std::string error_text(const boost::program_options::error& e) {
  const auto* named = dynamic_cast<const boost::program_options::error_with_option_name*>(&e);
  if (!named) return e.what();
  // The values' '%' become a byte no message holds while the message is made.
  constexpr char kStandIn = '\x1f';
  auto& substitutions =
      const_cast<boost::program_options::error_with_option_name*>(named)->*(&SubstitutionsOf::m_substitutions);
  for (auto& entry : substitutions) std::replace(entry.second.begin(), entry.second.end(), '%', kStandIn);
  std::string text = named->what();
  for (auto& entry : substitutions) std::replace(entry.second.begin(), entry.second.end(), kStandIn, '%');
  std::replace(text.begin(), text.end(), kStandIn, '%');
  return text;
}

}  // namespace drumseg::options
