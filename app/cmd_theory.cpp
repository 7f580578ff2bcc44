// drumseg theory: tables and plots of the closed-form model — the wall drive
// Fbar_tau/(m g) of Eq. 4, the predicted convection direction, the ratio of
// the drive to the net buoyant force of Eq. 5, and the zero crossings of
// Eq. 4 — for a list of filling fractions Phi. --plot draws the paper's
// Fig. 8b. The fill height is for the paper's drum (theory::kPaperDrumRadius).
#include <cmath>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "cli.h"
#include "commands.h"
#include "options/option_table.h"
#include "plots/fig8b.h"
#include "plots/terminal.h"
#include "theory/buoyancy.h"
#include "theory/geometry.h"
#include "theory/paper_parameters.h"
#include "theory/table.h"
#include "theory/wall_drive.h"
#include "schema/json_fields.h"

namespace drumseg::app {
namespace {


struct TheoryOptions {
  theory::TableSpec spec;        // the table's values; spec.mu: the first --mu
  std::vector<double> mus;       // --plot draws all
  bool mus_defaulted = true;     // no --mu given: plot the paper's Fig. 8b frictions
  bool json = false;
  std::string plot;
};

// A number option over a theory range (theory/table.h), its default the
// table's (the paper's drum and grains).
Option in_range(const std::string& name, const theory::Range& r, double default_value, const std::string& help) {
  const Option o = real(name, r.lo, r.hi, options::number_text(default_value), help);
  return r.lo_open ? open_below(o) : o;
}

// The ranges are theory::validate's (theory/table.h), which the Python
// module shares; the defaults are theory::TableSpec's.
OptionTable theory_table() {
  using namespace theory;
  const TableSpec d;
  return {
      repeatable(numbers("mu", kMuRange.lo, kMuRange.hi, options::number_text(d.mu),
                         "grain-wall friction coefficient(s); repeat the option or give a comma list; the table uses "
                         "the first, --plot draws all (without --mu: the paper's " +
                             options::numbers_text({kPaperFrictions.begin(), kPaperFrictions.end()}) + ")")),
      in_range("gamma", kGammaRange, d.gamma, "dimensionless vibration acceleration Gamma = A (2 pi f)^2 / g"),
      numbers("Phi", kPhiRange.lo, kPhiRange.hi, "0:1:0.01", "filling fractions, comma list a,b,c or range start:stop:step"),
      in_range("rho-heavy", kDensityRange, d.rho_heavy, "heavy grain density [kg/m^3]"),
      in_range("rho-light", kDensityRange, d.rho_light, "light grain density [kg/m^3]"),
      in_range("diameter", kDiameterRange, d.diameter, "grain diameter [m]"),
      in_range("g", kGravityRange, d.g, "gravitational acceleration [m/s^2]"),
      flag("json", "print one JSON object instead of the table"),
      text("plot", "write Fig. 8b to this file (.png, .pdf or .svg)"),
      flag("force", "overwrite an existing --plot file"),
  };
}

TheoryOptions read_options(const po::variables_map& vm, const OptionTable& table) {
  check(vm, table);
  TheoryOptions o;
  o.mus = numbers_value(vm, table, "mu");
  o.mus_defaulted = vm["mu"].defaulted();
  o.spec.mu = o.mus.front();
  o.spec.gamma = vm["gamma"].as<double>();
  const bool is_range = vm["Phi"].as<std::string>().find(':') != std::string::npos;
  for (double Phi : numbers_value(vm, table, "Phi")) {
    // start + i*step carries rounding error (0.07000000000000001): keep 12 decimals.
    if (is_range) Phi = std::round(Phi * 1e12) / 1e12;
    o.spec.Phis.push_back(Phi);
  }
  o.spec.rho_heavy = vm["rho-heavy"].as<double>();
  o.spec.rho_light = vm["rho-light"].as<double>();
  o.spec.diameter = vm["diameter"].as<double>();
  o.spec.g = vm["g"].as<double>();
  try {
    theory::validate(o.spec);  // what the table cannot say: rho-heavy above rho-light
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }

  o.json = given(vm, "json");
  if (vm.count("plot")) {
    o.plot = vm["plot"].as<std::string>();
    try {
      plots::image_format_for_path(o.plot);
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("plot: ") + e.what());
    }
    check_output_file(o.plot, given(vm, "force"));
    if (!o.mus_defaulted && o.mus.size() > plots::kFig8bMaxCurves)
      throw UsageError("mu: --plot draws at most " + std::to_string(plots::kFig8bMaxCurves) + " values, got " +
                       std::to_string(o.mus.size()));
  }
  return o;
}

void print_json(std::ostream& out, const TheoryOptions& o, nlohmann::ordered_json j) {
  if (!o.plot.empty()) j["plot"] = o.plot;
  out << analysis::json_text(j, 2) << "\n";
}

void print_table(std::ostream& out, const TheoryOptions& o, const nlohmann::ordered_json& j) {
  const auto& b = j["buoyancy"];
  const theory::TableSpec& s = o.spec;
  out << "Eq. 4 wall drive and Eq. 5 buoyancy (right half of the drum, + = counterclockwise)\n"
      << "  mu = " << j["mu"].get<double>() << ", Gamma = " << s.gamma << ", rho_h = " << s.rho_heavy
      << " kg/m^3, rho_l = " << s.rho_light << " kg/m^3, d = " << s.diameter << " m, g = " << s.g
      << " m/s^2, R = " << s.R << " m\n"
      << "  F_B = " << b["F_B_N"].get<double>() << " N, net vertical force: heavy "
      << b["net_force_heavy_N"].get<double>() << " N, light " << b["net_force_light_N"].get<double>() << " N\n"
      << "  drive/buoyancy = |Fbar_tau| / |F_B - m_p g| with m = rho_eff V0\n\n";
  out << std::right << std::setw(8) << "Phi" << std::setw(12) << "phi [rad]" << std::setw(11) << "H_f [m]"
      << std::setw(11) << "Fbar/mg" << std::setw(11) << "direction" << std::setw(16) << "drive/buoyancy"
      << "\n";
  out << std::fixed;
  for (const auto& r : j["table"]) {
    out << std::setw(8) << std::setprecision(4) << r["Phi"].get<double>() << std::setw(12) << std::setprecision(5)
        << r["phi_rad"].get<double>() << std::setw(11) << std::setprecision(6) << r["H_f_m"].get<double>()
        << std::setw(11) << std::setprecision(5) << r["Fbar_over_mg"].get<double>() << std::setw(11)
        << r["direction"].get<std::string>() << std::setw(16) << std::setprecision(4)
        << r["drive_to_buoyancy"].get<double>() << "\n";
  }
  const auto angles = j["zero_crossings_phi_rad"].get<std::vector<double>>();
  out << "\nzero crossings of Fbar_tau (phi = 0 excluded):";
  if (angles.empty()) out << " none";
  out << "\n";
  for (const double phi : angles) {
    out << "  phi = " << std::setprecision(6) << phi << " rad (" << std::setprecision(2)
        << phi * 180 / std::numbers::pi << " deg), Phi = " << std::setprecision(6)
        << theory::filling_fraction(phi) << "\n";
  }
  out.unsetf(std::ios::floatfield);
  if (!o.plot.empty()) out << "\nwrote Fig. 8b to " << o.plot << "\n";
}

}  // namespace

int run_theory(const Args& args) {
  const OptionTable table = theory_table();
  const auto opts = describe("theory options", table);
  const Parsed parsed = parse_command(args, opts);
  if (parsed.help) {
    print_help(std::cout, "drumseg theory [options]", opts);
    return 0;
  }
  const TheoryOptions o = read_options(parsed.vm, table);
  const auto result = theory::table_json(o.spec);
  if (!o.plot.empty()) {
    const std::vector<double> plotted =
        o.mus_defaulted ? std::vector<double>(theory::kPaperFrictions.begin(), theory::kPaperFrictions.end()) : o.mus;
    plots::plot_fig8b(o.plot, plotted, o.spec.gamma);
  }
  if (o.json) {
    print_json(std::cout, o, result);
  } else {
    print_table(std::cout, o, result);
  }
  return 0;
}

}  // namespace drumseg::app
