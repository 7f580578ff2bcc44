// drumseg theory: tables and plots of the closed-form model — the wall drive
// Fbar_tau/(m g) of Eq. 4, the predicted convection direction, the ratio of
// the drive to the net buoyant force of Eq. 5, and the zero crossings of
// Eq. 4 — for a list of filling fractions Phi. --plot draws the paper's
// Fig. 8b. Drum radius R = 0.05 m (the paper's drum) for the fill height.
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
#include "plots/fig8b.h"
#include "plots/terminal.h"
#include "theory/buoyancy.h"
#include "theory/geometry.h"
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

po::options_description theory_options() {
  po::options_description opts("theory options");
  opts.add_options()
      ("mu", po::value<std::vector<std::string>>()->default_value({"0.28"}, "0.28"),
       "grain-wall friction coefficient(s), each in [0, 10]; repeat the option or give a comma "
       "list; the table uses the first, --plot draws all (without --mu: the paper's 0.1 and 0.28)")
      ("gamma", po::value<double>()->default_value(2.4, "2.4"),
       "dimensionless vibration acceleration Gamma = A (2 pi f)^2 / g, in (0, 100]")
      ("Phi", po::value<std::string>()->default_value("0:1:0.01"),
       "filling fractions, comma list a,b,c or range start:stop:step, each in [0, 1]")
      ("rho-heavy", po::value<double>()->default_value(7900), "heavy grain density [kg/m^3], in [1, 1e5]")
      ("rho-light", po::value<double>()->default_value(2500), "light grain density [kg/m^3], in [1, 1e5]")
      ("diameter", po::value<double>()->default_value(0.004, "0.004"), "grain diameter [m], in [1e-6, 0.1]")
      ("g", po::value<double>()->default_value(9.8, "9.8"), "gravitational acceleration [m/s^2], in [0.1, 100]")
      ("json", po::bool_switch(), "print one JSON object instead of the table")
      ("plot", po::value<std::string>(), "write Fig. 8b to this file (.png, .pdf or .svg)");
  return opts;
}

TheoryOptions read_options(const po::variables_map& vm) {
  TheoryOptions o;
  for (const auto& text : vm["mu"].as<std::vector<std::string>>()) {
    for (const double mu : parse_number_list("mu", text, 0.0, 10.0)) {
      check_range("mu", mu, 0.0, 10.0);
      o.mus.push_back(mu);
    }
  }
  o.mus_defaulted = vm["mu"].defaulted();

  o.gamma = vm["gamma"].as<double>();
  if (!(o.gamma > 0 && o.gamma <= 100)) {
    std::ostringstream msg;
    msg << "gamma = " << o.gamma << " is out of range; allowed: (0, 100]";
    throw UsageError(msg.str());
  }

  const auto Phi_text = vm["Phi"].as<std::string>();
  const bool is_range = Phi_text.find(':') != std::string::npos;
  for (double Phi : parse_number_list("Phi", Phi_text, 0.0, 1.0)) {
    // start + i*step carries rounding error (0.07000000000000001): keep 12 decimals.
    if (is_range) Phi = std::round(Phi * 1e12) / 1e12;
    check_range("Phi", Phi, 0.0, 1.0);
    o.Phis.push_back(Phi);
  }

  o.rho_heavy = vm["rho-heavy"].as<double>();
  o.rho_light = vm["rho-light"].as<double>();
  o.diameter = vm["diameter"].as<double>();
  o.g = vm["g"].as<double>();
  check_range("rho-heavy", o.rho_heavy, 1.0, 1e5);
  check_range("rho-light", o.rho_light, 1.0, 1e5);
  check_range("diameter", o.diameter, 1e-6, 0.1);
  check_range("g", o.g, 0.1, 100.0);
  if (!(o.rho_heavy > o.rho_light)) {
    std::ostringstream msg;
    msg << "rho-heavy = " << o.rho_heavy << " must exceed rho-light = " << o.rho_light;
    throw UsageError(msg.str());
  }

  o.json = vm["json"].as<bool>();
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

struct Row {
  double Phi, phi, H_f, drive, ratio;
  theory::Direction direction;
};

std::vector<Row> make_table(const TheoryOptions& o) {
  std::vector<Row> rows;
  const double mu = o.mus.front();
  for (const double Phi : o.Phis) {
    Row r{};
    r.Phi = Phi;
    r.phi = theory::filling_angle(Phi);
    r.H_f = theory::fill_height(r.phi, kDrumRadius);
    r.drive = theory::mean_tangential_drive_over_mg(r.phi, mu, o.gamma);
    r.direction = theory::direction_of(r.drive);
    r.ratio = theory::drive_to_buoyancy_ratio(Phi, mu, o.gamma, o.rho_heavy, o.rho_light);
    rows.push_back(r);
  }
  return rows;
}

void print_json(std::ostream& out, const TheoryOptions& o, const std::vector<Row>& rows) {
  using Json = nlohmann::ordered_json;
  const double mu = o.mus.front();
  const double volume = theory::sphere_volume(o.diameter);
  const double rho_eff = theory::effective_density(o.rho_heavy, o.rho_light);
  Json j;
  j["mu"] = mu;
  j["gamma"] = o.gamma;
  j["zero_crossings_Phi"] = theory::zero_crossing_fractions(mu, o.gamma);
  j["zero_crossings_phi_rad"] = theory::zero_crossing_angles(mu, o.gamma);
  j["parameters"] = {{"rho_heavy", o.rho_heavy}, {"rho_light", o.rho_light}, {"diameter_m", o.diameter},
                     {"g", o.g},                 {"R_m", kDrumRadius}};
  j["buoyancy"] = {
      {"rho_eff", rho_eff},
      {"V0_m3", volume},
      {"F_B_N", theory::buoyant_force(rho_eff, volume, o.g)},
      {"net_force_heavy_N", theory::net_vertical_force(theory::Species::heavy, o.rho_heavy, o.rho_light, o.diameter, o.g)},
      {"net_force_light_N", theory::net_vertical_force(theory::Species::light, o.rho_heavy, o.rho_light, o.diameter, o.g)},
      {"drive_mass", "mean grain mass rho_eff V0"}};
  Json table = Json::array();
  for (const auto& r : rows) {
    table.push_back({{"Phi", r.Phi},
                     {"phi_rad", r.phi},
                     {"H_f_m", r.H_f},
                     {"Fbar_over_mg", r.drive},
                     {"direction", theory::to_string(r.direction)},
                     {"drive_to_buoyancy", r.ratio}});
  }
  j["table"] = std::move(table);
  if (!o.plot.empty()) j["plot"] = o.plot;
  out << j.dump(2) << "\n";
}

void print_table(std::ostream& out, const TheoryOptions& o, const std::vector<Row>& rows) {
  const double mu = o.mus.front();
  const double volume = theory::sphere_volume(o.diameter);
  const double rho_eff = theory::effective_density(o.rho_heavy, o.rho_light);
  out << "Eq. 4 wall drive and Eq. 5 buoyancy (right half of the drum, + = counterclockwise)\n"
      << "  mu = " << mu << ", Gamma = " << o.gamma << ", rho_h = " << o.rho_heavy
      << " kg/m^3, rho_l = " << o.rho_light << " kg/m^3, d = " << o.diameter << " m, g = " << o.g
      << " m/s^2, R = " << kDrumRadius << " m\n"
      << "  F_B = " << theory::buoyant_force(rho_eff, volume, o.g) << " N, net vertical force: heavy "
      << theory::net_vertical_force(theory::Species::heavy, o.rho_heavy, o.rho_light, o.diameter, o.g)
      << " N, light "
      << theory::net_vertical_force(theory::Species::light, o.rho_heavy, o.rho_light, o.diameter, o.g)
      << " N\n"
      << "  drive/buoyancy = |Fbar_tau| / |F_B - m_p g| with m = rho_eff V0\n\n";
  out << std::right << std::setw(8) << "Phi" << std::setw(12) << "phi [rad]" << std::setw(11) << "H_f [m]"
      << std::setw(11) << "Fbar/mg" << std::setw(11) << "direction" << std::setw(16) << "drive/buoyancy"
      << "\n";
  out << std::fixed;
  for (const auto& r : rows) {
    out << std::setw(8) << std::setprecision(4) << r.Phi << std::setw(12) << std::setprecision(5) << r.phi
        << std::setw(11) << std::setprecision(6) << r.H_f << std::setw(11) << std::setprecision(5) << r.drive
        << std::setw(11) << theory::to_string(r.direction) << std::setw(16) << std::setprecision(4)
        << r.ratio << "\n";
  }
  const auto angles = theory::zero_crossing_angles(mu, o.gamma);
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
  const auto rows = make_table(o);
  if (!o.plot.empty()) {
    const std::vector<double> plotted = o.mus_defaulted ? std::vector<double>{0.1, 0.28} : o.mus;
    plots::plot_fig8b(o.plot, plotted, o.gamma);
  }
  if (o.json) {
    print_json(std::cout, o, rows);
  } else {
    print_table(std::cout, o, rows);
  }
  return 0;
}

}  // namespace drumseg::app
