// LAMMPS export: the pure parts of `drumseg export lammps` — the input deck
// text, the data file of a poured bed, the drum description for `drumseg
// classify` and a README, from the contact constants of
// sim/lammps_contact.h. No file I/O here: every function returns text. The
// deck's comments repeat the matching's reasoning. SI units throughout.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "sim/config.h"
#include "sim/lammps_contact.h"

namespace drumseg::app {

// What the deck runs and writes.
struct DeckOptions {
  double duration = 2.0;        // [s] of vibration
  double dump_interval = 0.01;  // [s] between dump frames
  std::string data_file = "drum.data";
  std::string dump_file = "dump.lammpstrj";
  // drumseg's time t0 of the bed [s] (a continued state; 0 for a fresh pour):
  // the deck's drum moves with z_vib(t0 + t) - z_vib(t0), t = step dt, so it
  // starts where the bed's drum frame is, at the bed's phase.
  double start_time = 0.0;
};

// Steps of `seconds` at dt (rounded, >= 1 for seconds > 0). Throws
// std::invalid_argument if seconds <= 0 or the step count exceeds 2^62.
long steps_for(double seconds, double dt, const std::string& what);

// The input deck drum.in: constants with their reasoning, read_data of the
// bed, pair granular, the vibrating region wall, gravity, nve/sphere,
// thermo, a lab-frame `dump custom` and one `run`. Throws
// std::invalid_argument for a bad duration or dump interval.
std::string deck_text(const sim::SimConfig& config, const sim::LammpsConstants& k, const DeckOptions& options);

// A bed in drumseg's drum frame: settled (at rest, t = 0) or a state at
// drumseg's time `time`.
struct Bed {
  std::vector<int> species;  // sim::kLight / sim::kHeavy
  std::vector<sim::Vec3> x, v, w;
  double time = 0.0;  // t0 [s]: the drum's phase is 2 pi f t0
  std::vector<double> radius;  // [m] per grain; empty: each species' diameter / 2
};

// The LAMMPS data file (atom_style sphere): header with the box (the drum
// plus A and one diameter on each side), Atoms "id type diameter density x y
// z" and Velocities "id vx vy vz wx wy wz", ids 1..N in bed order. The drum
// frame is the deck's lab frame at its start (its drum displacement starts at
// 0), so positions are copied; lab velocities add the drum's velocity
// z_vib'(t0) = A 2 pi f cos(2 pi f t0) to v_z (A 2 pi f for a settled bed:
// drumseg starts the vibration with the bed at rest in the drum frame). Throws
// std::invalid_argument for mismatched array sizes or a bad species.
std::string data_text(const sim::SimConfig& config, const Bed& bed);

// Drum description for `drumseg classify --drum FILE` (io/drum_description.h)
// of the deck's dump: radius, thickness, axis y, lab frame, f, Gamma, g; for
// a deck starting at drumseg's time t0, phase0 = 2 pi f t0 (mod 2 pi) and
// centre (0, T_c/2, R - z_vib(t0)), since the deck's drum is displaced by
// z_vib(t0 + t) - z_vib(t0). t0 = 0: centre (0, T_c/2, R), phase0 0.
std::string drum_ini_text(const sim::SimConfig& config, double start_time = 0.0);

// README.txt of the export directory, with the exact commands.
std::string readme_text(const sim::SimConfig& config, const DeckOptions& options, const std::string& dir);

// Shortest decimal text that reads back to the same double.
std::string number(double v);

}  // namespace drumseg::app
