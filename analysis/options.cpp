#include "options.h"

#include <sstream>
#include <stdexcept>

namespace drumseg::analysis {

namespace po = boost::program_options;

std::vector<long> parse_id_list(const std::string& key, const std::string& text) {
  std::vector<long> out;
  std::istringstream in(text);
  std::string part;
  while (std::getline(in, part, ',')) {
    try {
      size_t used = 0;
      const long v = std::stol(part, &used);
      if (used != part.size()) throw std::invalid_argument(part);
      out.push_back(v);
    } catch (const std::exception&) {
      throw std::invalid_argument(key + ": '" + part + "' is not an integer (expected a comma list like 1,2)");
    }
  }
  if (out.empty()) throw std::invalid_argument(key + ": empty list");
  return out;
}

po::options_description reader_options() {
  po::options_description o("trajectory reader options (LAMMPS/LIGGGHTS dumps; drumseg files carry their own)");
  o.add_options()
      ("dt", po::value<double>(), "seconds per timestep, for dumps without ITEM: TIME")
      ("heavy-types", po::value<std::string>(), "atom types of the heavy grains, comma list (others: light)")
      ("light-types", po::value<std::string>(), "atom types of the light grains, comma list (others: heavy)")
      ("drum", po::value<std::string>(), "INI file describing the drum (keys: centre, radius, thickness, axis, "
                                         "frame, frequency, gamma, g, phase0, grain_diameter)")
      ("drum-centre", po::value<std::string>(), "drum centre x,y,z at rest [m] (default 0,0.01,0.05: bottom at z = 0)")
      ("drum-radius", po::value<double>(), "drum radius R [m] (default 0.05)")
      ("drum-thickness", po::value<double>(), "drum thickness T_c [m] (default 0.02)")
      ("drum-axis", po::value<std::string>(), "file axis along the drum axis: y (default) or x")
      ("frame", po::value<std::string>(), "dump coordinates: lab (default; drum moves A sin(2 pi f t + psi0)) or drum")
      ("frequency", po::value<double>(), "vibration frequency f [Hz] (default 20)")
      ("gamma", po::value<double>(), "Gamma = A (2 pi f)^2 / g (default 2.4)")
      ("g", po::value<double>(), "gravitational acceleration [m/s^2] (default 9.8)")
      ("phase0", po::value<double>(), "vibration phase psi0 at t = 0 [rad] (default 0)")
      ("grain-diameter", po::value<double>(), "grain diameter [m] when a dump has no radius column (default 0.004)");
  return o;
}

DumpOptions dump_options_from(const po::variables_map& vm) {
  DumpOptions d;
  if (vm.count("drum")) d.drum = read_drum_file(vm["drum"].as<std::string>());
  const std::pair<const char*, const char*> keys[] = {
      {"drum-centre", "centre"}, {"drum-radius", "radius"}, {"drum-thickness", "thickness"},
      {"drum-axis", "axis"},     {"frame", "frame"},        {"frequency", "frequency"},
      {"gamma", "gamma"},        {"g", "g"},                {"phase0", "phase0"},
      {"grain-diameter", "grain_diameter"}};
  for (const auto& [option, key] : keys) {
    if (!vm.count(option)) continue;
    const auto& value = vm[option].value();
    std::ostringstream text;
    text.precision(17);
    if (const auto* s = boost::any_cast<std::string>(&value)) text << *s;
    else text << boost::any_cast<double>(value);
    try {
      set_drum_key(d.drum, key, text.str());
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string(option) + ": " + e.what());
    }
  }
  validate(d.drum);
  if (vm.count("dt")) {
    d.dt = vm["dt"].as<double>();
    if (!(d.dt > 0 && d.dt < 1e3)) throw std::invalid_argument("dt = " + std::to_string(d.dt) + " must be in (0, 1e3) s");
  }
  auto types = [&](const char* key) {
    std::vector<int> out;
    if (vm.count(key))
      for (const long v : parse_id_list(key, vm[key].as<std::string>())) out.push_back(static_cast<int>(v));
    return out;
  };
  d.heavy_types = types("heavy-types");
  d.light_types = types("light-types");
  return d;
}

po::options_description analysis_options() {
  po::options_description o("analysis options");
  o.add_options()
      ("from", po::value<double>(),
       "start of the averaging window [s] (default: the steady-state time of the mass centres, else the middle of the file)")
      ("steady-window", po::value<double>()->default_value(10.0),
       "window of the steady-state detector [s], at most a third of the file; 0: no detector, the middle of the file")
      ("steady-floor", po::value<double>()->default_value(AnalysisOptions{}.steady_floor_diameters),
       "drift the steady-state detector ignores, in grain diameters, in [0, 100]")
      ("to", po::value<double>(), "end of the averaging window [s] (default: the end of the file)")
      ("flow", po::value<std::string>()->default_value("transport"),
       "the Q̄ the classifier uses: transport (the grains' drift over whole periods, the roll), eulerian-lab "
       "(boxes fixed in the lab, lab v_z: the paper's Eq. 6), eulerian-drum (boxes and v_z in the drum frame) or "
       "period-mean-eulerian (Eq. 6 of the trajectories averaged over cycles of whole periods)")
      ("blocks", po::value<int>()->default_value(10), "fewest blocks at the plateau of the standard error's blocking scan (fewer: window too short), in [2, 10000]")
      ("theta-bins", po::value<int>()->default_value(36), "wall-force map bins in theta, in [1, 10000]")
      ("phase-bins", po::value<int>()->default_value(24), "wall-force map bins in phase, in [1, 10000]")
      ("mu", po::value<double>(), "grain-wall friction for Eq. 4 (default: the file's, else 0.28)");
  return o;
}

AnalysisOptions analysis_options_from(const po::variables_map& vm) {
  AnalysisOptions a;
  if (vm.count("from")) a.t_from = vm["from"].as<double>();
  if (vm.count("to")) a.t_to = vm["to"].as<double>();
  const double w = vm["steady-window"].as<double>();
  if (!(w >= 0 && w <= 1e6))
    throw std::invalid_argument("steady-window = " + std::to_string(w) + " is out of range; allowed: [0, 1e6] s");
  a.steady_window = w > 0;
  a.steady_floor_diameters = vm["steady-floor"].as<double>();
  if (!(a.steady_floor_diameters >= 0 && a.steady_floor_diameters <= 100))
    throw std::invalid_argument("steady-floor = " + std::to_string(a.steady_floor_diameters) +
                                " is out of range; allowed: [0, 100] grain diameters");
  if (w > 0) a.steady.window = w;
  if (vm.count("from") && vm.count("to") && a.t_to < a.t_from)
    throw std::invalid_argument("to = " + std::to_string(a.t_to) + " is before from = " + std::to_string(a.t_from));
  const std::string flow = vm["flow"].as<std::string>();
  const auto estimator = flow_estimator_from(flow);
  if (!estimator)
    throw std::invalid_argument("flow = '" + flow + "' is not allowed; allowed: transport, eulerian-lab, eulerian-drum, "
                                "period-mean-eulerian");
  a.flow = *estimator;
  auto int_in = [&](const char* key, int lo, int hi) {
    const int x = vm[key].as<int>();
    if (x < lo || x > hi)
      throw std::invalid_argument(std::string(key) + " = " + std::to_string(x) + " is out of range; allowed: [" +
                                  std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return x;
  };
  a.blocks = int_in("blocks", 2, 10000);
  a.theta_bins = int_in("theta-bins", 1, 10000);
  a.phase_bins = int_in("phase-bins", 1, 10000);
  if (vm.count("mu")) {
    a.wall_friction = vm["mu"].as<double>();
    if (!(a.wall_friction >= 0 && a.wall_friction <= 10))
      throw std::invalid_argument("mu = " + std::to_string(a.wall_friction) + " is out of range; allowed: [0, 10]");
  }
  return a;
}

po::options_description classifier_options() {
  const ClassifierThresholds t;
  po::options_description o("classifier thresholds");
  o.add_options()
      ("vertical-threshold", po::value<double>()->default_value(t.vertical, "0.35"),
       "|I_v| at or above which a weakly convecting bed is bne (light on top) or rbne")
      ("radial-threshold", po::value<double>()->default_value(t.radial, "0.15"),
       "I_r at or above which the heavy grains form a core (dumpling; ccw-two-eye with Qbar < 0)")
      ("eyes-threshold", po::value<double>()->default_value(t.eyes, "0.15"),
       "I_e at or above which the heavy grains form two off-axis eyes")
      ("significance", po::value<double>()->default_value(t.significance),
       "convection needs |Qbar| >= this many standard errors")
      ("min-column-speed", po::value<double>()->default_value(t.min_column_speed, "2.5e-5"),
       "convection needs |Qbar| L_z / N_column >= this [m/s]")
      ("min-qbar", po::value<double>()->default_value(t.min_qbar, "0"), "convection needs |Qbar| >= this [1/s]");
  return o;
}

ClassifierThresholds thresholds_from(const po::variables_map& vm) {
  ClassifierThresholds t;
  t.vertical = vm["vertical-threshold"].as<double>();
  t.radial = vm["radial-threshold"].as<double>();
  t.eyes = vm["eyes-threshold"].as<double>();
  t.significance = vm["significance"].as<double>();
  t.min_column_speed = vm["min-column-speed"].as<double>();
  t.min_qbar = vm["min-qbar"].as<double>();
  validate(t);
  return t;
}

}  // namespace drumseg::analysis
