#include "analysis_options.h"

#include <limits>
#include <sstream>
#include <stdexcept>

#include "theory/paper_parameters.h"

namespace drumseg::analysis {

namespace po = boost::program_options;
using namespace drumseg::options;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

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

const OptionTable& reader_table() {
  // The drum keys are checked by the drum description (drum_description.h),
  // after the --drum file and these options are merged.
  const io::DrumDescription d;
  const auto dflt = [](double v) { return " (default " + number_text(v) + ")"; };
  static const OptionTable table = {
      open_above(open_below(real("dt", 0, 1e3, "", "seconds per timestep, for dumps without ITEM: TIME"))),
      text("heavy-types", "atom types of the heavy grains, comma list (others: light)"),
      text("light-types", "atom types of the light grains, comma list (others: heavy)"),
      text("drum", "INI file describing the drum (keys: centre, radius, thickness, axis, "
                   "frame, frequency, gamma, g, phase0, grain_diameter)"),
      text("drum-centre", "drum centre x,y,z at rest [m] (default " + numbers_text({d.centre_x, d.centre_y, d.centre_z}) +
                              ": bottom at z = 0)"),
      real("drum-radius", -kInf, kInf, "", "drum radius R [m]" + dflt(d.radius)),
      real("drum-thickness", -kInf, kInf, "", "drum thickness T_c [m]" + dflt(d.thickness)),
      text("drum-axis", "file axis along the drum axis: y (default) or x"),
      text("frame", "dump coordinates: lab (default; drum moves A sin(2 pi f t + psi0)) or drum"),
      real("frequency", -kInf, kInf, "", "vibration frequency f [Hz]" + dflt(d.frequency)),
      real("gamma", -kInf, kInf, "", "Gamma = A (2 pi f)^2 / g" + dflt(d.gamma)),
      real("g", -kInf, kInf, "", "gravitational acceleration [m/s^2]" + dflt(d.g)),
      real("phase0", -kInf, kInf, "", "vibration phase psi0 at t = 0 [rad]" + dflt(d.phase0)),
      real("grain-diameter", -kInf, kInf, "", "grain diameter [m] when a dump has no radius column" + dflt(d.grain_diameter)),
  };
  return table;
}

po::options_description reader_options() {
  return describe("trajectory reader options (LAMMPS/LIGGGHTS dumps; drumseg files carry their own)", reader_table());
}

io::DumpOptions dump_options_from(const po::variables_map& vm) {
  check(vm, reader_table());
  io::DumpOptions d;
  if (vm.count("drum")) d.drum = io::read_drum_file(vm["drum"].as<std::string>());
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
      io::set_drum_key(d.drum, key, text.str());
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string(option) + ": " + e.what());
    }
  }
  validate(d.drum);
  if (vm.count("dt")) d.dt = vm["dt"].as<double>();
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

const OptionTable& analysis_table() {
  static const OptionTable table = [] {
    const AnalysisOptions d;  // the defaults
    std::vector<std::string> flows;
    for (const FlowEstimator e : kFlowEstimators) flows.push_back(to_string(e));
    return OptionTable{
        real("from", 0.0, kInf, "",
             "start of the averaging window [s] (default: the steady-state time of the mass centres, else the middle "
             "of the file)"),
        real("steady-window", 0, 1e6, number_text(d.steady.window),
             "window of the steady-state detector [s], at most a third of the file; 0: no detector, the middle of the "
             "file"),
        real("steady-floor", 0, 100, number_text(d.steady_floor_diameters),
             "drift the steady-state detector ignores, in grain diameters"),
        real("to", 0.0, kInf, "", "end of the averaging window [s] (default: the end of the file)"),
        choice("flow", flows, to_string(d.flow),
               "the Q̄ the classifier uses: transport (the grains' drift over whole periods, the roll), eulerian-lab "
               "(boxes fixed in the lab, lab v_z: the paper's Eq. 6), eulerian-drum (boxes and v_z in the drum frame) "
               "or period-mean-eulerian (Eq. 6 of the trajectories averaged over cycles of whole periods)"),
        integer("blocks", 2, 10000, number_text(d.blocks),
                "fewest blocks at the plateau of the standard error's blocking scan (fewer: window too short)"),
        integer("theta-bins", 1, 10000, number_text(d.theta_bins), "wall-force map bins in theta"),
        integer("phase-bins", 1, 10000, number_text(d.phase_bins), "wall-force map bins in phase"),
        real("mu", 0, 10, "", "grain-wall friction for Eq. 4 (default: the file's, else " + number_text(theory::kDefaultFriction) + ")"),
    };
  }();
  return table;
}

po::options_description analysis_options() { return describe("analysis options", analysis_table()); }

AnalysisOptions analysis_options_from(const po::variables_map& vm) {
  check(vm, analysis_table());
  AnalysisOptions a;
  if (vm.count("from")) a.t_from = vm["from"].as<double>();
  if (vm.count("to")) a.t_to = vm["to"].as<double>();
  if (vm.count("from") && vm.count("to") && a.t_to < a.t_from)
    throw std::invalid_argument("to = " + std::to_string(a.t_to) + " is before from = " + std::to_string(a.t_from));
  const double w = vm["steady-window"].as<double>();
  a.steady_window = w > 0;
  if (w > 0) a.steady.window = w;
  a.steady_floor_diameters = vm["steady-floor"].as<double>();
  a.flow = *flow_estimator_from(vm["flow"].as<std::string>());
  a.blocks = vm["blocks"].as<int>();
  a.theta_bins = vm["theta-bins"].as<int>();
  a.phase_bins = vm["phase-bins"].as<int>();
  if (vm.count("mu")) a.wall_friction = vm["mu"].as<double>();
  return a;
}

const OptionTable& classifier_table() {
  const ClassifierThresholds t;
  const auto threshold = [&](const char* key, const std::string& help) {
    const ThresholdLimit& l = threshold_limit(key);
    return real(key, l.lo, l.hi, number_text(t.*l.value), help);
  };
  static const OptionTable table = {
      threshold("vertical-threshold", "|I_v| at or above which a weakly convecting bed is bne (light on top) or rbne"),
      threshold("radial-threshold",
                "I_r at or above which the heavy grains form a core (dumpling; ccw-two-eye with Qbar < 0)"),
      threshold("eyes-threshold", "I_e at or above which the heavy grains form two off-axis eyes"),
      threshold("significance", "convection needs |Qbar| >= this many standard errors"),
      threshold("min-column-speed", "convection needs |Qbar| L_z / N_column >= this [m/s]"),
      threshold("min-qbar", "convection needs |Qbar| >= this [1/s]"),
  };
  return table;
}

po::options_description classifier_options() { return describe("classifier thresholds", classifier_table()); }

ClassifierThresholds thresholds_from(const po::variables_map& vm) {
  check(vm, classifier_table());
  ClassifierThresholds t;
  t.vertical = vm["vertical-threshold"].as<double>();
  t.radial = vm["radial-threshold"].as<double>();
  t.eyes = vm["eyes-threshold"].as<double>();
  t.significance = vm["significance"].as<double>();
  t.min_column_speed = vm["min-column-speed"].as<double>();
  t.min_qbar = vm["min-qbar"].as<double>();
  return t;
}

}  // namespace drumseg::analysis
