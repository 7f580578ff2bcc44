#include "lammps_export.h"
#include "theory/number_text.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "sim/simulation.h"

namespace drumseg::app {

namespace {

constexpr double kPi = std::numbers::pi;

const sim::SpeciesConfig& species_config(const sim::SimConfig& c, int s) {
  return s == sim::kLight ? c.light : c.heavy;
}

std::string sig(double v, int digits = 6) {
  std::ostringstream s;
  s.precision(digits);
  s << v;
  return s.str();
}

// "hertz/material E e_in nu tangential mindlin k_t x_gamma_t mu damping tsuji [limit_damping]"
std::string model_args(const sim::LammpsContact& c, const sim::LammpsConstants& k) {
  return "hertz/material " + number(c.youngs) + " " + number(k.tsuji_input) + " " + number(c.poisson) +
         " tangential mindlin " + number(c.kt) + " " + number(c.x_gamma_t) + " " + number(c.mu) +
         " damping tsuji" + (k.limit_damping ? " limit_damping" : "");
}

std::string contact_line(const std::string& what, const sim::LammpsContact& c) {
  return "# " + what + ": E* = " + sig(c.e_star, 9) + " Pa, E passed = " + sig(c.youngs, 9) +
         " Pa, nu passed = " + number(c.poisson) + ", k_t = " + sig(c.kt, 9) + " Pa, x_gamma_t = " +
         sig(c.x_gamma_t, 9) + ", mu = " + number(c.mu) + "\n";
}

}  // namespace

std::string number(double v) { return theory::number_text(v); }

long steps_for(double seconds, double dt, const std::string& what) {
  if (!(seconds > 0.0) || !std::isfinite(seconds))
    theory::throw_out_of_range(what, seconds, "> 0 s");
  const double n = std::max(1.0, std::round(seconds / dt));
  if (n > 4.6e18) throw std::invalid_argument(what + " = " + number(seconds) + " s is too many steps of " + number(dt) + " s");
  return static_cast<long>(n);
}

namespace {

// The deck's comment header and its variables (drum, vibration, time step).
void deck_header(std::ostream& d, const sim::SimConfig& c, const sim::LammpsConstants& k, const DeckOptions& o, long nsteps,
                 long every) {
  d << "# drum.in: LAMMPS input deck for drumseg case '" << c.name << "', written by `drumseg export lammps`.\n"
    << "# The same drum, grains, contact model (paper Eqs. 1-2) and initial bed as\n"
    << "# `drumseg simulate --config case.ini`, for LAMMPS 29 Sep 2021 (Debian package lammps,\n"
    << "# binary lmp, GRANULAR package). The matching is explained below and was checked with\n"
    << "# head-on collisions in drumseg's bench/peers/lammps (README.md there).\n"
    << "#\n"
    << "#   lmp -in drum.in                        (in this directory)\n"
    << "#   mpirun -np N lmp -in drum.in\n"
    << "#   lmp -in drum.in -var nsteps 500        (a shorter run)\n"
    << "#\n"
    << "# Frame: lab. At t = 0 the drum at rest is drumseg's drum frame (DESIGN.md: x horizontal,\n"
    << "# y along the axis in [0, Tc], z up, circle centre (x, z) = (0, R)); then the whole drum\n"
    << "# (cylinder and both end plates) moves with z_vib = A sin(2 pi f t), t = step dt from the\n"
    << "# start of this deck. SI units.\n";
  if (o.start_time != 0.0)
    d << "# Continued state: the bed is drumseg's state at t0 = " << number(o.start_time) << " s; the drum moves with\n"
      << "# z_vib(t0 + t) - z_vib(t0): its displacement starts at 0, where the bed's drum frame is, at the bed's\n"
      << "# phase 2 pi f t0 and velocity z_vib'(t0) (drum.ini has that phase and offset for classify).\n";
  d << "\n"
    << "# ---- drum, vibration, time step (drum.*, vibration.*, run.*)\n"
    << "variable        R         equal " << number(k.radius) << "   # drum.radius [m]\n"
    << "variable        Tc        equal " << number(k.thickness) << "   # drum.thickness [m]\n"
    << "variable        f         equal " << number(k.frequency) << "   # vibration.frequency [Hz]\n"
    << "variable        Gamma     equal " << number(k.gamma) << "   # vibration.gamma = A (2 pi f)^2 / g\n"
    << "variable        g         equal " << number(k.g) << "   # vibration.g [m/s^2]\n"
    << "variable        A         equal " << number(k.amplitude) << "   # Gamma g / (2 pi f)^2 [m]\n"
    << "variable        dt        equal " << number(k.dt) << "   # run.dt [s]\n"
    << "variable        skin      equal " << number(k.skin) << "   # run.skin: neighbour skin [m]\n"
    << "variable        nsteps    index " << nsteps << "   # " << number(o.duration) << " s of vibration\n"
    << "variable        dumpevery index " << every << "   # dump every " << number(every * k.dt) << " s\n"
    << "\n";
}

// The contact model's comments: how Eqs. 1-2 map onto pair granular.
void deck_contact_model(std::ostream& d, const sim::LammpsConstants& k) {
  const bool paper = k.tangential == sim::TangentialStiffness::paper;
  const char* pair_what[3] = {"light-light", "light-heavy", "heavy-heavy"};
  d << "# ---- contact model (paper Eqs. 1-2) in pair granular\n"
    << "# Eq. 1: F_n = 4/3 E* sqrt(R*) d^3/2 - 2 sqrt(5/6) beta sqrt(S_n m*) V_n, S_n = 2 E* a, a = sqrt(R* d),\n"
    << "#   1/E* = (1 - nu_i^2)/E_i + (1 - nu_j^2)/E_j. hertz/material E e nu forms E* = E/(2(1 - nu^2)):\n"
    << "#   each pair gets nu = (nu_i + nu_j)/2 and E = 2(1 - nu^2) E* (equal materials: their own E, nu).\n"
    << "# damping tsuji: F_damp = alpha sqrt(m* 4/3 E* a) V_n with alpha = P(e_in) = 1.2728 - 4.2783 e_in\n"
    << "#   + 11.087 e_in^2 - 22.348 e_in^3 + 27.467 e_in^4 - 18.022 e_in^5 + 4.8218 e_in^6. Eq. 1's damping\n"
    << "#   is 2 sqrt(5/6)|beta| sqrt(2 E* a m*) = sqrt(5)|beta| sqrt(4/3 E* a m*), so alpha = sqrt(5)|beta|.\n"
    << "#   e = " << number(k.restitution) << " (contact.restitution): beta = ln e / sqrt(ln^2 e + pi^2) = "
    << sig(k.beta, 9) << ", alpha = " << sig(k.alpha, 9) << ";\n"
    << "#   P(e_in) = alpha by bisection: e_in = " << sig(k.tsuji_input, 9) << " (passing e itself would give alpha = "
    << sig(sim::tsuji_alpha(k.restitution), 6) << ").\n"
    << "# Eq. 2 with tangential mindlin k_t x_gamma_t mu: F_t = -k_t a d_t - x_gamma_t alpha sqrt(m* 4/3 E* a) V_t,\n"
    << "#   capped at mu |F_n|. Eq. 2's S_t d_t - 2 sqrt(5/6) beta sqrt(S_t m*) V_t needs k_t = S_t / a and\n"
    << "#   x_gamma_t = sqrt(S_t / S_n), both passed explicitly (NULL would be LAMMPS' own k_t).\n";
  if (paper)
    d << "#   contact.tangential = paper: S_t = 8 E* a (Eq. 2 as printed), so k_t = 8 E*, x_gamma_t = 2.\n";
  else
    d << "#   contact.tangential = mindlin: S_t = 8 G* a, 1/G* = 2(2 - nu_i)(1 + nu_i)/E_i + 2(2 - nu_j)(1 + nu_j)/E_j,\n"
      << "#   so k_t = 8 G*, x_gamma_t = sqrt(4 G*/E*).\n";
  if (k.limit_damping)
    d << "# contact.limit_damping = 1: every contact ends in limit_damping, F_n >= 0 (no attraction at the\n"
      << "#   end of a contact), as in drumseg.\n"
      << "# Difference that remains: the data file carries no contact history, so the tangential springs\n"
      << "#   of the settled bed start from zero.\n";
  else
    d << "# Differences that remain: LAMMPS caps F_t at mu |F_n| where drumseg uses mu max(F_n, 0) (only a\n"
      << "#   damped contact's last steps differ); the data file carries no contact history, so the\n"
      << "#   tangential springs of the settled bed start from zero.\n";
  d << "variable        e_tsuji   equal " << number(k.tsuji_input) << "   # tsuji input for e = " << number(k.restitution)
    << "\n";
  for (int p = 0; p < 3; ++p)
    d << "# " << pair_what[p] << ": E* = " << sig(k.pair[p].e_star, 9) << " Pa, G* = " << sig(k.pair[p].g_star, 9)
      << " Pa, k_t = " << sig(k.pair[p].kt, 9) << " Pa, x_gamma_t = " << sig(k.pair[p].x_gamma_t, 9)
      << ", mu = " << number(k.pair[p].mu) << "\n";
  d << "\n";
}

// The drum wall's comments: one region or rim and plates, and the wall fixes' caveats.
void deck_wall(std::ostream& d, const sim::LammpsConstants& k) {
  if (!k.separate_plates)
    d << "# ---- the drum wall: region drum, a cylinder along y (axis (x, z) = (0, R), y in [0, Tc])\n"
      << "# whose side is the cylindrical wall and whose two closed ends are the end plates, moving with\n"
      << "# z_vib; one fix wall/gran/region per grain type (the wall's E* depends on the grain's material).\n";
  else
    d << "# ---- the drum wall: the plates differ from the rim (plate.*, contact.plate_friction), so\n"
      << "# region rim is a cylinder along y (axis (x, z) = (0, R), y in [0, Tc]) with open ends, and\n"
      << "# regions front (y = 0) and back (y = Tc) are planes, all moving with z_vib; one fix\n"
      << "# wall/gran/region per grain type and region (E* depends on the grain's material). (A union\n"
      << "# of the two planes is not seen by this build's fix wall/gran/region: one fix per plate.)\n";
  d << "# This build's fix wall/gran hertz/material forms E/(2(1 - nu)) (fix_wall_gran.cpp) where the\n"
    << "#   pair style has E/(2(1 - nu^2)): it gets E = 2(1 - nu) E*_wall (grain and wall of one\n"
    << "#   material: E/(1 + nu)). m* = m_i is automatic; k_t = 8 E*_wall or 8 G*_wall is passed.\n"
    << "# The cylinder's contact radius is LAMMPS' own (R* = 2R r/(2R - r), 1 % above the flat\n"
    << "#   wall's r that drumseg uses); the plates are flat (R* = r).\n"
    << "# The fixes are created right before the one `run`: this build re-applies the tsuji\n"
    << "#   polynomial to a wall fix's damping on every run (init), so a second `run` (or a\n"
    << "#   write_restart before it) with the same fix would damp far too much (e = 0.9 -> 0.2).\n"
    << "#   To continue, unfix and re-create every wall fix before each further run.\n";
  for (int s = 0; s < 2; ++s) {
    const std::string grain = s == 0 ? "light" : "heavy";
    d << contact_line(grain + (k.separate_plates ? "-rim" : "-wall"), k.wall[s]);
    if (k.separate_plates) d << contact_line(grain + "-plate", k.plate[s]);
  }
}

// Set-up, pair coefficients, the moving drum region(s) and the fixes.
void deck_setup(std::ostream& d, const sim::LammpsConstants& k, const DeckOptions& o) {
  const char* pair_names[3] = {"1 1", "1 2", "2 2"};
  d << "\n"
    << "# ---- set-up\n"
    << "units           si\n"
    << "atom_style      sphere\n"
    << "atom_modify     map array\n"
    << "boundary        f f f\n"
    << "comm_modify     vel yes\n"
    << "processors      * 1 1\n"
    << "read_data       " << o.data_file << "\n"
    << "reset_timestep  0\n"
    << "timestep        ${dt}\n"
    << "neighbor        ${skin} bin\n"
    << "neigh_modify    delay 0 every 1 check yes\n"
    << "group           light type 1\n"
    << "group           heavy type 2\n"
    << "\n"
    << "pair_style      granular\n";
  for (int p = 0; p < 3; ++p)
    d << "pair_coeff      " << pair_names[p] << " " << model_args(k.pair[p], k) << "\n";
  d << "\n"
    << (o.start_time == 0.0 ? std::string("variable        zvib equal v_A*sin(2*PI*v_f*step*dt)\n")
                            : "variable        t0 equal " + number(o.start_time) + "   # drumseg's time of the bed [s]\n" +
                                  "variable        zvib equal v_A*(sin(2*PI*v_f*(step*dt+v_t0))-sin(2*PI*v_f*v_t0))\n");
  if (!k.separate_plates)
    d << "region          drum cylinder y 0 ${R} ${R} 0 ${Tc} side in move NULL NULL v_zvib units box\n";
  else
    d << "region          rim cylinder y 0 ${R} ${R} 0 ${Tc} side in open 1 open 2 move NULL NULL v_zvib units box\n"
      << "region          front plane 0 0 0 0 1 0 side in move NULL NULL v_zvib units box\n"
      << "region          back plane 0 ${Tc} 0 0 -1 0 side in move NULL NULL v_zvib units box\n";
  d << "fix             grav all gravity ${g} vector 0 0 -1\n"
    << "fix             integ all nve/sphere\n";
  const char* groups[2] = {"light", "heavy"};
  for (int s = 0; s < 2; ++s)
    d << "fix             wall_" << groups[s] << " " << groups[s] << " wall/gran/region granular "
      << model_args(k.wall[s], k) << " region " << (k.separate_plates ? "rim" : "drum") << "\n";
  if (k.separate_plates)
    for (const char* plate : {"front", "back"})
      for (int s = 0; s < 2; ++s)
        d << "fix             " << plate << "_" << groups[s] << " " << groups[s] << " wall/gran/region granular "
          << model_args(k.plate[s], k) << " region " << plate << "\n";
}

// Thermo, the dump drumseg reads, and the run.
void deck_output(std::ostream& d, const sim::SimConfig& c, const sim::LammpsConstants& k, const DeckOptions& o) {
  const bool both = c.light.count > 0 && c.heavy.count > 0;
  d << "\n"
    << "# ---- output: thermo (kinetic energies [J], z_vib [m], mass centres in the drum frame [m])\n"
    << "# and the lab-frame dump that `drumseg classify --dt " << number(k.dt) << "` reads (id type x y z vx vy vz\n"
    << "# radius mass, sorted by id; type 1 = light, type 2 = heavy; time = TIMESTEP dt). No\n"
    << "# `dump_modify time yes`: this build writes ITEM: TIME before ITEM: TIMESTEP, which\n"
    << "# drumseg's dump reader does not accept.\n"
    << "compute         ket all ke\n"
    << "compute         ker all erotate/sphere\n";
  if (both)
    d << "variable        zl equal xcm(light,z)-v_zvib\n"
      << "variable        zh equal xcm(heavy,z)-v_zvib\n"
      << "thermo_style    custom step time atoms c_ket c_ker v_zvib v_zl v_zh\n";
  else
    d << "variable        zc equal xcm(all,z)-v_zvib\n"
      << "thermo_style    custom step time atoms c_ket c_ker v_zvib v_zc\n";
  d << "thermo_modify   norm no lost error\n"
    << "thermo          ${dumpevery}\n"
    << "dump            traj all custom ${dumpevery} " << o.dump_file << " id type x y z vx vy vz radius mass\n"
    << "dump_modify     traj sort id format float %.9g\n"
    << "\n"
    << "run             ${nsteps}\n";
}

}  // namespace

std::string deck_text(const sim::SimConfig& c, const sim::LammpsConstants& k, const DeckOptions& o) {
  const long nsteps = steps_for(o.duration, k.dt, "--duration");
  const long every = steps_for(o.dump_interval, k.dt, "--dump-interval");
  if (every > nsteps)
    theory::throw_out_of_range("--dump-interval", o.dump_interval, "(0, duration = " + number(o.duration) + " s]");
  std::ostringstream d;
  deck_header(d, c, k, o, nsteps, every);
  deck_contact_model(d, k);
  deck_wall(d, k);
  deck_setup(d, k, o);
  deck_output(d, c, k, o);
  return d.str();
}

std::string data_text(const sim::SimConfig& c, const Bed& bed) {
  const size_t n = bed.species.size();
  if (bed.x.size() != n || bed.v.size() != n || bed.w.size() != n || (!bed.radius.empty() && bed.radius.size() != n))
    throw std::invalid_argument("data_text: species, x, v, w (and radius) must have the same length");
  const double a = c.amplitude();
  const double v_drum = a * c.omega() * std::cos(c.omega() * bed.time);  // z_vib'(t0)
  const double pad = c.largest_diameter();
  std::ostringstream d;
  d << "LAMMPS data file: drumseg case '" << c.name << "', " << n
    << (bed.time == 0.0 ? std::string(" grains poured and settled by drumseg (drum frame at rest = lab frame at t = 0)")
                        : " grains of a drumseg state at t0 = " + number(bed.time) + " s (drum frame = lab frame at the deck's start)")
    << "\n\n"
    << n << " atoms\n"
    << "2 atom types\n\n"
    << number(-c.drum_radius - pad) << " " << number(c.drum_radius + pad) << " xlo xhi\n"
    << number(-pad) << " " << number(c.drum_thickness + pad) << " ylo yhi\n"
    << number(-a - pad) << " " << number(2.0 * c.drum_radius + a + pad) << " zlo zhi\n\n"
    << "Atoms # sphere\n\n";
  for (size_t i = 0; i < n; ++i) {
    const int s = bed.species[i];
    if (s != sim::kLight && s != sim::kHeavy) throw std::invalid_argument("data_text: bad species " + std::to_string(s));
    const sim::SpeciesConfig& sc = species_config(c, s);
    const double diameter = bed.radius.empty() ? sc.diameter : 2.0 * bed.radius[i];
    d << i + 1 << " " << s + 1 << " " << number(diameter) << " " << number(sc.density) << " "
      << number(bed.x[i].x()) << " " << number(bed.x[i].y()) << " " << number(bed.x[i].z()) << "\n";
  }
  d << "\nVelocities\n\n";
  for (size_t i = 0; i < n; ++i)
    d << i + 1 << " " << number(bed.v[i].x()) << " " << number(bed.v[i].y()) << " " << number(bed.v[i].z() + v_drum)
      << " " << number(bed.w[i].x()) << " " << number(bed.w[i].y()) << " " << number(bed.w[i].z()) << "\n";
  return d.str();
}

std::string drum_ini_text(const sim::SimConfig& c, double t0) {
  const double phase = std::fmod(c.omega() * t0, 2.0 * kPi);
  std::ostringstream d;
  d << "# The drum of the LAMMPS dump (io/drum_description.h keys): `drumseg classify --drum drum.ini`.\n";
  if (t0 != 0.0)
    d << "# The deck continues drumseg's state at t0 = " << number(t0) << " s: its drum is displaced by\n"
      << "# z_vib(t0 + t) - z_vib(t0), i.e. phase0 = 2 pi f t0 and a centre lowered by z_vib(t0).\n";
  d << "[drum]\n"
    << "centre = 0," << number(c.drum_thickness / 2.0) << "," << number(c.drum_radius - c.amplitude() * std::sin(phase))
    << "\n"
    << "radius = " << number(c.drum_radius) << "\n"
    << "thickness = " << number(c.drum_thickness) << "\n"
    << "axis = y\n"
    << "frame = lab\n"
    << "frequency = " << number(c.frequency) << "\n"
    << "gamma = " << number(c.gamma) << "\n"
    << "g = " << number(c.g) << "\n"
    << "phase0 = " << number(phase) << "\n"
    << "grain_diameter = " << number(std::min(c.light.diameter, c.heavy.diameter)) << "\n";
  return d.str();
}

std::string readme_text(const sim::SimConfig& c, const DeckOptions& o, const std::string& dir) {
  const sim::SimConfig paper;
  const bool paper_drum = o.start_time == 0.0 && c.drum_radius == paper.drum_radius && c.drum_thickness == paper.drum_thickness &&
                          c.frequency == paper.frequency && c.gamma == paper.gamma && c.g == paper.g;
  std::ostringstream d;
  d << "drumseg case '" << c.name << "' as a LAMMPS deck (written by `drumseg export lammps`)\n\n"
    << "  drum.in          the input deck: contact constants (with the reasoning), drum region wall,\n"
    << "                   vibration, gravity, nve/sphere, thermo, dump, run\n"
    << "  " << o.data_file << "        "
    << (o.start_time == 0.0 ? std::string("the poured and settled bed") : "the bed of drumseg's state at t0 = " + number(o.start_time) + " s")
    << " (" << c.light.count << " light, type 1; " << c.heavy.count << " heavy, type 2)\n"
    << "  drum.ini         the drum for drumseg classify/analyze (--drum)\n"
    << "  case.ini         the drumseg config this was exported from\n\n"
    << "Run (LAMMPS 29 Sep 2021, Debian package lammps), in this directory:\n\n"
    << "  cd " << dir << "\n"
    << "  lmp -in drum.in\n"
    << "  mpirun -np N lmp -in drum.in        (as root: mpirun --allow-run-as-root -np N ...)\n\n"
    << "It runs " << number(o.duration) << " s of vibration and writes " << o.dump_file << " (lab frame, every "
    << number(o.dump_interval) << " s) and log.lammps.\n"
    << "A shorter run: lmp -in drum.in -var nsteps 500\n\n"
    << "Then classify the pattern:\n\n"
    << "  drumseg classify " << dir << "/" << o.dump_file << " --dt " << number(c.dt) << " --drum " << dir
    << "/drum.ini --heavy-types 2\n"
    << "  drumseg analyze  " << dir << "/" << o.dump_file << " --dt " << number(c.dt) << " --drum " << dir
    << "/drum.ini --heavy-types 2 --out ANALYSIS_DIR\n\n"
    << "(--dt: the dump's time is TIMESTEP x dt; --heavy-types 2: type 2 = heavy.)\n"
    << "The dump is in the lab frame with the drum at rest at z in [0, 2R], y in [0, Tc], phase 0 at t = 0:\n"
    << (paper_drum ? "for this (the paper's) drum these are classify's defaults, so --drum is optional.\n"
                   : "this drum (or its phase at the deck's start) differs from classify's defaults, so pass --drum drum.ini.\n");
  return d.str();
}

}  // namespace drumseg::app
