#include "config.h"
#include "theory/number_text.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <iomanip>
#include <limits>
#include <numeric>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>


namespace drumseg::sim {

namespace po = boost::program_options;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kAutoTimeStep = -1.0;  // run.dt = auto until finish_options

// One scalar key: where it lives in SimConfig and its allowed range.
struct Field {
  const char* key;
  const char* help;
  std::variant<double*, int*, unsigned long*> ptr;
  double lo, hi;
  bool lo_open;  // range excludes lo
};

std::vector<Field> fields(SimConfig& c) {
  return {
      {"case.nominal_Phi", "the paper's filling fraction of this case (-1: none)", &c.nominal_Phi, -1.0, 1.0, false},
      {"case.target_Phi", "fill to this measured Phi, choosing N at 1:1 (-1: use light.count, heavy.count)", &c.target_Phi, -1.0, 0.999, false},
      {"drum.radius", "drum inner radius R [m]", &c.drum_radius, 0.0, 10.0, true},
      {"drum.thickness", "drum thickness T_c (plate gap) [m]", &c.drum_thickness, 0.0, 10.0, true},
      {"vibration.frequency", "vibration frequency f [Hz]", &c.frequency, 0.0, 1e4, true},
      {"vibration.gamma", "dimensionless acceleration A(2 pi f)^2/g", &c.gamma, 0.0, 100.0, false},
      {"vibration.g", "gravitational acceleration [m/s^2]", &c.g, 0.0, 1e3, false},
      {"light.count", "number of light grains", &c.light.count, 0, 1e8, false},
      {"light.diameter", "light grain diameter [m]", &c.light.diameter, 0.0, 1.0, true},
      {"light.density", "light grain density [kg/m^3]", &c.light.density, 0.0, 1e6, true},
      {"light.youngs", "light grain Young's modulus [Pa]", &c.light.material.youngs_modulus, 0.0, 1e13, true},
      {"light.poisson", "light grain Poisson ratio", &c.light.material.poisson_ratio, -1.0, 0.4999, true},
      {"light.diameter_spread", "relative half-width of the light grains' uniform diameter distribution (0: all alike)", &c.light.diameter_spread, 0.0, 0.3, false},
      {"heavy.count", "number of heavy grains", &c.heavy.count, 0, 1e8, false},
      {"heavy.diameter", "heavy grain diameter [m]", &c.heavy.diameter, 0.0, 1.0, true},
      {"heavy.density", "heavy grain density [kg/m^3]", &c.heavy.density, 0.0, 1e6, true},
      {"heavy.youngs", "heavy grain Young's modulus [Pa]", &c.heavy.material.youngs_modulus, 0.0, 1e13, true},
      {"heavy.poisson", "heavy grain Poisson ratio", &c.heavy.material.poisson_ratio, -1.0, 0.4999, true},
      {"heavy.diameter_spread", "relative half-width of the heavy grains' uniform diameter distribution (0: all alike)", &c.heavy.diameter_spread, 0.0, 0.3, false},
      {"wall.youngs", "cylindrical wall (rim) Young's modulus [Pa]", &c.wall.youngs_modulus, 0.0, 1e13, true},
      {"wall.poisson", "cylindrical wall (rim) Poisson ratio", &c.wall.poisson_ratio, -1.0, 0.4999, true},
      {"plate.youngs", "end plates' Young's modulus [Pa] (-1: wall.youngs)", &c.plate.youngs_modulus, -1.0, 1e13, false},
      {"plate.poisson", "end plates' Poisson ratio (-1: wall.poisson)", &c.plate.poisson_ratio, -1.0, 0.4999, false},
      {"contact.restitution", "coefficient of restitution e (all contacts)", &c.restitution, 0.0, 1.0, true},
      {"contact.wall_restitution", "grain-rim restitution (-1: same as contact.restitution)", &c.wall_restitution, -1.0, 1.0, false},
      {"contact.plate_restitution", "grain-plate restitution (-1: same as contact.restitution)", &c.plate_restitution, -1.0, 1.0, false},
      {"contact.rolling_friction", "rolling friction mu_r: torque mu_r R* F_n against the rolling (constant directional torque; 0: none)", &c.rolling_friction, 0.0, 1.0, false},
      {"contact.friction", "grain-grain friction coefficient mu", &c.friction, 0.0, 10.0, false},
      {"contact.wall_friction", "grain-rim friction coefficient (-1: same as contact.friction)", &c.wall_friction, -1.0, 10.0, false},
      {"contact.plate_friction", "grain-plate friction coefficient (-1: same as the grain-rim friction)", &c.plate_friction, -1.0, 10.0, false},
      {"contact.limit_damping", "1: no attractive normal force at the end of a contact (F_n >= 0, LAMMPS' limit_damping); 0: Eq. 1 as printed", &c.limit_damping, 0, 1, false},
      {"contact.impact_speed", "impact speed [m/s] that dt must resolve with >= 20 steps", &c.impact_speed, 0.0, 100.0, true},
      {"run.dt", "time step [s], or auto (the default of a new run): the largest the contacts allow (>= 20 steps per Hertz contact at contact.impact_speed, >= 10 per half period of its tangential mode, for every species and wall pair; bench/README.md validates it)", &c.dt, 0.0, 1.0, true},
      {"run.duration", "simulated time of vibration [s]", &c.duration, 0.0, 1e6, false},
      {"run.seed", "random seed of the initial fill", &c.seed, 0.0, 1.8e19, false},
      {"run.skin", "Verlet-list skin [m]", &c.skin, 0.0, 1.0, true},
      {"run.settle_velocity", "rms speed [m/s] below which the poured bed is settled", &c.settle_velocity, 0.0, 100.0, true},
      {"run.settle_max_time", "longest settling time [s]", &c.settle_max_time, 0.0, 1e4, true},
      {"output.frame_interval", "simulated time between frames [s]", &c.frame_interval, 0.0, 1e6, true},
      {"output.wall_sample_interval", "simulated time between wall-contact samples [s] (0: none)", &c.wall_sample_interval, 0.0, 1e6, false},
      {"output.checkpoint_interval", "wall-clock time between checkpoints [s]", &c.checkpoint_interval, 0.0, 1e6, true},
      {"output.average_from", "start of the in-situ averages (flow rates, wall maps) [s]", &c.average_from, 0.0, 1e7, false},
      {"output.average_every", "steps between samples of the averages (coprime with the steps per period, 1/(f dt) rounded)", &c.average_every, 1, 1e6, false},
      {"output.block_time", "length of the stored block means of the averages [s], rounded down to whole double periods (>= 2 periods); analysis scans longer blocks from them", &c.block_time, 0.0, 1e6, true},
      {"output.map_theta_bins", "wall-force map bins in theta", &c.map_theta_bins, 1, 3600, false},
      {"output.map_phase_bins", "wall-force map bins in phase", &c.map_phase_bins, 1, 3600, false},
  };
}

double value_of(const Field& f) {
  return std::visit([](auto* p) { return static_cast<double>(*p); }, f.ptr);
}

// Shortest text that reads back to the same value.
std::string text_of(const Field& f) {
  return std::visit([](auto* p) {
    if constexpr (std::is_floating_point_v<std::remove_pointer_t<decltype(p)>>) return theory::number_text(*p);
    else return std::to_string(*p);
  }, f.ptr);
}


std::string range_text(const Field& f) {
  std::string s(f.lo_open ? "(" : "[");
  s += theory::number_text(f.lo);
  s += ", ";
  s += theory::number_text(f.hi);
  s += "]";
  return s;
}

[[noreturn]] void out_of_range(const std::string& key, double v, const std::string& allowed) {
  theory::throw_out_of_range(key, v, allowed);
}

// Sets a field from text: the whole text must be a finite number of the
// field's type ("-1" for an unsigned key, "2.5" or "abc" for an integer key,
// "inf" are errors naming the key and its range, not a wrapped or partial
// value). The range itself is checked by validate().
void set_from_text(const Field& f, const std::string& text) {
  std::string_view t = text;
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  std::visit([&](auto* p) {
    using T = std::remove_pointer_t<decltype(p)>;
    T v{};
    const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
    const bool whole = r.ec == std::errc() && r.ptr == t.data() + t.size() && !t.empty();
    bool finite = true;
    if constexpr (std::is_floating_point_v<T>) finite = std::isfinite(v);
    if (!whole || !finite)
      throw std::invalid_argument(f.key + std::string(" = '") + text + "' is not " +
                                  (std::is_integral_v<T> ? "an integer" : "a finite number") + "; allowed: " +
                                  range_text(f));
    *p = v;
  }, f.ptr);
}

const char* to_string(TangentialStiffness t) {
  return t == TangentialStiffness::paper ? "paper" : "mindlin";
}
const char* to_string(FillMethod m) { return m == FillMethod::pour ? "pour" : "lattice"; }

TangentialStiffness parse_tangential(const std::string& t) {
  if (t == "paper") return TangentialStiffness::paper;
  if (t == "mindlin") return TangentialStiffness::mindlin;
  throw std::invalid_argument("contact.tangential = " + t + " is not allowed; allowed: paper, mindlin");
}
FillMethod parse_fill(const std::string& m) {
  if (m == "pour") return FillMethod::pour;
  if (m == "lattice") return FillMethod::lattice;
  throw std::invalid_argument("fill.method = " + m + " is not allowed; allowed: pour, lattice");
}

}  // namespace

double SimConfig::amplitude() const { return gamma * g / (omega() * omega()); }
double SimConfig::omega() const { return 2.0 * std::numbers::pi * frequency; }

double hertz_contact_time(const SpeciesConfig& s, const Material* wall, double v) {
  const double r = s.diameter / 2.0;
  const double m = s.density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  const double r_star = wall ? r : r / 2.0;
  const double m_star = wall ? m : m / 2.0;
  const double e_star = effective_youngs(s.material, wall ? *wall : s.material);
  return 2.8683 * std::pow(m_star * m_star / (r_star * e_star * e_star * v), 0.2);
}

double auto_time_step(const SimConfig& c) {
  const double limit = max_time_step(c).dt_max;
  if (!(limit > 0.0 && limit <= 1.0) || !(c.frequency > 0.0)) return limit;  // finish_options refuses it
  // Only a sampling stride of at least 1 has a coprime period (gcd(0, n) = n);
  // validate refuses the others, and a period beyond a long has no stride to match.
  const double steps = 1.0 / (c.frequency * limit);
  if (c.average_every < 1 || !(steps < 1e15)) return limit;
  const double unit = std::pow(10.0, std::floor(std::log10(limit)) - 2.0);
  double dt = std::floor(limit / unit) * unit;  // three significant digits, never above the limit
  long per_period = std::max(1L, std::lround(1.0 / (c.frequency * dt)));
  while (std::gcd(static_cast<long>(c.average_every), per_period) != 1) {
    ++per_period;  // a shorter step: exactly per_period steps a period
    dt = 1.0 / (c.frequency * static_cast<double>(per_period));
  }
  return dt;
}

TimeStepLimit max_time_step(const SimConfig& c) {
  constexpr double kNormalSteps = 20.0, kTangentialSteps = 10.0;
  TimeStepLimit best{kInf, false, "", 0.0, 0.0};
  const Material plate = c.plate_material();
  for (const auto* s : {&c.light, &c.heavy}) {
    if (s->count == 0) continue;
    const std::string name = s == &c.light ? "light" : "heavy";
    for (const auto& [partner, what] : {std::pair<const Material*, std::string>{nullptr, name + "-" + name},
                                        {&c.wall, name + "-rim"}, {&plate, name + "-plate"}}) {
      const Material& b = partner ? *partner : s->material;
      const double st_over_sn = c.tangential == TangentialStiffness::paper
                                    ? 4.0
                                    : 4.0 * effective_shear(s->material, b) / effective_youngs(s->material, b);
      const double kappa = std::sqrt(3.5 * st_over_sn);
      SpeciesConfig smallest = *s;  // t_c goes as the diameter: the smallest grains set it
      smallest.diameter = s->smallest_diameter();
      const double t_c = hertz_contact_time(smallest, partner, c.impact_speed);
      if (t_c / kNormalSteps < best.dt_max) best = {t_c / kNormalSteps, false, what, t_c, kappa};
      if (t_c / kappa / kTangentialSteps < best.dt_max)
        best = {t_c / kappa / kTangentialSteps, true, what, t_c / kappa, kappa};
    }
  }
  return best;
}

void validate(const SimConfig& config) {
  SimConfig c = config;
  for (const auto& f : fields(c)) {
    const double v = value_of(f);
    const bool lo_ok = f.lo_open ? v > f.lo : v >= f.lo;
    if (!(lo_ok && v <= f.hi)) out_of_range(f.key, v, range_text(f));
  }
  if (c.nominal_Phi < 0.0 && c.nominal_Phi != -1.0)
    out_of_range("case.nominal_Phi", c.nominal_Phi, "-1 (none) or [0, 1]");
  if (c.target_Phi <= 0.0 && c.target_Phi != -1.0)
    out_of_range("case.target_Phi", c.target_Phi, "-1 (use the counts) or (0, 0.999]");
  if (c.wall_friction < 0.0 && c.wall_friction != -1.0)
    out_of_range("contact.wall_friction", c.wall_friction, "-1 (same as contact.friction) or [0, 10]");
  if (c.plate_friction < 0.0 && c.plate_friction != -1.0)
    out_of_range("contact.plate_friction", c.plate_friction, "-1 (same as the grain-rim friction) or [0, 10]");
  for (const auto& [key, e] : {std::pair<const char*, double>{"contact.wall_restitution", c.wall_restitution},
                                {"contact.plate_restitution", c.plate_restitution}})
    if (e <= 0.0 && e != -1.0) out_of_range(key, e, "-1 (same as contact.restitution) or (0, 1]");
  if (c.plate.youngs_modulus <= 0.0 && c.plate.youngs_modulus != -1.0)
    out_of_range("plate.youngs", c.plate.youngs_modulus, "-1 (same as wall.youngs) or (0, 1e13]");
  if (c.total_grains() < 1) throw std::invalid_argument("light.count + heavy.count = 0; need at least one grain");
  // The name goes into LAMMPS decks, INI files and reports line by line: a
  // newline in it would start a line of its own there.
  for (const unsigned char ch : c.name)
    if (ch < 0x20 || ch == 0x7f) {
      std::ostringstream s;
      s << "case.name has a control character (code " << static_cast<int>(ch)
        << "); allowed: printable text without newlines or tabs";
      throw std::invalid_argument(s.str());
    }
  for (const auto* s : {&c.light, &c.heavy}) {
    const char* name = s == &c.light ? "light.diameter" : "heavy.diameter";
    if (s->largest_diameter() >= c.drum_thickness)
      out_of_range(name, s->diameter, "(0, drum.thickness / (1 + diameter_spread) = " +
                                          theory::number_text(c.drum_thickness / (1.0 + s->diameter_spread)) + ")");
  }
  // Grains that cannot fit: their volume at random close packing (0.64) must
  // fit in the drum's volume. A fill to case.target_Phi chooses its own
  // counts: light.count and heavy.count are not used.
  const double v_drum = std::numbers::pi * c.drum_radius * c.drum_radius * c.drum_thickness;
  // <(1 + s u)^3> = 1 + s^2 for u uniform in [-1, 1].
  auto mean_cube = [](const SpeciesConfig& s) { return std::pow(s.diameter, 3) * (1.0 + s.diameter_spread * s.diameter_spread); };
  const double v_grains = std::numbers::pi / 6.0 * (c.light.count * mean_cube(c.light) + c.heavy.count * mean_cube(c.heavy));
  if (c.target_Phi < 0.0 && v_grains > 0.64 * v_drum) {
    std::ostringstream s;
    s << "light.count + heavy.count = " << c.total_grains()
      << " grains cannot fit the drum (their volume " << v_grains / v_drum
      << " of the drum's exceeds random close packing 0.64)";
    throw std::invalid_argument(s.str());
  }
  const TimeStepLimit limit = max_time_step(c);
  if (c.dt > limit.dt_max) {
    std::ostringstream why;
    if (limit.tangential)
      why << " (tangential mode of a " << limit.what << " contact at contact.impact_speed: it oscillates "
          << std::setprecision(3) << limit.kappa << " times faster than the normal one, half period "
          << std::setprecision(6) << limit.time << " s, needs >= 10 steps)";
    else
      why << " (normal mode: a " << limit.what << " Hertz contact at contact.impact_speed lasts "
          << std::setprecision(6) << limit.time << " s and needs >= 20 steps)";
    out_of_range("run.dt", c.dt, "(0, " + theory::number_text(limit.dt_max) + "]" + why.str());
  }
  // Not so small that a contact takes more than kMostStepsPerContact steps
  // (1e-300 s would "settle" a bed in a few steps of nothing happening).
  constexpr double kMostStepsPerContact = 1e5;
  const double dt_min = limit.dt_max * (limit.tangential ? 10.0 : 20.0) / kMostStepsPerContact;
  if (c.dt < dt_min)
    out_of_range("run.dt", c.dt, "[" + theory::number_text(dt_min) + ", " + theory::number_text(limit.dt_max) +
                                     "] (below, a " + limit.what + " contact would take more than 1e5 steps)");
  if (c.skin > c.light.smallest_diameter() || c.skin > c.heavy.smallest_diameter())
    out_of_range("run.skin", c.skin, "(0, smallest diameter]");
  // The in-situ averages sample every average_every steps; only a step
  // count coprime with the steps per period walks through every phase, so
  // that the means are uniform over the phase (a common factor repeats a
  // few phases and aliases the bounce into them).
  const long per_period = std::max(1L, std::lround(1.0 / (c.frequency * c.dt)));
  if (std::gcd(static_cast<long>(c.average_every), per_period) != 1) {
    long ok = c.average_every;
    while (std::gcd(ok, per_period) != 1) ++ok;
    throw std::invalid_argument("output.average_every = " + std::to_string(c.average_every) +
                                " shares a factor with the " + std::to_string(per_period) +
                                " steps per vibration period (1/(f dt), rounded), so the averages would sample only "
                                "some phases; allowed: a value coprime with " + std::to_string(per_period) +
                                ", e.g. " + std::to_string(ok));
  }
}

po::options_description sim_options(SimConfig& c, const std::string& caption) {
  po::options_description d(caption);
  // Parsed as text (set_from_text), so that a bad value's error names the range.
  for (const auto& f : fields(c))
    d.add_options()(f.key, po::value<std::string>()->default_value(std::string_view(f.key) == "run.dt" ? kNewRunTimeStep : text_of(f))->notifier([f, &c](const std::string& t) {
      if (std::string_view(f.key) == "run.dt" && t == "auto") c.dt = kAutoTimeStep;  // resolved by finish_options
      else set_from_text(f, t);
    }), f.help);
  d.add_options()("case.name", po::value<std::string>(&c.name)->default_value(c.name), "name of the case");
  d.add_options()("contact.tangential", po::value<std::string>()->default_value(to_string(c.tangential)),
                  "tangential stiffness: mindlin (S_t = 8 G* sqrt(R* d), LIGGGHTS' gran model hertz) or paper "
                  "(8 E* sqrt(R* d), Eq. 2 as printed)");
  d.add_options()("fill.method", po::value<std::string>()->default_value(to_string(c.fill)),
                  "initial fill: pour (random positions in batches above the bed, light first) or lattice "
                  "(jittered lattice sites, the fill of the first runs)");
  return d;
}

void finish_options(SimConfig& c, const po::variables_map& vm) {
  if (vm.count("contact.tangential")) c.tangential = parse_tangential(vm["contact.tangential"].as<std::string>());
  if (vm.count("fill.method")) c.fill = parse_fill(vm["fill.method"].as<std::string>());
  // Last: the limit depends on the strings converted above.
  if (c.dt == kAutoTimeStep) {
    const double dt = auto_time_step(c);
    if (!(dt > 0.0 && dt <= 1.0))
      throw std::invalid_argument("run.dt = auto: the contacts give no time step in (0, 1] s (got " + theory::number_text(dt) +
                                  "); check the materials, diameters and contact.impact_speed");
    c.dt = dt;
    c.dt_auto = true;
  }
}

std::map<std::string, std::string> to_key_values(const SimConfig& config) {
  SimConfig c = config;
  std::map<std::string, std::string> kv;
  for (const auto& f : fields(c)) kv[f.key] = text_of(f);
  kv["contact.tangential"] = to_string(c.tangential);
  kv["fill.method"] = to_string(c.fill);
  kv["case.name"] = c.name;
  return kv;
}

SimConfig from_key_values(const std::map<std::string, std::string>& kv) {
  SimConfig c;
  // Texts without these keys were written by runs made before them.
  c.light.diameter_spread = c.heavy.diameter_spread = 0.0;
  c.fill = FillMethod::lattice;
  c.tangential = TangentialStiffness::paper;
  for (auto& f : fields(c)) {
    const auto it = kv.find(f.key);
    if (it != kv.end()) set_from_text(f, it->second);
  }
  if (const auto it = kv.find("case.name"); it != kv.end()) c.name = it->second;
  if (const auto it = kv.find("contact.tangential"); it != kv.end()) c.tangential = parse_tangential(it->second);
  if (const auto it = kv.find("fill.method"); it != kv.end()) c.fill = parse_fill(it->second);
  return c;
}

}  // namespace drumseg::sim
