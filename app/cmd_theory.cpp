// drumseg theory: tables and plots of the closed-form model — the wall drive
// Fbar_tau/(m g) of Eq. 4, the predicted convection direction, the ratio of
// the drive to the net buoyant force of Eq. 5, and the zero crossings of
// Eq. 4 — for a list of filling fractions Phi. --plot draws the paper's
// Fig. 8b. Drum radius R = 0.05 m (the paper's drum) for the fill height.
#include <cmath>
#include <iomanip>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "cli.h"
#include "commands.h"
#include "analysis/option_table.h"
#include "plots/fig8b.h"
#include "plots/terminal.h"
#include "theory/buoyancy.h"
#include "theory/geometry.h"
#include "theory/table.h"
#include "theory/wall_drive.h"

namespace drumseg::app {
namespace {

constexpr double kDrumRadius = 0.05;  // m, the paper's drum (2R = 100 mm)
constexpr size_t kMaxPlottedMus = 6;

struct TheoryOptions {
  std::vector<double> mus;       // the table uses mus.front()
  bool mus_defaulted = true;     // no --mu given: plot the paper's 0.1 and 0.28
  double gamma = 2.4;
  std::vector<double> Phis;
  double rho_heavy = 7900;
  double rho_light = 2500;
  double diameter = 0.004;
  double g = 9.8;
  bool json = false;
  std::string plot;
};

// The numbers' ranges are theory::validate's (theory/table.h), which the
// Python module shares: checked there, named here in the help.
po::options_description theory_options() {
  const auto number = [](const char* name, const char* def, const char* help) {
    return real(name, -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), def, help);
  };
  return describe(
      "theory options",
      {texts("mu", "grain-wall friction coefficient(s), each in [0, 10]; repeat the option or give a comma list; the "
                   "table uses the first, --plot draws all (without --mu: the paper's 0.1 and 0.28)", "0.28"),
       number("gamma", "2.4", "dimensionless vibration acceleration Gamma = A (2 pi f)^2 / g, in (0, 100]"),
       text("Phi", "filling fractions, comma list a,b,c or range start:stop:step, each in [0, 1]", "0:1:0.01"),
       number("rho-heavy", "7900", "heavy grain density [kg/m^3], in [1, 1e5]"),
       number("rho-light", "2500", "light grain density [kg/m^3], in [1, 1e5]"),
       number("diameter", "0.004", "grain diameter [m], in [1e-6, 0.1]"),
       number("g", "9.8", "gravitational acceleration [m/s^2], in [0.1, 100]"),
       flag("json", "print one JSON object instead of the table"),
       text("plot", "write Fig. 8b to this file (.png, .pdf or .svg)")});
}

theory::TableSpec table_spec(const TheoryOptions& o) {
  theory::TableSpec s;
  s.mu = o.mus.front();
  s.gamma = o.gamma;
  s.Phis = o.Phis;
  s.rho_heavy = o.rho_heavy;
  s.rho_light = o.rho_light;
  s.diameter = o.diameter;
  s.g = o.g;
  s.R = kDrumRadius;
  return s;
}

TheoryOptions read_options(const po::variables_map& vm) {
  TheoryOptions o;
  for (const auto& text : vm["mu"].as<std::vector<std::string>>()) {
    for (const double mu : parse_number_list("mu", text, 0.0, 10.0)) o.mus.push_back(mu);
  }
  o.mus_defaulted = vm["mu"].defaulted();

  o.gamma = vm["gamma"].as<double>();
  const auto Phi_text = vm["Phi"].as<std::string>();
  const bool is_range = Phi_text.find(':') != std::string::npos;
  for (double Phi : parse_number_list("Phi", Phi_text, 0.0, 1.0)) {
    // start + i*step carries rounding error (0.07000000000000001): keep 12 decimals.
    if (is_range) Phi = std::round(Phi * 1e12) / 1e12;
    o.Phis.push_back(Phi);
  }
  o.rho_heavy = vm["rho-heavy"].as<double>();
  o.rho_light = vm["rho-light"].as<double>();
  o.diameter = vm["diameter"].as<double>();
  o.g = vm["g"].as<double>();
  try {
    theory::validate(table_spec(o));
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
    if (!o.mus_defaulted && o.mus.size() > kMaxPlottedMus)
      throw UsageError("mu: --plot draws at most " + std::to_string(kMaxPlottedMus) + " values, got " +
                       std::to_string(o.mus.size()));
  }
  return o;
}

void print_json(std::ostream& out, const TheoryOptions& o, nlohmann::ordered_json j) {
  if (!o.plot.empty()) j["plot"] = o.plot;
  out << j.dump(2) << "\n";
}

void print_table(std::ostream& out, const TheoryOptions& o, const nlohmann::ordered_json& j) {
  const auto& b = j["buoyancy"];
  out << "Eq. 4 wall drive and Eq. 5 buoyancy (right half of the drum, + = counterclockwise)\n"
      << "  mu = " << j["mu"].get<double>() << ", Gamma = " << o.gamma << ", rho_h = " << o.rho_heavy
      << " kg/m^3, rho_l = " << o.rho_light << " kg/m^3, d = " << o.diameter << " m, g = " << o.g
      << " m/s^2, R = " << kDrumRadius << " m\n"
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
  const auto opts = theory_options();
  const Parsed parsed = parse_command(args, opts);
  if (parsed.help) {
    print_help(std::cout, "drumseg theory [options]", opts);
    return 0;
  }
  const TheoryOptions o = read_options(parsed.vm);
  const auto table = theory::table_json(table_spec(o));
  if (!o.plot.empty()) {
    const std::vector<double> plotted = o.mus_defaulted ? std::vector<double>{0.1, 0.28} : o.mus;
    plots::plot_fig8b(o.plot, plotted, o.gamma);
  }
  if (o.json) {
    print_json(std::cout, o, table);
  } else {
    print_table(std::cout, o, table);
  }
  return 0;
}

}  // namespace drumseg::app
