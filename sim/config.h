// SimConfig: every parameter of a drum simulation, with the defaults of
// ../shared/reference/parameters.md, its INI keys (section.key) and its
// validation. Validation happens once, here, at the config boundary; an error
// names the key and its allowed range. SI units throughout.
#pragma once

#include <algorithm>
#include <map>
#include <string>

#include <boost/program_options.hpp>

#include "contact.h"
#include "theory/paper_parameters.h"
#include "theory/wall_drive.h"

namespace drumseg::sim {

struct SpeciesConfig {
  int count;
  double diameter;  // [m] the mean diameter
  double density;   // [kg/m^3]
  Material material;
  // Each grain's diameter is drawn uniformly from diameter (1 +- spread): a
  // slightly polydisperse bed does not crystallise as a monodisperse one
  // does under vibration (0: every grain of the species alike).
  double diameter_spread = 0.05;
  double largest_diameter() const { return diameter * (1.0 + diameter_spread); }
  double smallest_diameter() const { return diameter * (1.0 - diameter_spread); }
};

// How the drum is filled before the vibration (initial_fill.h).
enum class FillMethod { pour, lattice };

struct SimConfig {
  // [case]
  std::string name = "drum";   // label in reports
  double nominal_Phi = -1.0;   // the paper's Phi for this case; < 0: none
  double target_Phi = -1.0;    // fill to this measured Phi (choosing N, 1:1); < 0: use the counts
  // [drum]
  double drum_radius = theory::kPaperDrumRadius;  // R [m]
  double drum_thickness = theory::kPaperDrumThickness;  // T_c [m]
  // [vibration]
  double frequency = theory::kPaperFrequency;  // f [Hz]
  double gamma = theory::kPaperGamma;  // Gamma = A (2 pi f)^2 / g
  double g = theory::kStandardGravity;  // [m/s^2]
  // [grains]: species 0 = light (glass), 1 = heavy (steel)
  SpeciesConfig light{1200, theory::kGrainDiameter, theory::kGlassDensity, {1e7, 0.22}};
  SpeciesConfig heavy{1200, theory::kGrainDiameter, theory::kSteelDensity, {1e7, 0.30}};
  // [wall]: the cylindrical rim
  Material wall{1e7, 0.30};
  // [plate]: the two flat end plates (y = 0 and y = T_c); -1: the wall's value
  Material plate{-1.0, -1.0};
  // [contact]
  double restitution = 0.9;
  double wall_restitution = -1.0;   // grain-rim; < 0: same as restitution
  double plate_restitution = -1.0;  // grain-plate; < 0: same as restitution
  double rolling_friction = 0.0;    // mu_r of the constant directional torque (all contacts)
  double friction = theory::kDefaultFriction;  // grain-grain
  double wall_friction = -1.0;   // grain-rim; < 0: same as friction
  double plate_friction = -1.0;  // grain-plate; < 0: same as the grain-rim friction
  int limit_damping = 0;         // 1: F_n >= 0, no attraction at the end of a contact
  // S_t = 8 G* sqrt(R* d) as LIGGGHTS' gran model hertz, whose terms Eq. 2
  // reproduces (parameters.md: the printed E* is read as a typo for G*).
  TangentialStiffness tangential = TangentialStiffness::mindlin;
  double impact_speed = 0.5;  // [m/s] speed at which dt must resolve a collision
  // [fill]
  FillMethod fill = FillMethod::pour;
  // [run]
  double dt = 1e-5;                 // [s]; a new run's default is kNewRunTimeStep (sim_options)
  bool dt_auto = false;             // dt was chosen by run.dt = auto (not stored: the run keeps the value)
  double duration = 2.0;            // [s] of vibration after settling
  unsigned long seed = 1;
  double skin = 0.001;              // Verlet skin [m] (0.4-1.3 mm measured: bench/README.md)
  double settle_velocity = 0.01;    // rms speed [m/s] below which the bed counts as settled
  double settle_max_time = 3.0;     // [s] of settling at most
  // [output]
  double frame_interval = 0.01;        // [s] between trajectory frames
  double wall_sample_interval = 0.0;   // [s] between wall-contact samples (0: off)
  double checkpoint_interval = 60.0;   // [s] of wall-clock time between checkpoints
  double average_from = 0.0;   // [s] in-situ averages (flow rates, wall maps) from this time on
  int average_every = 7;       // steps between samples of the averages (coprime to steps per period)
  double block_time = 0.1;     // [s] stored block means (2 periods at 20 Hz; the analysis's blocking scan pairs them)
  int map_theta_bins = 72;     // wall-force map bins in theta
  int map_phase_bins = 40;     // wall-force map bins in phase

  double amplitude() const;          // A = Gamma g / (2 pi f)^2
  double omega() const;              // 2 pi f
  double grain_wall_friction() const { return wall_friction < 0.0 ? friction : wall_friction; }
  double grain_plate_friction() const { return plate_friction < 0.0 ? grain_wall_friction() : plate_friction; }
  Material plate_material() const {
    return {plate.youngs_modulus < 0.0 ? wall.youngs_modulus : plate.youngs_modulus,
            plate.poisson_ratio == -1.0 ? wall.poisson_ratio : plate.poisson_ratio};
  }
  double grain_wall_restitution() const { return wall_restitution < 0.0 ? restitution : wall_restitution; }
  double grain_plate_restitution() const { return plate_restitution < 0.0 ? restitution : plate_restitution; }
  int total_grains() const { return light.count + heavy.count; }
  double largest_diameter() const { return std::max(light.largest_diameter(), heavy.largest_diameter()); }
};

// Throws std::invalid_argument("KEY = VALUE is out of range; allowed: ...")
// for the first invalid key, including a run.dt that resolves either mode of a
// contact at impact_speed too coarsely (max_time_step) and grain counts that
// cannot fit.
void validate(const SimConfig& c);

// Hertz contact duration [s] of a head-on impact at relative speed v of two
// grains of one species (or, with a `wall` material, of one grain onto a flat
// wall of it); elastic (e = 1) closed form 2.87 (m*^2 / (R* E*^2 v))^{1/5}.
double hertz_contact_time(const SpeciesConfig& s, const Material* wall, double v);

// The largest run.dt the contacts allow, over grain-grain (each species),
// grain-rim and grain-plate contacts at contact.impact_speed, and which mode
// sets it. Normal mode: the Hertz contact time t_c needs >= 20 steps. The
// tangential mode oscillates kappa = sqrt(7/2 S_t/S_n) times faster at every
// overlap (S_t/S_n = 4 with the paper's S_t, 4 G*/E* with Mindlin's; 7/2 =
// 1 + m r^2/I: the contact point of a sphere with I = 2/5 m r^2 moves 7/2
// times as far under a tangential force as under a normal one), so its half
// period over the contact is t_c/kappa (kappa = 3.74 with the paper's S_t); it
// needs >= 10 steps, i.e. 20 steps per period, where velocity Verlet's phase
// error (omega dt)^2/24 stays below 0.5 %.
struct TimeStepLimit {
  double dt_max;     // [s]
  bool tangential;   // the tangential mode sets dt_max
  std::string what;  // "light-light", "heavy-rim", ...
  double time;       // t_c (normal) or t_c/kappa (tangential) of that contact [s]
  double kappa;      // omega_t / omega_n of that contact
};
TimeStepLimit max_time_step(const SimConfig& c);

// run.dt = auto: the largest dt that max_time_step allows, rounded down to
// three significant digits; if the steps per period, 1/(f dt) rounded,
// share a factor with output.average_every (validate()), the dt of the next
// larger whole number of steps per period that does not. At it a head-on
// impact keeps its Hertz duration within 2 % and its restitution within
// 1 % for e >= 0.7 (1-2 % low at e = 0.5-0.6; tests/sim_time_step_test.cpp).
double auto_time_step(const SimConfig& c);

// run.dt of a new run made from the options (sim_options' default, resolved
// by finish_options): the largest step the contacts allow, which the drum's
// statistics validate against 1e-5 s (bench/README.md). A resumed or
// continued run keeps the dt it was made with.
inline constexpr const char* kNewRunTimeStep = "auto";

// The options for every key, bound to `c` (its current values are the
// defaults, except run.dt: kNewRunTimeStep), under `caption`. Keys: drum.radius, vibration.gamma,
// light.count, heavy.density, contact.tangential (paper|mindlin), run.dt,
// output.frame_interval, ...
boost::program_options::options_description sim_options(SimConfig& c,
                                                          const std::string& caption = "Simulation keys (INI section.key)");

// Completes a SimConfig after the options were parsed: converts strings
// (contact.tangential, fill.method), copies defaults that depend on others
// and resolves run.dt = auto (setting dt_auto).
void finish_options(SimConfig& c, const boost::program_options::variables_map& vm);

// Every key and its value as text, for HDF5 attributes and reports.
std::map<std::string, std::string> to_key_values(const SimConfig& c);

// Reads an INI text (as written by to_key_values) back into a SimConfig. A
// key the text lacks keeps its default, except the keys that came after the
// first runs: their absence means the model of those runs (fill.method =
// lattice, *.diameter_spread = 0, contact.tangential = paper).
SimConfig from_key_values(const std::map<std::string, std::string>& kv);

}  // namespace drumseg::sim
