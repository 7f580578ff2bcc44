// Tests of `drumseg export lammps` (sim/lammps_contact.h, app/lammps_export.h
// and the command):
// the tsuji inversion (alpha(e_in) = sqrt(5)|beta(e)|, 0.86212 for e = 0.9);
// the deck's constants for a known config (k_t, x_gamma_t, E_wall, the
// region line) against the values worked out in bench/peers/lammps; the data
// file of a bed; one-line errors and no overwriting without --force; and, when
// `lmp` is installed, an end-to-end run of an exported small case (no lost
// atoms, `drumseg classify` reads its dump) plus head-on collisions with the
// exported coefficients that give e = 0.9, and an exported run (separate
// plates, limit_damping) whose mass centres follow drumseg's over 0.5 s.
// Without lmp (Debian package lammps, scripts/install-deps.sh) those skip.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/drum_description.h"
#include "app/lammps_export.h"
#include "sim/lammps_contact.h"
#include "cli_runner.h"
#include "sim/checkpoint.h"
#include "sim/initial_fill.h"
#include "sim/simulation.h"
#include "sim/trajectory_reader.h"

namespace drumseg {
namespace {

using sim::LammpsConstants;
using testing::Result;
using testing::TempDir;
using testing::run_drumseg;
using testing::slurp;
namespace fs = std::filesystem;

double beta_of(double e) {
  const double l = std::log(e);
  return l / std::sqrt(l * l + std::numbers::pi * std::numbers::pi);
}

// The tokens of the first line of `text` that starts with `prefix`.
std::vector<std::string> line_tokens(const std::string& text, const std::string& prefix) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(prefix, 0) != 0) continue;
    std::istringstream words(line);
    std::vector<std::string> out;
    for (std::string w; words >> w;) out.push_back(w);
    return out;
  }
  return {};
}

std::string first_line_with(const std::string& text, const std::string& prefix) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(prefix, 0) == 0) return line;
  return "";
}

// The number after `word` in a token list (the first occurrence).
double after(const std::vector<std::string>& t, const std::string& word, int offset = 1) {
  for (size_t i = 0; i + offset < t.size(); ++i)
    if (t[i] == word) return std::stod(t[i + offset]);
  ADD_FAILURE() << "no '" << word << "' in the line";
  return NAN;
}

// ---- (1) tsuji inversion -------------------------------------------------

TEST(ExportTsuji, PointNineGivesTheCorrectedInput) {
  EXPECT_NEAR(sim::tsuji_input_for_restitution(0.9), 0.86212, 1e-4);
  EXPECT_NEAR(sim::tsuji_target_alpha(0.9), 0.074950, 1e-6);  // bench/peers/README.md
  EXPECT_NEAR(sim::tsuji_alpha(0.9), 0.0529, 1e-4) << "passing e itself damps too little";
}

TEST(ExportTsuji, InputGivesSqrt5BetaForAnyRestitution) {
  for (double e : {1e-3, 0.05, 0.1, 0.2, 0.3, 0.5, 0.7, 0.8, 0.9, 0.95, 0.99, 0.9999, 1.0}) {
    const double e_in = sim::tsuji_input_for_restitution(e);
    EXPECT_NEAR(sim::tsuji_alpha(e_in), std::sqrt(5.0) * std::abs(beta_of(e)), 1e-10) << "e = " << e;
  }
  // Outside [0, 1] where the polynomial cannot reach the target on it.
  EXPECT_LT(sim::tsuji_input_for_restitution(0.05), 0.0);
  EXPECT_GT(sim::tsuji_input_for_restitution(1.0), 1.0);
}

TEST(ExportTsuji, RejectsRestitutionOutsideZeroOne) {
  EXPECT_THROW(sim::tsuji_input_for_restitution(0.0), std::invalid_argument);
  EXPECT_THROW(sim::tsuji_input_for_restitution(1.2), std::invalid_argument);
  EXPECT_THROW(sim::tsuji_input_for_restitution(NAN), std::invalid_argument);
}

// ---- (2) deck constants and data file -------------------------------------

// The drum-2400 materials of bench/peers: E = 1e7, nu = 0.3 everywhere.
sim::SimConfig peers_config(sim::TangentialStiffness t) {
  sim::SimConfig c;
  c.light.material = c.heavy.material = c.wall = {1e7, 0.3};
  c.tangential = t;
  return c;
}

TEST(ExportDeck, MindlinConstantsMatchThePeerDecks) {
  const sim::SimConfig c = peers_config(sim::TangentialStiffness::mindlin);
  const LammpsConstants k = sim::lammps_constants(c);
  const std::string deck = app::deck_text(c, k, {});
  for (const char* pair : {"pair_coeff      1 1 ", "pair_coeff      1 2 ", "pair_coeff      2 2 "}) {
    const auto t = line_tokens(deck, pair);
    ASSERT_FALSE(t.empty()) << pair;
    EXPECT_DOUBLE_EQ(after(t, "hertz/material"), 1e7);
    EXPECT_NEAR(after(t, "hertz/material", 2), 0.86212, 1e-5);
    EXPECT_DOUBLE_EQ(after(t, "hertz/material", 3), 0.3);
    EXPECT_NEAR(after(t, "mindlin"), 9.049774e6, 1.0);  // 8 G*, G* = E/(4(1+nu)(2-nu))
    EXPECT_NEAR(after(t, "mindlin", 2), 0.907485, 1e-6);  // sqrt(2(1-nu)/(2-nu))
    EXPECT_DOUBLE_EQ(after(t, "mindlin", 3), 0.28);
  }
  for (const char* fix : {"fix             wall_light light wall/gran/region granular",
                          "fix             wall_heavy heavy wall/gran/region granular"}) {
    const auto t = line_tokens(deck, fix);
    ASSERT_FALSE(t.empty()) << fix;
    EXPECT_NEAR(after(t, "hertz/material"), 1e7 / 1.3, 1e-3);  // E_wall = E/(1 + nu)
    EXPECT_NEAR(after(t, "hertz/material", 2), 0.86212, 1e-5);
    EXPECT_NEAR(after(t, "mindlin"), 9.049774e6, 1.0);
    EXPECT_NEAR(after(t, "mindlin", 2), 0.907485, 1e-6);
    EXPECT_EQ(t.back(), "drum");
  }
  EXPECT_EQ(first_line_with(deck, "region          drum"),
            "region          drum cylinder y 0 ${R} ${R} 0 ${Tc} side in move NULL NULL v_zvib units box");
  EXPECT_DOUBLE_EQ(after(line_tokens(deck, "variable        R "), "equal"), 0.05);
  EXPECT_DOUBLE_EQ(after(line_tokens(deck, "variable        Tc "), "equal"), 0.02);
  EXPECT_NEAR(after(line_tokens(deck, "variable        A "), "equal"), 1.48942e-3, 1e-8);
  EXPECT_DOUBLE_EQ(after(line_tokens(deck, "variable        f "), "equal"), 20.0);
  EXPECT_DOUBLE_EQ(after(line_tokens(deck, "variable        dt "), "equal"), 1e-5);
  EXPECT_NE(deck.find("variable        zvib equal v_A*sin(2*PI*v_f*step*dt)"), std::string::npos);
  EXPECT_NE(deck.find("fix             integ all nve/sphere"), std::string::npos);
  EXPECT_NE(deck.find("fix             grav all gravity ${g} vector 0 0 -1"), std::string::npos);
  EXPECT_NE(deck.find("dump            traj all custom ${dumpevery} dump.lammpstrj id type x y z vx vy vz radius mass"),
            std::string::npos);
  EXPECT_NE(deck.find("dump_modify     traj sort id"), std::string::npos);
  EXPECT_DOUBLE_EQ(after(line_tokens(deck, "variable        nsteps "), "index"), 200000);  // 2 s
  EXPECT_DOUBLE_EQ(after(line_tokens(deck, "variable        dumpevery "), "index"), 1000);  // 0.01 s
  // exactly one run, after the wall fixes (the tsuji re-conversion bug)
  EXPECT_EQ(deck.find("\nrun "), deck.rfind("\nrun "));
  EXPECT_LT(deck.find("wall_heavy heavy"), deck.find("\nrun "));
}

TEST(ExportDeck, PaperTangentialAndMixedMaterials) {
  sim::SimConfig c;  // defaults: light nu 0.22, heavy and wall nu 0.30
  c.tangential = sim::TangentialStiffness::paper;  // S_t = 8 E* a
  c.wall_friction = 0.1;
  const LammpsConstants k = sim::lammps_constants(c);
  const double es_ll = 1e7 / (2 * (1 - 0.22 * 0.22));
  const double es_lh = 1.0 / ((1 - 0.22 * 0.22) / 1e7 + (1 - 0.3 * 0.3) / 1e7);
  EXPECT_NEAR(k.pair[0].e_star, es_ll, 1e-6);
  EXPECT_NEAR(k.pair[1].e_star, es_lh, 1e-6);
  // What LAMMPS makes of the inputs, E/(2(1 - nu^2)) for pairs, E/(2(1 - nu)) for walls, is E*.
  for (const auto& p : k.pair) {
    EXPECT_NEAR(p.youngs / (2 * (1 - p.poisson * p.poisson)), p.e_star, 1e-6 * p.e_star);
    EXPECT_NEAR(p.kt, 8 * p.e_star, 1e-6 * p.kt);
    EXPECT_DOUBLE_EQ(p.x_gamma_t, 2.0);
    EXPECT_DOUBLE_EQ(p.mu, 0.28);
  }
  EXPECT_NEAR(k.wall[0].e_star, es_lh, 1e-6);  // glass onto a steel-like wall
  for (const auto& w : k.wall) {
    EXPECT_NEAR(w.youngs / (2 * (1 - w.poisson)), w.e_star, 1e-6 * w.e_star);
    EXPECT_DOUBLE_EQ(w.x_gamma_t, 2.0);
    EXPECT_DOUBLE_EQ(w.mu, 0.1);
  }
  EXPECT_NEAR(k.wall[1].youngs, 1e7 / 1.3, 1e-3);
  const std::string deck = app::deck_text(c, k, {0.5, 0.02});
  const auto t = line_tokens(deck, "pair_coeff      1 1 ");
  EXPECT_DOUBLE_EQ(after(t, "hertz/material"), 1e7);
  EXPECT_DOUBLE_EQ(after(t, "hertz/material", 3), 0.22);
  EXPECT_NEAR(after(t, "mindlin"), 8 * es_ll, 1e-3);
  EXPECT_DOUBLE_EQ(after(line_tokens(deck, "variable        nsteps "), "index"), 50000);
  EXPECT_DOUBLE_EQ(after(line_tokens(deck, "variable        dumpevery "), "index"), 2000);
  EXPECT_NE(deck.find("contact.tangential = paper"), std::string::npos);
}

// What the deck cannot carry is refused, naming the key, not dropped.
TEST(ExportDeck, RefusesRollingFrictionAndRestitutionsOfTheirOwn) {
  sim::SimConfig c;
  c.rolling_friction = 0.01;
  EXPECT_THROW(
      try { sim::lammps_constants(c); } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("contact.rolling_friction = 0.01"), std::string::npos) << e.what();
        throw;
      },
      std::invalid_argument);
  c.rolling_friction = 0.0;
  c.plate_restitution = 0.5;
  EXPECT_THROW(sim::lammps_constants(c), std::invalid_argument);
  c.plate_restitution = c.restitution;  // the same value is what the deck uses
  EXPECT_NO_THROW(sim::lammps_constants(c));
}

TEST(ExportDeck, PlatesOfTheirOwnAndLimitDamping) {
  sim::SimConfig c = peers_config(sim::TangentialStiffness::paper);
  const std::string plain = app::deck_text(c, sim::lammps_constants(c), {});
  EXPECT_EQ(plain.find("limit_damping\n"), std::string::npos) << "off by default";
  EXPECT_EQ(plain.find("region          rim"), std::string::npos) << "one closed region when the plates are the rim's";
  c.plate = {2e7, 0.4};
  c.plate_friction = 0.1;
  c.limit_damping = 1;
  const LammpsConstants k = sim::lammps_constants(c);
  EXPECT_TRUE(k.separate_plates);
  EXPECT_TRUE(k.limit_damping);
  const std::string deck = app::deck_text(c, k, {});
  EXPECT_EQ(first_line_with(deck, "region          rim"),
            "region          rim cylinder y 0 ${R} ${R} 0 ${Tc} side in open 1 open 2 move NULL NULL v_zvib units box");
  EXPECT_EQ(first_line_with(deck, "region          front"),
            "region          front plane 0 0 0 0 1 0 side in move NULL NULL v_zvib units box");
  EXPECT_EQ(first_line_with(deck, "region          back"),
            "region          back plane 0 ${Tc} 0 0 -1 0 side in move NULL NULL v_zvib units box");
  for (const char* pair : {"pair_coeff      1 1 ", "pair_coeff      1 2 ", "pair_coeff      2 2 "})
    EXPECT_EQ(line_tokens(deck, pair).back(), "limit_damping") << pair;
  // Rim: E = 2(1 - nu) E*(grain, rim), mu 0.28; plates: E*(grain, plate), mu 0.1.
  const double es_rim = 1.0 / (2 * (1 - 0.09) / 1e7);
  const double es_plate = 1.0 / ((1 - 0.09) / 1e7 + (1 - 0.16) / 2e7);
  for (const char* g : {"light", "heavy"}) {
    const auto rim = line_tokens(deck, std::string("fix             wall_") + g + " ");
    ASSERT_FALSE(rim.empty()) << g;
    EXPECT_EQ(rim.back(), "rim");
    EXPECT_NEAR(after(rim, "hertz/material"), 2 * (1 - 0.3) * es_rim, 1e-3);
    EXPECT_DOUBLE_EQ(after(rim, "mindlin", 3), 0.28);
    EXPECT_EQ(rim[rim.size() - 3], "limit_damping");
    for (const char* plate : {"front", "back"}) {
      const auto t = line_tokens(deck, std::string("fix             ") + plate + "_" + g + " ");
      ASSERT_FALSE(t.empty()) << plate << " " << g;
      EXPECT_EQ(t.back(), plate);
      const double nu = 0.5 * (0.3 + 0.4);
      EXPECT_NEAR(after(t, "hertz/material"), 2 * (1 - nu) * es_plate, 1e-3);
      EXPECT_DOUBLE_EQ(after(t, "hertz/material", 3), nu);
      EXPECT_DOUBLE_EQ(after(t, "mindlin", 3), 0.1);
      EXPECT_EQ(t[t.size() - 3], "limit_damping");
      EXPECT_LT(deck.find(std::string("fix             ") + plate), deck.find("\nrun "));
    }
  }
  // A plate friction of its own alone is enough to separate the plates.
  sim::SimConfig f = peers_config(sim::TangentialStiffness::paper);
  f.plate_friction = 0.1;
  EXPECT_TRUE(sim::lammps_constants(f).separate_plates);
  f.plate_friction = 0.28;
  EXPECT_FALSE(sim::lammps_constants(f).separate_plates) << "equal to the rim's";
}

TEST(ExportDeck, RejectsBadTimesAndConfigs) {
  const sim::SimConfig c;
  const LammpsConstants k = sim::lammps_constants(c);
  EXPECT_THROW(app::deck_text(c, k, {0.0, 0.01}), std::invalid_argument);
  EXPECT_THROW(app::deck_text(c, k, {1.0, -0.01}), std::invalid_argument);
  EXPECT_THROW(app::deck_text(c, k, {0.01, 0.1}), std::invalid_argument);
  sim::SimConfig bad;
  bad.restitution = 1.5;
  EXPECT_THROW(sim::lammps_constants(bad), std::invalid_argument);
}

// Parsed Atoms section of a data file: id -> {type, diameter, density, x, y, z}.
struct DataAtom {
  int type;
  double diameter, density, x, y, z, vz;
};
std::map<long, DataAtom> parse_data(const std::string& text, long* declared) {
  std::istringstream in(text);
  std::string line;
  std::map<long, DataAtom> atoms;
  enum { header, atoms_sec, velocities } where = header;
  *declared = -1;
  while (std::getline(in, line)) {
    if (line.rfind("Atoms", 0) == 0) { where = atoms_sec; continue; }
    if (line.rfind("Velocities", 0) == 0) { where = velocities; continue; }
    std::istringstream w(line);
    if (where == header) {
      long n;
      std::string word;
      if (w >> n >> word && word == "atoms") *declared = n;
      continue;
    }
    long id;
    if (!(w >> id)) continue;
    if (where == atoms_sec) {
      DataAtom a{};
      w >> a.type >> a.diameter >> a.density >> a.x >> a.y >> a.z;
      atoms[id] = a;
    } else {
      double vx, vy;
      w >> vx >> vy >> atoms[id].vz;
    }
  }
  return atoms;
}

TEST(ExportData, AtomsVelocitiesAndBox) {
  sim::SimConfig c;
  c.heavy.diameter = 0.005;
  app::Bed bed;
  bed.species = {sim::kLight, sim::kHeavy, sim::kLight};
  bed.x = {{0, 0.01, 0.002}, {0.01, 0.01, 0.003}, {-0.02, 0.005, 0.01}};
  bed.v = {{0, 0, 0}, {0, 0, 0.001}, {0, 0, 0}};
  bed.w = {{0, 0, 0}, {0, 1, 0}, {0, 0, 0}};
  const std::string text = app::data_text(c, bed);
  long declared = 0;
  const auto atoms = parse_data(text, &declared);
  EXPECT_EQ(declared, 3);
  ASSERT_EQ(atoms.size(), 3u);
  EXPECT_EQ(atoms.at(1).type, 1);
  EXPECT_EQ(atoms.at(2).type, 2);
  EXPECT_DOUBLE_EQ(atoms.at(2).diameter, 0.005);
  EXPECT_DOUBLE_EQ(atoms.at(2).density, 7900.0);
  EXPECT_DOUBLE_EQ(atoms.at(3).density, 2500.0);
  EXPECT_DOUBLE_EQ(atoms.at(3).x, -0.02);
  const double v_drum = c.amplitude() * c.omega();  // lab = drum frame + z_vib'(0)
  EXPECT_NEAR(atoms.at(1).vz, v_drum, 1e-15);
  EXPECT_NEAR(atoms.at(2).vz, 0.001 + v_drum, 1e-15);
  EXPECT_NE(text.find("2 atom types"), std::string::npos);
  EXPECT_NE(text.find("Atoms # sphere"), std::string::npos);
  const double pad = 0.005 * (1 + c.heavy.diameter_spread), a = c.amplitude();  // the drum, +-A in z, the largest diameter around
  EXPECT_NE(text.find(app::number(-0.05 - pad) + " " + app::number(0.05 + pad) + " xlo xhi"), std::string::npos);
  EXPECT_NE(text.find(app::number(-a - pad) + " " + app::number(0.1 + a + pad) + " zlo zhi"), std::string::npos);
  bed.w.pop_back();
  EXPECT_THROW(app::data_text(c, bed), std::invalid_argument);
}

// A state at drumseg's time t0 = 0.3125 s (phase pi/2 at 20 Hz: z_vib(t0) = A,
// z_vib'(t0) = 0), continued in a deck whose drum moves by z_vib(t0 + t) - z_vib(t0).
constexpr double kStateTime = 0.3125;

TEST(ExportData, StateBedAddsTheDrumVelocityAtItsPhase) {
  sim::SimConfig c;
  app::Bed bed;
  bed.species = {sim::kLight};
  bed.x = {{0, 0.01, 0.002}};
  bed.v = {{0, 0, 0.001}};
  bed.w = {{0, 0, 0}};
  bed.time = 1.0 / 120.0;  // a sixth of a period: z_vib'(t0) = A omega cos(pi/3) = A omega / 2
  long declared = 0;
  const auto atoms = parse_data(app::data_text(c, bed), &declared);
  EXPECT_NEAR(atoms.at(1).vz, 0.001 + 0.5 * c.amplitude() * c.omega(), 1e-12);
  EXPECT_DOUBLE_EQ(atoms.at(1).z, 0.002) << "positions stay in the drum frame";
}

// A grain at rest in the drum frame, written by the continued deck's lab
// frame at deck time t, is brought back to its drum-frame height by the
// drum.ini the export writes (whatever the phase of the state).
TEST(ExportDeck, ContinuedDeckAndDrumIniAgreeOnTheDrumFrame) {
  sim::SimConfig c;
  const double a = c.amplitude(), w = c.omega();
  for (double t0 : {kStateTime, 1.0 / 120.0, 130.0}) {
    TempDir dir;
    std::ofstream(dir / "drum.ini") << app::drum_ini_text(c, t0);
    const io::DrumDescription d = io::read_drum_file((dir / "drum.ini").string());
    const double z_drum = 0.012;
    for (double t : {0.0, 0.0137, 0.25}) {
      const double z_lab = z_drum + a * (std::sin(w * (t + t0)) - std::sin(w * t0));  // the deck's zvib
      EXPECT_NEAR(z_lab - (d.centre_z - d.radius) - d.drum_position(t), z_drum, 1e-12) << "t0 = " << t0 << ", t = " << t;
      EXPECT_NEAR(d.drum_velocity(t), a * w * std::cos(w * (t + t0)), 1e-9) << "t0 = " << t0 << ", t = " << t;
    }
  }
  app::DeckOptions o;
  o.start_time = kStateTime;
  const std::string deck = app::deck_text(c, sim::lammps_constants(c), o);
  EXPECT_NE(deck.find("variable        t0 equal 0.3125"), std::string::npos);
  EXPECT_NE(deck.find("zvib equal v_A*(sin(2*PI*v_f*(step*dt+v_t0))-sin(2*PI*v_f*v_t0))"), std::string::npos);
  EXPECT_NE(app::drum_ini_text(c).find("phase0 = 0\n"), std::string::npos) << "a poured bed starts at phase 0";
  EXPECT_NE(app::deck_text(c, sim::lammps_constants(c), {}).find("zvib equal v_A*sin(2*PI*v_f*step*dt)"),
            std::string::npos);
}

// ---- the command ------------------------------------------------------------

bool has_lmp() { return std::system("command -v lmp >/dev/null 2>&1") == 0; }

int count_lines(const std::string& s) {
  int n = 0;
  for (char ch : s) n += ch == '\n';
  return n;
}

TEST(ExportCli, BadInputIsOneLineAndExitTwo) {
  TempDir dir;
  const std::string out = (dir / "deck").string();
  for (const std::string& args : std::vector<std::string>{"export lammps --quiet --out " + out + " --contact.restitution 1.5",
                                 "export lammps --quiet --out " + out + " --dump-interval -1",
                                 "export lammps --quiet --out " + out + " --duration 0",
                                 "export lammps --quiet --out " + out + " --run.dt 1e-3",
                                 "export lammps --quiet --out " + out + " --bogus 1",
                                 "export lammps --quiet",
                                 "export fluent --out " + out,
                                 "export"}) {
    const Result r = run_drumseg(dir, args);
    EXPECT_EQ(r.code, 2) << args << ": " << r.err;
    EXPECT_EQ(count_lines(r.err), 1) << args << ": " << r.err;
    EXPECT_NE(r.err.find("error"), std::string::npos) << r.err;
  }
  EXPECT_NE(run_drumseg(dir, "export lammps --out " + out + " --contact.restitution 1.5").err.find("contact.restitution"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "deck"));
  const Result help = run_drumseg(dir, "export lammps --help");
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.out.find("--dump-interval"), std::string::npos);
  EXPECT_NE(help.out.find("light.count"), std::string::npos);
}

TEST(ExportCli, NeverOverwritesWithoutForce) {
  TempDir dir;
  fs::create_directories(dir / "deck");
  std::ofstream(dir / "deck" / "drum.in") << "precious";
  const Result r = run_drumseg(dir, "export lammps --quiet --light.count 5 --heavy.count 5 --out " +
                                        (dir / "deck").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--force"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(dir / "deck" / "drum.in"), "precious");
  EXPECT_FALSE(fs::exists(dir / "deck" / "drum.data"));
}

// Runs lmp in `dir` on `deck_file`; returns the exit code, stdout in `out`.
int run_lmp(const fs::path& dir, const std::string& deck_file, std::string& out) {
  const std::string cmd = "cd '" + dir.string() + "' && lmp -in '" + deck_file + "' -log none > lmp.out 2>&1";
  const int status = std::system(cmd.c_str());
  out = slurp(dir / "lmp.out");
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// A head-on collision at 0.5 m/s with the exported coefficients; returns e.
// `coeff` is the part after "hertz/material"; wall: one grain onto a plane
// through the fix wall/gran/region arguments.
double lammps_restitution(const fs::path& dir, const std::string& coeff, double density, bool wall) {
  std::ostringstream d;
  d << "units si\natom_style sphere\natom_modify map array\nboundary f f f\ncomm_modify vel yes\n"
    << "region box block -0.02 0.02 -0.02 0.02 -0.02 0.02 units box\ncreate_box 1 box\n";
  if (wall)
    d << "create_atoms 1 single 0 0 0.0022025 units box\n";
  else
    d << "create_atoms 1 single -0.00210125 0 0 units box\ncreate_atoms 1 single 0.00210125 0 0 units box\n";
  d << "set type 1 diameter 0.004\nset type 1 density " << density << "\n";
  if (wall)
    d << "set atom 1 vz -0.5\n";
  else
    d << "set atom 1 vx 0.25\nset atom 2 vx -0.25\n";
  d << "pair_style granular\n";
  if (wall)
    d << "pair_coeff * * hertz/material 1e7 0.5 0.3 tangential linear_nohistory 0 0\n"
      << "region plate plane 0 0 0 0 0 1 units box\n"
      << "fix plate all wall/gran/region granular hertz/material " << coeff << " region plate\n";
  else
    d << "pair_coeff * * hertz/material " << coeff << "\n";
  d << "neighbor 0.001 bin\nneigh_modify delay 0 every 1 check yes\nfix integ all nve/sphere\ntimestep 1e-5\n"
    << "thermo 1000\nrun 300\n";
  if (wall)
    d << "print \"VOUT $(vz[1]:%.10g)\"\n";
  else
    d << "print \"VOUT $((vx[2]-vx[1]):%.10g)\"\n";
  std::ofstream(dir / "collision.in") << d.str();
  std::string out;
  EXPECT_EQ(run_lmp(dir, "collision.in", out), 0) << out;
  const auto pos = out.find("\nVOUT ");
  if (pos == std::string::npos) {
    ADD_FAILURE() << out;
    return NAN;
  }
  return std::stod(out.substr(pos + 6)) / 0.5;
}

// The coefficients after "hertz/material" (up to "region" for a wall fix).
std::string coefficients_of(const std::string& line) {
  auto b = line.find("hertz/material ");
  auto e = line.find(" region ");
  return line.substr(b + 15, e == std::string::npos ? std::string::npos : e - b - 15);
}

TEST(ExportLammps, SmallCaseRunsAndClassifies) {
  TempDir dir;
  const fs::path deck = dir / "deck";
  // dt = 1e-5 s: frames every 500 steps, the dump's timestep numbers below.
  const Result r = run_drumseg(dir, "export lammps --quiet --light.count 100 --heavy.count 100 --duration 0.05 "
                                    "--dump-interval 0.005 --run.settle_max_time 0.5 --run.dt 1e-5 --threads 1 --out " +
                                        deck.string());
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"drum.in", "drum.data", "drum.ini", "case.ini", "README.txt"})
    EXPECT_TRUE(fs::exists(deck / f)) << f;

  // The data file: 200 grains of the right types, sizes and densities, inside the drum.
  const sim::SimConfig defaults;  // what the export used
  std::set<double> diameters;
  long declared = 0;
  const auto atoms = parse_data(slurp(deck / "drum.data"), &declared);
  EXPECT_EQ(declared, 200);
  ASSERT_EQ(atoms.size(), 200u);
  int light = 0, heavy = 0;
  for (const auto& [id, a] : atoms) {
    (a.type == 1 ? light : heavy) += 1;
    EXPECT_TRUE(a.type == 1 || a.type == 2);
    EXPECT_GE(a.diameter, 0.004 * (1 - defaults.light.diameter_spread)) << "each grain's own diameter";
    EXPECT_LE(a.diameter, 0.004 * (1 + defaults.light.diameter_spread));
    diameters.insert(a.diameter);
    EXPECT_DOUBLE_EQ(a.density, a.type == 1 ? 2500.0 : 7900.0);
    const double r_grain = a.diameter / 2, tol = 1e-4;  // settled grains press into the wall by < 0.1 mm
    EXPECT_LE(std::hypot(a.x, a.z - 0.05) + r_grain, 0.05 + tol) << "grain " << id;
    EXPECT_GE(a.y - r_grain, -tol) << "grain " << id;
    EXPECT_LE(a.y + r_grain, 0.02 + tol) << "grain " << id;
  }
  EXPECT_GT(diameters.size(), 150u) << "a polydisperse bed";
  EXPECT_EQ(light, 100);
  EXPECT_EQ(heavy, 100);
  const std::string readme = slurp(deck / "README.txt");
  EXPECT_NE(readme.find("lmp -in drum.in"), std::string::npos);
  EXPECT_NE(readme.find("mpirun -np N lmp -in drum.in"), std::string::npos);
  EXPECT_NE(readme.find("drumseg classify " + deck.string() + "/dump.lammpstrj"), std::string::npos);
  // --force overwrites; without it the export is refused
  EXPECT_EQ(run_drumseg(dir, "export lammps --quiet --light.count 10 --heavy.count 10 --out " + deck.string()).code, 2);

  if (!has_lmp()) GTEST_SKIP() << "lmp not installed: skipped";
  std::string out;
  ASSERT_EQ(run_lmp(deck, "drum.in", out), 0) << out.substr(out.size() > 3000 ? out.size() - 3000 : 0);
  EXPECT_NE(out.find("Loop time of"), std::string::npos);
  EXPECT_NE(out.find("for 5000 steps with 200 atoms"), std::string::npos) << "atoms lost";
  const std::string dump = slurp(deck / "dump.lammpstrj");
  const auto last = dump.rfind("ITEM: NUMBER OF ATOMS\n");
  ASSERT_NE(last, std::string::npos);
  EXPECT_EQ(std::stol(dump.substr(last + 22)), 200);
  EXPECT_NE(dump.find("ITEM: TIMESTEP\n5000\n"), std::string::npos) << "last frame at t = 0.05 s";

  const Result c = run_drumseg(dir, "classify --json " + (deck / "dump.lammpstrj").string() + " --dt 1e-5 --drum " +
                                        (deck / "drum.ini").string() + " --heavy-types 2");
  ASSERT_EQ(c.code, 0) << c.err << c.out;
  const auto j = nlohmann::json::parse(c.out);
  ASSERT_TRUE(j.is_array());
  ASSERT_EQ(j.size(), 1u);
  const std::set<std::string> labels{"bne", "rbne", "ccw-two-eye", "dumpling", "cw-two-eye", "mixed"};
  EXPECT_TRUE(labels.count(j[0]["pattern"].get<std::string>())) << j[0]["pattern"];

  // Head-on collisions with the deck's own coefficients give e = 0.9.
  const std::string text = slurp(deck / "drum.in");
  const double e_ll = lammps_restitution(dir.path(), coefficients_of(first_line_with(text, "pair_coeff      1 1 ")),
                                         2500.0, false);
  const double e_hh = lammps_restitution(dir.path(), coefficients_of(first_line_with(text, "pair_coeff      2 2 ")),
                                         7900.0, false);
  const double e_lw = lammps_restitution(
      dir.path(), coefficients_of(first_line_with(text, "fix             wall_light")), 2500.0, true);
  EXPECT_NEAR(e_ll, 0.9, 0.005);
  EXPECT_NEAR(e_hh, 0.9, 0.005);
  EXPECT_NEAR(e_lw, 0.9, 0.005);

  const Result forced = run_drumseg(
      dir, "export lammps --quiet --light.count 10 --heavy.count 10 --force --out " + deck.string());
  ASSERT_EQ(forced.code, 0) << forced.err;
  EXPECT_EQ(parse_data(slurp(deck / "drum.data"), &declared).size(), 20u);
}

// The thermo rows of an exported deck's run: time and the drum-frame mass
// centres of the light and heavy grains (columns step time atoms c_ket c_ker
// v_zvib v_zl v_zh).
struct MassCentres {
  std::vector<double> t, light, heavy;
};
MassCentres thermo_mass_centres(const std::string& log) {
  MassCentres m;
  std::istringstream in(log);
  std::string line;
  bool rows = false;
  while (std::getline(in, line)) {
    std::istringstream head(line);
    std::string words, word;
    while (head >> word) words += word + " ";
    if (words == "Step Time Atoms c_ket c_ker v_zvib v_zl v_zh ") {
      rows = true;
      continue;
    }
    if (line.rfind("Loop time", 0) == 0) rows = false;
    if (!rows) continue;
    std::istringstream w(line);
    double step, t, atoms, ket, ker, zvib, zl, zh;
    if (w >> step >> t >> atoms >> ket >> ker >> zvib >> zl >> zh) {
      m.t.push_back(t);
      m.light.push_back(zl);
      m.heavy.push_back(zh);
    }
  }
  return m;
}

double mean_of(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? NAN : s / v.size();
}

// The exported run against drumseg's own: the same bed (drumseg's pour,
// byte for byte in drum.data), 0.5 s (10 periods) of vibration in both codes
// with plates of their own friction and limit_damping on (the deck's separate
// plate regions and limit_damping keyword). The drum-frame mass centres of
// both species, every 0.01 s, agree within 1 mm (a quarter diameter) and
// their means over the 0.5 s within 0.3 mm. Measured here: worst 0.72 mm
// (light) and 0.45 mm (heavy), means -0.16 and +0.08 mm; a deck without the
// vibration differs from the right one by 3.2 / 7.0 mm (means 1.4 / 2.7 mm),
// one with plate friction 0.6 instead of 0.1 by 0.6 / 1.0 mm (means 0.17 /
// 0.23 mm): the test catches a wrong drive or geometry, not a friction
// coefficient. What differs between the codes: LAMMPS starts with zero
// tangential springs and uses R* = 2Rr/(2R - r) on the cylinder, and the
// grains' trajectories part chaotically within a few periods.
TEST(ExportLammps, ExportedRunFollowsDrumsegsMassCentres) {
  if (!has_lmp()) GTEST_SKIP() << "lmp (Debian package lammps) not installed: skipped";
  TempDir dir;
  const fs::path deck = dir / "deck";
  // The lattice fill: the two codes' trajectories part as a chaotic system's
  // do, and a poured bed, looser and rearranging under the first shakes,
  // parts faster (same contact model and spread: light worst 1.19 mm, mean
  // 0.38 mm poured; 0.48 and 0.09 mm on the lattice). The bounds below are
  // for agreement, not chaos, so the test takes the calmer bed.
  const std::string keys = "--light.count 100 --heavy.count 100 --run.settle_max_time 0.5 "
                           "--contact.limit_damping 1 --contact.plate_friction 0.1 --fill.method lattice "
                           "--run.dt 1e-5";  // the SimConfig below's: thermo every 1000 steps is every 0.01 s
  const Result r = run_drumseg(dir, "export lammps --quiet " + keys + " --duration 0.5 --dump-interval 0.01 "
                                    "--threads 1 --out " + deck.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string text = slurp(deck / "drum.in");
  ASSERT_NE(text.find("region          front plane"), std::string::npos) << "plates of their own";
  ASSERT_NE(first_line_with(text, "pair_coeff      1 1 ").find("damping tsuji limit_damping"), std::string::npos);
  std::string out;
  ASSERT_EQ(run_lmp(deck, "drum.in", out), 0) << out.substr(out.size() > 3000 ? out.size() - 3000 : 0);
  ASSERT_NE(out.find("for 50000 steps with 200 atoms"), std::string::npos) << "atoms lost";
  const MassCentres lmp = thermo_mass_centres(out);
  ASSERT_EQ(lmp.t.size(), 51u) << "thermo every 0.01 s from 0 to 0.5 s";

  // drumseg: the same config, pour and settle (as export does, one thread), then 0.5 s.
  sim::SimConfig c;
  c.light.count = c.heavy.count = 100;
  c.settle_max_time = 0.5;
  c.limit_damping = 1;
  c.plate_friction = 0.1;
  c.fill = sim::FillMethod::lattice;
  sim::Simulation sim(c, 1);
  sim::pour_and_settle(sim);
  long declared = 0;
  const auto atoms = parse_data(slurp(deck / "drum.data"), &declared);
  ASSERT_EQ(atoms.size(), 200u);
  for (int i = 0; i < sim.size(); ++i)
    ASSERT_EQ(atoms.at(i + 1).z, sim.positions()[i].z()) << "the same bed, grain " << i;
  sim.start_vibration();
  MassCentres own;
  auto sample = [&] {
    double zl = 0, zh = 0;
    int nl = 0, nh = 0;
    for (int i = 0; i < sim.size(); ++i) {
      (sim.species()[i] == sim::kLight ? zl : zh) += sim.positions()[i].z();
      (sim.species()[i] == sim::kLight ? nl : nh) += 1;
    }
    own.t.push_back(sim.time());
    own.light.push_back(zl / nl);
    own.heavy.push_back(zh / nh);
  };
  sample();
  for (int k = 0; k < 50; ++k) {
    sim.run(1000);
    sample();
  }
  double worst_l = 0.0, worst_h = 0.0;
  for (size_t k = 0; k < lmp.t.size(); ++k) {
    ASSERT_NEAR(lmp.t[k], own.t[k], 1e-9);
    worst_l = std::max(worst_l, std::abs(lmp.light[k] - own.light[k]));
    worst_h = std::max(worst_h, std::abs(lmp.heavy[k] - own.heavy[k]));
  }
  const double mean_l = mean_of(lmp.light) - mean_of(own.light), mean_h = mean_of(lmp.heavy) - mean_of(own.heavy);
  std::cout << "mass centres LAMMPS - drumseg over 0.5 s: light worst " << worst_l * 1e3 << " mm, mean " << mean_l * 1e3
            << " mm; heavy worst " << worst_h * 1e3 << " mm, mean " << mean_h * 1e3 << " mm\n";
  EXPECT_GT(mean_of(own.heavy), mean_of(own.light) + 0.005) << "the bed starts heavy on top (RBNE)";
  EXPECT_LT(worst_l, 1.0e-3);
  EXPECT_LT(worst_h, 1.0e-3);
  EXPECT_LT(std::abs(mean_l), 0.3e-3);
  EXPECT_LT(std::abs(mean_h), 0.3e-3);
}

// A developed bed continued in LAMMPS: drumseg runs 200 grains to t0 =
// 0.3125 s (phase pi/2, the drum at its top: the worst case for a deck that
// restarted the vibration at phase 0, which would jump the drum by A and give
// it A omega of speed), `export lammps --from-state` writes its state, and
// both codes run on 0.3 s. Their drum-frame mass centres agree as in the test
// above (within 1 mm, means within 0.3 mm). Measured here (light / heavy):
// worst 0.63 / 0.55 mm, means -0.07 / +0.12 mm; with the deck's drum started
// at phase 0 instead (zvib = A sin(2 pi f step dt), drum.data's v_z + A omega)
// worst 3.0 / 5.5 mm, means +0.43 / +0.37 mm.
TEST(ExportLammps, ContinuedStateFollowsDrumsegsMassCentres) {
  if (!has_lmp()) GTEST_SKIP() << "lmp (Debian package lammps) not installed: skipped";
  TempDir dir;
  const fs::path run = dir / "run.h5", deck = dir / "deck";
  // dt = 1e-5 s: 0.01 s a whole number of steps, for LAMMPS' thermo as for drumseg's frames.
  Result r = run_drumseg(dir, "simulate --quiet --light.count 100 --heavy.count 100 --run.settle_max_time 0.5 "
                              "--run.dt 1e-5 --run.duration 0.3125 --out " + run.string());
  ASSERT_EQ(r.code, 0) << r.err;
  r = run_drumseg(dir, "export lammps --quiet --from-state " + run.string() + " --duration 0.3 --dump-interval 0.01 --out " +
                           deck.string());
  ASSERT_EQ(r.code, 0) << r.err;
  std::string out;
  ASSERT_EQ(run_lmp(deck, "drum.in", out), 0) << out.substr(out.size() > 3000 ? out.size() - 3000 : 0);
  ASSERT_NE(out.find("for 30000 steps with 200 atoms"), std::string::npos) << "atoms lost";
  const MassCentres lmp = thermo_mass_centres(out);
  ASSERT_EQ(lmp.t.size(), 31u);

  const sim::DynamicState state = sim::read_checkpoint_state(run.string());
  ASSERT_NEAR(state.time, kStateTime, 1e-9);
  sim::Simulation sim(sim::read_config(run.string()), 1);
  sim.restore(state);
  double worst_l = 0.0, worst_h = 0.0, sum_l = 0.0, sum_h = 0.0;
  for (size_t k = 0; k < lmp.t.size(); ++k) {
    if (k > 0) sim.run(1000);
    double zl = 0, zh = 0;
    int nl = 0, nh = 0;
    for (int i = 0; i < sim.size(); ++i) {
      (sim.species()[i] == sim::kLight ? zl : zh) += sim.positions()[i].z();
      (sim.species()[i] == sim::kLight ? nl : nh) += 1;
    }
    ASSERT_NEAR(lmp.t[k] + kStateTime, sim.time(), 1e-9);
    worst_l = std::max(worst_l, std::abs(lmp.light[k] - zl / nl));
    worst_h = std::max(worst_h, std::abs(lmp.heavy[k] - zh / nh));
    sum_l += lmp.light[k] - zl / nl;
    sum_h += lmp.heavy[k] - zh / nh;
  }
  const double mean_l = sum_l / lmp.t.size(), mean_h = sum_h / lmp.t.size();
  std::cout << "continued state, mass centres LAMMPS - drumseg over 0.3 s: light worst " << worst_l * 1e3
            << " mm, mean " << mean_l * 1e3 << " mm; heavy worst " << worst_h * 1e3 << " mm, mean " << mean_h * 1e3 << " mm\n";
  EXPECT_LT(worst_l, 1.0e-3);
  EXPECT_LT(worst_h, 1.0e-3);
  EXPECT_LT(std::abs(mean_l), 0.3e-3);
  EXPECT_LT(std::abs(mean_h), 0.3e-3);
}

TEST(ExportCli, FromStateNeedsADurationAndTheStatesGrains) {
  TempDir dir;
  const fs::path run = dir / "run.h5";
  ASSERT_EQ(run_drumseg(dir, "simulate --quiet --light.count 5 --heavy.count 5 --run.settle_max_time 0.1 "
                             "--run.duration 0.05 --out " + run.string()).code, 0);
  const std::string deck = (dir / "deck").string();
  for (const std::string& args :
       {"export lammps --quiet --from-state " + run.string() + " --out " + deck,
        "export lammps --quiet --from-state " + run.string() + " --duration 0.1 --light.count 6 --out " + deck,
        "export lammps --quiet --from-state " + (dir / "none.h5").string() + " --duration 0.1 --out " + deck}) {
    const Result r = run_drumseg(dir, args);
    EXPECT_EQ(r.code, 2) << args << ": " << r.err;
    EXPECT_EQ(count_lines(r.err), 1) << args << ": " << r.err;
  }
  EXPECT_NE(run_drumseg(dir, "export lammps --quiet --from-state " + run.string() + " --duration 0.1 --light.count 6 --out " +
                                 deck).err.find("light.count"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "deck"));
}

}  // namespace
}  // namespace drumseg
